#pragma once
/// \file CaseGeometry.hpp
/// \brief A generated case as read from system/jumpGenerateDict, constant/physicalProperties
/// and (optionally) system/sphSchemes: the channel or tank spec, the fluid constants and the
/// sound speed, validated. Every user error is a wcsph::InputError naming the file, the line
/// and the keyword; what is odd but allowed goes to 'warnings'.

#include "generation/BasinGeometry.hpp"
#include "generation/GeometrySpecs.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace wcsph::generation {

enum class CaseType { channel, tank };

/// Which entry of the upstream sub-dictionary set the inflow speed: exactly one of
/// velocity (U1), froude (Fr1 = U1 / sqrt(g h1)) or discharge (q = h1 U1, per unit width); with
/// a gate and none of them, the energy equation through the gate (its keyword: "depth").
enum class UpstreamGiven { velocity, froude, discharge, gate };

/// The keyword of an UpstreamGiven ("velocity", "froude", "discharge").
const char* upstreamKeyword(UpstreamGiven g);

struct CaseGeometry {
    CaseType type = CaseType::channel;
    ChannelSpec channel;      ///< type channel
    TankSpec tank;            ///< type tank
    Scalar channelHeight = 0; ///< channel top for the cell grid [m] (above the highest bed)
    bool heightGiven = false; ///< false: defaultChannelHeight()
    Scalar lengthGiven = 0;   ///< length as written (before rounding to dx)
    UpstreamGiven upstreamGiven = UpstreamGiven::velocity;
    bool downstreamDepthGiven = false;
    bool downstreamVelocityGiven = false;
    bool tailgate = false; ///< outflow { tailgate { } } given (channel.tailgateTimeScale > 0)

    Vector2 g = Vector2(0, -9.81);
    Scalar rho0 = 1000;
    bool c0Given = false;
    Scalar soundSpeedFactor = 10;
    Scalar waveSpeed = 0; ///< the largest wave speed c0 was derived from [m/s]
    Scalar c0 = 0;
    Scalar hByDx = 4.0 / 3.0;

    Scalar dx() const { return type == CaseType::channel ? channel.dx : tank.dx; }
    Scalar h() const { return hByDx * dx(); }
    /// Messages for the '--> wcsph Warning :' lines of the summary.
    std::vector<std::string> warnings;
};

/// Where the variable-height inflow's level band starts: one buffer length (inflowLayers dx)
/// downstream of the buffer, past the columns it has just released.
inline Scalar variableHeightBandStart(const ChannelSpec& c) { return c.inflowLayers * c.dx; }

/// Hydraulics of a channel case, as printed and written to particleProperties.
struct ChannelHydraulics {
    Scalar fr1 = 0;                ///< U1 / sqrt(g h1)
    Scalar belangerDepth = 0;      ///< h1/2 (sqrt(1 + 8 Fr1^2) - 1)
    Scalar continuityDepth = 0;    ///< h1 U1 / U2
    Scalar relativeDifference = 0; ///< |Belanger - continuity| / Belanger
};

/// Read the geometry into 'out' (sphSchemes may be null: hByDx 4/3).
void readCaseGeometry(const io::Dictionary& generateDict, const io::Dictionary& physical,
                      const io::Dictionary* sphSchemes, CaseGeometry& out);

ChannelHydraulics channelHydraulics(const CaseGeometry& geometry);

/// The particles of the case (walls, inlet, fluid, outlet; ids 0..N-1 in that order) and the
/// wall patches (ghost id ranges: "bed" of a flat channel, "walls" of a plain tank, the
/// bed, side walls, blocks and gate of a basin).
GeneratedParticles generatePatches(const CaseGeometry& geometry);
/// The particles alone.
ParticleSet generate(const CaseGeometry& geometry);
/// The one patch of a case without a basin: every wall particle ("bed" or "walls").
std::vector<PatchRange> singlePatch(const CaseGeometry& geometry, const ParticleSet& ps);
/// Whether the case has a bed polyline, blocks or a gate.
bool hasBasin(const CaseGeometry& geometry);
/// The solver's cell-grid box of the case.
Box caseDomain(const CaseGeometry& geometry);

} // namespace wcsph::generation
