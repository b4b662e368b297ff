#pragma once
/// \file Limits.hpp
/// \brief The ranges every application applies to the sizes and physical inputs of a case
/// (issue 13; doc/reliability.md "Issue 13: generation, settings, start state, arguments").
/// One place, so that jumpGenerate refuses what wcsphFoam would refuse and the other way
/// round. The ranges are generous: laboratory to prototype scale (dx 1e-4 .. 1 m, lengths up
/// to 1e4 m, velocities up to 100 m/s, water to mercury, gravity of the Moon to 10 g).

namespace wcsph::limits {

/// Particles of a case: a typo in dx (1e-5 for 1e-3) would otherwise fill the memory.
inline constexpr double maxParticles = 5e7;
/// Cells of the solver's neighbour grid (CellList refuses above 4e8).
inline constexpr double maxCells = 4e8;
/// Layers of wall ghosts and buffer columns: the kernel needs about 3 (4 at hByDx 4/3).
inline constexpr int minLayers = 1;
inline constexpr int maxLayers = 20;

/// Reference density [kg/m3]: gases under pressure to beyond mercury.
inline constexpr double minRho0 = 1;
inline constexpr double maxRho0 = 1e5;
/// |g| [m/s2].
inline constexpr double minGravity = 0.01;
inline constexpr double maxGravity = 1000;
/// Kinematic viscosity [m2/s] (0: inviscid; honey is about 1e-2).
inline constexpr double maxNu = 1;
/// Numerical sound speed [m/s] and the factor over the largest wave speed.
inline constexpr double maxC0 = 1e5;
inline constexpr double minC0 = 0.01;
/// sphSchemes densityBand: a relative band; above 1 it admits rho = 0 (the divergence tests
/// use 5 to reach a wall crossing with the density check nearly off).
inline constexpr double maxDensityBand = 10;
inline constexpr double minSoundSpeedFactor = 1;
inline constexpr double maxSoundSpeedFactor = 100;
/// Flow velocities of the generated states and of the start state [m/s].
inline constexpr double maxVelocity = 200;
/// The outflow tailgate's time scale [s] (seconds to minutes in use).
inline constexpr double maxTailgateTimeScale = 1e6;
/// Artificial viscosity alpha (0.01 .. 0.1 in use).
inline constexpr double maxAlpha = 1;

/// A run: time steps and written time folders.
inline constexpr double maxSteps = 1e9;
inline constexpr double warnSteps = 1e7;
/// OpenMP threads of -threads.
inline constexpr int maxThreads = 1024;
/// jumpSample: probes of a depth profile.
inline constexpr double maxProbes = 1e6;

/// CellList's count for a box W x H and a cell size (4 columns per cell, a ghost ring).
inline double cellGridCells(double width, double height, double cellSize) {
    return (4.0 * width / cellSize + 9.0) * (height / cellSize + 3.0);
}

} // namespace wcsph::limits
