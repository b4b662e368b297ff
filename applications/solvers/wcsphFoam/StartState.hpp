#pragma once
/// \file StartState.hpp
/// \brief The state a run starts from: the particles of the start time folder (checked
/// against the domain and the walls before the first step) and the buffer counters of
/// <start>/uniform/buffers.

#include "SolverSettings.hpp"

#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "io/case/Time.hpp"
#include "particles/ParticleSet.hpp"

namespace wcsph::solver {

/// Read <start>/particles (at least one fluid particle) and refuse particles the run could
/// never start from: outside the domain box of constant/particleProperties, or fluid deep
/// behind a wall; and every value as input (mass > 0, density > 0 and, for fluid, within
/// rho0 (1 +/- densityBand), finite pressure, speed below c0, ids >= 0 and unique, wall
/// mirror points inside the domain box). Paths in messages are as the user gave the case
/// ("0/particles/kind"); nothing is written on a refusal.
/// caseDir: the case of constant/ (a parallel run reads processorN/<start> through runTime
/// and the case's constant/); empty: runTime's case.
ParticleSet readStartParticles(const io::Time& runTime, const Settings& settings,
                               const std::filesystem::path& caseDir = {});

/// Restore the buffer counters and the id counter from <start>/uniform/buffers when present;
/// otherwise start the id counter after the largest id.
void readBufferState(const io::Time& runTime, const ParticleSet& ps,
                     boundaries::OpenBoundaries& open);

} // namespace wcsph::solver
