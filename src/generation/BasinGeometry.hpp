#pragma once
/// \file BasinGeometry.hpp
/// \brief Channels and tanks with a bed polyline, solid blocks and a sluice gate
/// (jumpGenerateDict bed, blocks, gate): the solids as a SolidGeometry, the lattice filled
/// with ghosts and water, the ghosts grouped by patch (doc/jumpGenerate.md, "Bed and
/// structures").
///
/// Conventions beyond ChannelGeometry.hpp's:
/// - The bed polyline is extended level beyond its first and last point; the buffers sit on
///   those levels (bedIn = bed(0), bedOut = bed(L)), and both must be level under them.
/// - The lattice is anchored at (0, bedIn) in a channel and at (0, 0) in a tank: fluid and
///   ghosts at ((i + 0.5) dx, y0 + (j + 0.5) dx).
/// - Water levels: a channel's upstream state follows the bed (bed(x) + h1), the downstream
///   state is level (bedOut + h2); with a gate the reservoir upstream of it is level
///   (bedIn + h0) and the jet between the gate and jumpPosition follows the bed. A tank's
///   depth (and its column's) are levels above y = 0.
/// - Pressure: hydrostatic below the water level at the particle's x (a ghost: at its mirror
///   node's x), p = rho0 g (level - y), 0 above it.
/// - Ghost ids come first, patch by patch in patchNames() order, then inlet, fluid, outlet.

#include "core/BedProfile.hpp"
#include "generation/GeometrySpecs.hpp"
#include "generation/SolidGeometry.hpp"
#include "particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace wcsph::generation {

/// The ghosts of one patch: ids first .. first + count - 1.
struct PatchRange {
    std::string name;
    Label first = 0;
    Label count = 0;
};

struct GeneratedParticles {
    ParticleSet particles;
    std::vector<PatchRange> patches;
};

using wcsph::bedLevel; // core/BedProfile.hpp
/// The highest bed level over [x0, x1] (and the lowest, with lowest = true).
Scalar bedExtreme(const std::vector<Vector2>& bed, Scalar x0, Scalar x1, bool lowest);

/// The solids of a channel case with its basin (bed patch "bed", blocks by name, "gate").
SolidGeometry channelSolids(const ChannelSpec& spec);
/// The solids of a tank with its basin ("bed", "leftWall", "rightWall", blocks by name).
SolidGeometry tankSolids(const TankSpec& spec);

GeneratedParticles generateBasinChannel(const ChannelSpec& spec);
GeneratedParticles generateBasinTank(const TankSpec& spec);

/// The solver's cell-grid box of a basin channel (top: the channel top, absolute).
Box basinChannelDomain(const ChannelSpec& spec);
Box basinTankDomain(const TankSpec& spec);

/// The water level of a channel case at x (the initial state; see above).
Scalar channelLevel(const ChannelSpec& spec, Scalar x);

} // namespace wcsph::generation
