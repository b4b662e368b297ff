#pragma once
/// \file ChannelGeometry.hpp
/// \brief Initial particle sets of a flat open channel and of a closed tank (jumpGenerate).
///
/// Geometry conventions (the solver and the buffers rely on them; doc/jumpGenerate.md):
/// - Bed at y = 0, fluid domain x in [0, L], gravity along -y. Lattice spacing dx; fluid
///   particles at ((i + 0.5) dx, (j + 0.5) dx) for the rows j with (j + 0.5) dx < depth, so
///   that the free surface of the lattice lies at a whole number of dx.
/// - Bed ghosts (kind wall): nWallLayers rows at y = -(k + 0.5) dx. In a channel they span the
///   fluid, both buffers and nWallLayers more columns beyond each buffer end, so that the bed
///   ghosts under the buffer ends still have a full kernel support. mirror = (x, +(k + 0.5) dx).
/// - Channel inflow buffer (kind inlet): columns x = -(i + 0.5) dx, i < inflowLayers, rows below
///   the upstream depth h1, velocity (U1, 0). Outflow buffer (kind outlet): x = L + (i + 0.5) dx,
///   i < outflowLayers, rows below the downstream depth h2, velocity (U2, 0).
/// - Channel fluid: upstream state for x < jumpPosition, downstream state for x >= jumpPosition.
/// - Tank: walls of nWallLayers on the left (x < 0), right (x > L) and bottom (y < 0),
///   corner blocks included, side walls up to wallHeight. Mirrors: left (-a, y) -> (a, y),
///   right (L + a, y) -> (L - a, y), bottom (x, -b) -> (x, b), corners through the corner
///   point: (-a, -b) -> (a, b), (L + a, -b) -> (L - a, b). Still water of depth H, at rest;
///   an optional column of depth h0 for x < column length (wet-bed dam break).
/// - Hydrostatics with the linear EOS: p = rho0 g (d - y) with d the depth of the column the
///   particle stands in (for a ghost: the column of its mirror; y < 0 below the bed),
///   clipped at 0 above the surface; rho = rho0 + p / c0^2; mass = rho dx^2 (per unit width).
///   Velocities of ghosts are zero (the solver overwrites them).
/// - ids 0..N-1 in the order walls, inlet, fluid, outlet.
/// No dictionary here: generation/CaseGeometry reads system/jumpGenerateDict into the specs.

#include "generation/GeometrySpecs.hpp"
#include "particles/ParticleSet.hpp"

namespace wcsph::generation {

// ---- lattice helpers ----

/// Number of lattice rows j >= 0 with (j + 0.5) dx < depth (round-off tolerant). Computed
/// in double; throws wcsph::Error above limits::maxParticles (no integer overflow).
Label latticeRows(Scalar depth, Scalar dx);
/// Number of whole dx in a length (nearest integer, at least 1); throws like latticeRows.
Label latticeColumns(Scalar length, Scalar dx);

// ---- hydraulics used by the generator's summary ----

/// Froude number U / sqrt(g h).
Scalar froudeNumber(Scalar velocity, Scalar depth, Scalar g);
/// Belanger's conjugate depth h2 = h1/2 (sqrt(1 + 8 Fr1^2) - 1).
Scalar belangerDepth(Scalar h1, Scalar velocity1, Scalar g);
/// Largest wave speed |U| + sqrt(g h) over the two channel states.
Scalar channelWaveSpeed(const FlowState& up, const FlowState& down, Scalar g);
/// Largest speed of a tank: sqrt(g H), or sqrt(2 g h0) of a falling dam-break column.
Scalar tankWaveSpeed(Scalar depth, const std::optional<DamColumn>& column, Scalar g);
/// 1.5 times the largest depth, rounded up to a whole number of dx.
Scalar defaultWallHeight(const TankSpec& spec);
/// The channel top when jumpGenerateDict gives no height: the larger of 3 max(h1, h2) and
/// the upstream total head E1 = h1 + U1^2 / (2 g) (the highest a jet particle can rise
/// unpushed), rounded up to a whole number of dx. doc/jumpGenerate.md says why.
Scalar defaultChannelHeight(const ChannelSpec& spec, Scalar g);

// ---- generators ----

/// The particles of a channel case (throws wcsph::Error on an inconsistent spec).
ParticleSet generateChannel(const ChannelSpec& spec);
/// The particles of a closed tank, with the dam-break column if given.
ParticleSet generateTank(const TankSpec& spec);

/// The solver's cell-grid box: every particle with a margin of dx, and up to at least
/// max(3 * largest depth, top), rounded up to a whole dx, so that splashes stay inside.
Box channelDomain(const ChannelSpec& spec, Scalar top);
Box tankDomain(const TankSpec& spec);

} // namespace wcsph::generation
