#pragma once
/// \file JumpGenerateCase.hpp
/// \brief jumpGenerate's case handling: system/jumpGenerateDict and constant/physicalProperties
/// parsed into the geometry specs of boundaries/ChannelGeometry.hpp, and the files it writes
/// (0/particles, 0/uniform/time, constant/particleProperties).
///
/// Kept apart from main() so that the unit tests can parse dictionaries held in strings and
/// read back what would be written. Every user error is a wcsph::InputError naming the file,
/// the line and the keyword.

#include "boundaries/ChannelGeometry.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcsph::jumpGenerate {

enum class CaseType { channel, tank };

/// Everything jumpGenerate needs, validated.
struct GenerateInput {
    CaseType type = CaseType::channel;
    boundaries::ChannelSpec channel; ///< type channel
    boundaries::TankSpec tank;       ///< type tank
    Scalar channelHeight = 0;        ///< channel top for the cell grid [m]
    Scalar lengthGiven = 0;          ///< length as written (before rounding to dx)
    bool downstreamDepthGiven = false;
    bool downstreamVelocityGiven = false;

    Vector2 g = Vector2(0, -9.81);
    Scalar rho0 = 1000;
    bool c0Given = false;
    Scalar soundSpeedFactor = 10;
    Scalar waveSpeed = 0; ///< the largest wave speed c0 was derived from [m/s]
    Scalar c0 = 0;
    Scalar hByDx = 4.0 / 3.0;

    io::WriteFormat format = io::WriteFormat::ascii;
    int precision = 6;
    Scalar deltaT = 0; ///< initial time step written to 0/uniform/time [s]

    Scalar dx() const { return type == CaseType::channel ? channel.dx : tank.dx; }
    Scalar h() const { return hByDx * dx(); }
    /// Messages for the '--> wcsph Warning :' lines of the summary.
    std::vector<std::string> warnings;
};

/// Hydraulics of a channel case, as printed and written to particleProperties.
struct ChannelHydraulics {
    Scalar fr1 = 0;             ///< U1 / sqrt(g h1)
    Scalar belangerDepth = 0;   ///< h1/2 (sqrt(1 + 8 Fr1^2) - 1)
    Scalar continuityDepth = 0; ///< h1 U1 / U2
    Scalar relativeDifference = 0; ///< |Belanger - continuity| / Belanger
};

/// Parse the dictionaries (sphSchemes and controlDict may be null: defaults apply).
GenerateInput parseInput(const io::Dictionary& generateDict, const io::Dictionary& physical,
                         const io::Dictionary* sphSchemes, const io::Dictionary* controlDict);

/// Read system/jumpGenerateDict, constant/physicalProperties and, when present,
/// system/sphSchemes (hByDx) and system/controlDict (writeFormat, writePrecision, deltaT).
GenerateInput readInput(const std::filesystem::path& caseDir);

ChannelHydraulics channelHydraulics(const GenerateInput& in);

ParticleSet generate(const GenerateInput& in);

/// Text of constant/particleProperties (FoamFile header, generated-file comment, entries).
std::string particlePropertiesText(const GenerateInput& in, const ParticleSet& ps);
/// Text of 0/uniform/time.
std::string uniformTimeText(const GenerateInput& in);
/// The OpenFOAM-like summary printed by the tool (without the final 'End').
std::string summaryText(const GenerateInput& in, const ParticleSet& ps);

/// Write 0/particles and 0/uniform/time (atomically, through io::TimeFolder) and
/// constant/particleProperties (atomically). Throws wcsph::Error if 0/ exists and
/// !overwrite. Reads particleProperties back as a self-check.
void writeCase(const std::filesystem::path& caseDir, const GenerateInput& in,
               const ParticleSet& ps, bool overwrite);

/// 'rel' inside 'caseDir', spelt without a leading "./" for the default case, so that
/// error messages read "system/jumpGenerateDict:12: ...".
std::filesystem::path caseFile(const std::filesystem::path& caseDir, const std::string& rel);

/// Shortest text that reads back to the same double.
std::string formatNumber(Scalar v);

} // namespace wcsph::jumpGenerate
