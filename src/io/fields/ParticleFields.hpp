#pragma once
/// \file ParticleFields.hpp
/// \brief Particle field files in OpenFOAM's lagrangian form, ascii and binary.
///
/// A particle directory (e.g. case/0.1/particles/) holds one file per field:
///   positions (vectorField), U (vectorField), rho, p, mass (scalarField),
///   kind, id (labelField), mirror (vectorField).
/// Each file: banner + FoamFile header (format, class, location, object), then
///   N
///   (
///   v0
///   v1 ...
///   )
/// Vectors are written with 3 components "(x y 0)" so that OpenFOAM tools read them;
/// 2 or 3 components are accepted on reading. Binary: the header stays text, then "N\n(",
/// N*3 (vectors) or N (scalars) little-endian doubles, or N int64 (labels), then ")".
/// Binary round trips are bitwise; ascii round trips to the write precision.

#include "core/Types.hpp"
#include "io/format/WriteOptions.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcsph::io {

// ---- single fields ----
void writeScalarField(const std::filesystem::path& file, const std::vector<Scalar>& v,
                      const FieldWriteOptions& opt);
void writeVectorField(const std::filesystem::path& file, const std::vector<Vector2>& v,
                      const FieldWriteOptions& opt);
void writeLabelField(const std::filesystem::path& file, const std::vector<Label>& v,
                     const FieldWriteOptions& opt);

/// Readers throw wcsph::InputError naming the file (and line in ascii) on: missing file,
/// wrong class, truncated data, wrong count, binary size mismatch, non-numbers, NaN/Inf.
std::vector<Scalar> readScalarField(const std::filesystem::path& file);
std::vector<Vector2> readVectorField(const std::filesystem::path& file);
std::vector<Label> readLabelField(const std::filesystem::path& file);

/// Line of value 'index' in an ascii field file of any class, or 0 (binary file, index out
/// of range, unreadable file). For messages about a value that reads well but makes no
/// sense, e.g. a particle outside the domain: "0/particles/positions:57: particle 40 ...".
int fieldValueLine(const std::filesystem::path& file, std::size_t index);

// ---- a whole particle set ----
/// Write every field of 'particles' into 'dir' (created if missing). The caller makes the
/// write atomic by writing into a temporary time folder (see io/case/TimeFolder.hpp).
void writeParticles(const std::filesystem::path& dir, const ParticleSet& particles,
                    const FieldWriteOptions& opt);

/// Read a particle directory. All fields must have the same count (error names the file).
/// 'mirror' is optional (zeros when absent). Kinds outside 0..3 and duplicate ids are errors.
ParticleSet readParticles(const std::filesystem::path& dir);

} // namespace wcsph::io
