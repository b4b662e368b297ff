#pragma once
/// \file SolverSettings.hpp
/// \brief From the case dictionaries to the plain parameter structs of the libraries.
/// (src/sph never reads dictionaries; this is where they are read.)

#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "io/case/Time.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"

#include <filesystem>

namespace wcsph::solver {

struct Settings {
    solvers::SchemeParams scheme;
    boundaries::OpenBoundaryParams open;
    bool writeVTK = false;
};

/// Reads system/sphSchemes, constant/physicalProperties, constant/particleProperties (written
/// by jumpGenerate) and the CFL from the controlDict (maxCo) or sphSchemes (cfl).
Settings readSettings(const std::filesystem::path& caseDir, const io::Dictionary& controlDict);

} // namespace wcsph::solver
