/// \file jumpSample.cpp
/// \brief Post-processing utility: free-surface depth profiles, depth probes and the report
/// of a case (conjugate depths of a hydraulic jump, a tank at rest, or a wet-bed dam break
/// against Stoker), with PNG plots by gnuplot.
///
/// Reads constant/particleProperties (jumpGenerate) and system/jumpSampleDict (optional),
/// samples the selected write times and writes postProcessing/jumpSample/ (see
/// JumpSampleCase.hpp and doc/jumpSample.md). With -check the exit status is 1 when any
/// target of the report fails; without it, 0 after printing.

#include "JumpSampleCase.hpp"
#include "SampleSettings.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"
#include "io/case/Time.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    using namespace wcsph;
    Args args(argc, argv, "jumpSample",
              "Free-surface depth profiles, probes and the report (jump, tank or dam break) "
              "of a case, with PNG plots");
    args.addTimeOptions();
    args.addBool("-check", "exit with status 1 when any target of the report fails");
    args.addBool("-noPlots", "do not run gnuplot");
    args.parse();
    printBanner(args);
    try {
        const auto caseDir = args.caseDir();
        std::cout << "Reading constant/particleProperties and system/jumpSampleDict\n\n";
        const jumpSample::SampleSettings settings = jumpSample::readSettings(caseDir);
        if (args.found("-time")) {
            Args::checkTimeRanges(args.get("-time"));
        }
        jumpSample::RunOptions options;
        options.caseDir = caseDir;
        options.times = args.selectTimes(io::Time::listTimes(caseDir));
        options.plots = !args.found("-noPlots");
        const jumpSample::RunResult result = jumpSample::run(settings, options, std::cout);
        std::cout << "\n" << result.report.text() << "\n";
        std::cout << "Wrote " << (result.outputDir / "report.dat").string();
        for (const auto& png : result.pngs) {
            std::cout << "\n      " << png.string();
        }
        std::cout << "\n\nEnd\n";
        if (args.found("-check") && !result.report.allPassed()) {
            std::cerr << "jumpSample -check: " << result.report.failures() << " of "
                      << result.report.checks() << " targets failed\n";
            return 1;
        }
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
