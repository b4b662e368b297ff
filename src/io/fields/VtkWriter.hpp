#pragma once
/// \file VtkWriter.hpp
/// \brief ParaView output: one XML PolyData file (.vtp) per time plus a .pvd collection.
///
/// Layout of a case (paths in the .pvd are relative to it):
///   <case>/VTK/particles_<index>.vtp    (index zero-padded to 6 digits)
///   <case>/VTK/particles.pvd
/// A .vtp holds appended raw binary data (header_type UInt64, little-endian), the points as
/// 3 Float64 (z = 0), one vertex cell per particle (without them ParaView's default views
/// draw nothing) and the point data U (3 x Float64), rho, p, mass (Float64), kind (Int32)
/// and id (Int64); the time is stored as the field data TimeValue.
/// Every file is written under a temporary name and renamed, so ParaView never sees half a
/// file, and the .pvd is rewritten whole (an appended XML document would be invalid).

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wcsph::io {

/// Write one .vtp file (atomically).
void writeVtp(const std::filesystem::path& file, const ParticleSet& particles, double time);

/// The .vtp name of a time index: "particles_000042.vtp".
std::string vtpFileName(Label index);

/// A .pvd collection: a list of (time, file relative to the .pvd), kept sorted by time.
class PvdCollection {
public:
    struct DataSet {
        double time;
        std::string file;
    };

    /// Reads 'pvd' when it exists, so that a restarted run or a second particlesToVTK
    /// call extends the collection. Throws wcsph::InputError on a file it cannot parse.
    explicit PvdCollection(std::filesystem::path pvd);

    /// Add a time; an entry with the same time (relative 1e-12) or the same file is
    /// replaced, so rewriting a time never duplicates it.
    void add(double time, std::string file);
    /// Rewrite the whole .pvd atomically.
    void write() const;

    const std::vector<DataSet>& dataSets() const { return sets_; }
    const std::filesystem::path& path() const { return pvd_; }

private:
    std::filesystem::path pvd_;
    std::vector<DataSet> sets_;
};

/// Convenience for solvers: write <case>/VTK/particles_<index>.vtp and add it to
/// <case>/VTK/particles.pvd. Returns the .vtp path.
std::filesystem::path writeVtkTime(const std::filesystem::path& caseDir,
                                   const ParticleSet& particles, double time, Label index);

} // namespace wcsph::io
