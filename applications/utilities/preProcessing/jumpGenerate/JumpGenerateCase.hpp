#pragma once
/// \file JumpGenerateCase.hpp
/// \brief jumpGenerate's case handling: the case files read into generation::CaseGeometry
/// (src/generation) plus the write controls, and the files it writes (0/particles,
/// 0/uniform/time, constant/particleProperties) and prints.
///
/// Kept apart from main() so that the unit tests can parse dictionaries held in strings and
/// read back what would be written. Every user error is a wcsph::InputError naming the file,
/// the line and the keyword.

#include "generation/CaseGeometry.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcsph::jumpGenerate {

using generation::CaseType;
using generation::ChannelHydraulics;
using generation::channelHydraulics;
using generation::generate;
using generation::generatePatches;

/// Everything jumpGenerate needs, validated: the geometry (generation/CaseGeometry) and how
/// to write it (controlDict writeFormat, writePrecision; the initial deltaT).
struct GenerateInput : generation::CaseGeometry {
    io::WriteFormat format = io::WriteFormat::ascii;
    int precision = 6;
    Scalar deltaT = 0; ///< initial time step written to 0/uniform/time [s]
};

/// Parse the dictionaries (sphSchemes and controlDict may be null: defaults apply).
GenerateInput parseInput(const io::Dictionary& generateDict, const io::Dictionary& physical,
                         const io::Dictionary* sphSchemes, const io::Dictionary* controlDict);

/// Read system/jumpGenerateDict, constant/physicalProperties and, when present,
/// system/sphSchemes (hByDx) and system/controlDict (writeFormat, writePrecision, deltaT).
/// casePath: the case as the user gave it (Args::casePath()), so messages read
/// "system/jumpGenerateDict:12: ..." for the current folder.
GenerateInput readInput(const std::filesystem::path& casePath);

/// Text of constant/particleProperties (FoamFile header, generated-file comment, entries).
/// patches: the ghost id ranges (empty: every wall particle in one patch, singlePatch).
std::string particlePropertiesText(const GenerateInput& in, const ParticleSet& ps,
                                   const std::vector<generation::PatchRange>& patches = {});
/// Text of 0/uniform/time.
std::string uniformTimeText(const GenerateInput& in);
/// The OpenFOAM-like summary printed by the tool (without the final 'End').
std::string summaryText(const GenerateInput& in, const ParticleSet& ps,
                        const std::vector<generation::PatchRange>& patches = {});

/// Write 0/particles and 0/uniform/time (atomically, through io::TimeFolder) and
/// constant/particleProperties (atomically). Throws wcsph::Error if 0/ exists and
/// !overwrite, and if later time folders (or failed.*) of the old set-up exist, unless
/// 'clean' (-overwrite -clean), which removes them and says which. Refuses a particle set
/// with a non-finite value (nothing is written). Reads particleProperties back as a
/// self-check.
void writeCase(const std::filesystem::path& caseDir, const GenerateInput& in,
               const ParticleSet& ps, bool overwrite, bool clean = false,
               const std::vector<generation::PatchRange>& patches = {});

/// Throws wcsph::Error naming the first particle with a non-finite (or non-positive
/// density or mass) value: the last guard before anything is written.
void checkFinite(const ParticleSet& ps);

/// Shortest text that reads back to the same double.
std::string formatNumber(Scalar v);

} // namespace wcsph::jumpGenerate
