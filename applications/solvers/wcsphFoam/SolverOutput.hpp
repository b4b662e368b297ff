#pragma once
/// \file SolverOutput.hpp
/// \brief Time folders of the solver: particles, uniform/time and the buffer state, written
/// atomically; the failed state of a diverged run; the restart state of the buffers.

#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "io/case/Time.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <string>

namespace wcsph::solver {

/// Write <case>/<timeName>/{particles/, uniform/time, uniform/buffers} atomically.
void writeTimeFolder(const io::Time& runTime, const ParticleSet& ps,
                     const boundaries::OpenBoundaries& open);

/// Write the state of a failed run into <case>/failed.<timeName>/ (ascii, full precision)
/// with a README-like 'reason' file; returns the folder.
std::filesystem::path writeFailedState(const io::Time& runTime, const ParticleSet& ps,
                                       const std::string& reason);

/// Restore the buffer counters and the id counter from <start>/uniform/buffers when present;
/// otherwise start the id counter after the largest id.
void readBufferState(const std::filesystem::path& timeDir, const ParticleSet& ps,
                     boundaries::OpenBoundaries& open);

} // namespace wcsph::solver
