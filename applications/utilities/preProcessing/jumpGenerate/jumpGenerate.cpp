/// \file jumpGenerate.cpp
/// \brief Pre-processing utility: writes the initial particles of a channel or tank case.
///
/// Reads system/jumpGenerateDict and constant/physicalProperties (and hByDx from
/// system/sphSchemes, writeFormat/writePrecision/deltaT from system/controlDict when present);
/// writes 0/particles/, 0/uniform/time and constant/particleProperties, like blockMesh writes
/// constant/polyMesh. Geometry conventions: boundaries/ChannelGeometry.hpp, doc/jumpGenerate.md.

#include "JumpGenerateCase.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    using namespace wcsph;
    Args args(argc, argv, "jumpGenerate",
              "Generate the initial particles (0/) of a channel or tank case from "
              "system/jumpGenerateDict");
    args.addBool("-overwrite", "replace an existing 0/ folder");
    args.parse();
    printBanner(args);
    try {
        const auto caseDir = args.caseDir();
        std::cout << "Reading system/jumpGenerateDict and constant/physicalProperties\n\n";
        const jumpGenerate::GenerateInput in = jumpGenerate::readInput(caseDir);
        const ParticleSet ps = jumpGenerate::generate(in);
        std::cout << jumpGenerate::summaryText(in, ps);
        jumpGenerate::writeCase(caseDir, in, ps, args.found("-overwrite"));
        std::cout << "\nWrote 0/particles (" << (in.format == io::WriteFormat::binary ? "binary"
                                                                                     : "ascii")
                  << "), 0/uniform/time and constant/particleProperties\n\nEnd\n";
        return 0;
    } catch (const InputError& e) {
        std::cout.flush();
        std::cerr << "\n--> wcsph FATAL IO ERROR:\n" << e.what() << "\n";
    } catch (const Error& e) {
        std::cout.flush();
        std::cerr << "\n--> wcsph FATAL ERROR:\n" << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "\n--> wcsph FATAL ERROR: " << e.what() << "\n";
    }
    return 1;
}
