/// \file jumpGenerate.cpp
/// \brief Pre-processing utility: writes the initial particles of a channel or tank case.
///
/// Reads system/jumpGenerateDict and constant/physicalProperties (and hByDx from
/// system/sphSchemes, writeFormat/writePrecision/deltaT from system/controlDict when present);
/// writes 0/particles/, 0/uniform/time and constant/particleProperties, like blockMesh writes
/// constant/polyMesh. Geometry conventions: generation/ChannelGeometry.hpp, doc/jumpGenerate.md.

#include "JumpGenerateCase.hpp"

#include "core/Application.hpp"

#include <iostream>

int main(int argc, char** argv) {
    using namespace wcsph;
    Application app(argc, argv, "jumpGenerate",
                    "Generate the initial particles (0/) of a channel or tank case from "
                    "system/jumpGenerateDict");
    app.args().addBool("-overwrite", "replace an existing 0/ folder (refused while later time "
                                     "folders of the old set-up exist)");
    app.args().addBool("-clean", "with -overwrite: remove the later time folders and failed.* "
                                 "folders of the old set-up (listed in the log)");
    return app.run([](const Args& args) {
        const auto casePath = args.casePath();
        std::cout << "Reading system/jumpGenerateDict and constant/physicalProperties\n\n";
        const jumpGenerate::GenerateInput in = jumpGenerate::readInput(casePath);
        const generation::GeneratedParticles gen = jumpGenerate::generatePatches(in);
        const ParticleSet& ps = gen.particles;
        std::cout << jumpGenerate::summaryText(in, ps, gen.patches);
        jumpGenerate::writeCase(casePath, in, ps, args.found("-overwrite"),
                                 args.found("-clean"), gen.patches);
        std::cout << "\nWrote 0/particles ("
                  << (in.format == io::WriteFormat::binary ? "binary" : "ascii")
                  << "), 0/uniform/time and constant/particleProperties\n\nEnd\n";
        return exitSuccess;
    });
}
