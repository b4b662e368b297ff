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

#include "core/Application.hpp"
#include "io/case/Time.hpp"

#include <iostream>

int main(int argc, char** argv) {
    using namespace wcsph;
    Application app(argc, argv, "jumpSample",
                    "Free-surface depth profiles, probes and the report (jump, tank or dam "
                    "break) of a case, with PNG plots");
    app.args().addTimeOptions();
    app.args().addBool("-check", "exit with status 1 when any target of the report fails");
    app.args().addBool("-noPlots", "do not run gnuplot");
    return app.run([](const Args& args) {
        std::cout << "Reading constant/particleProperties and system/jumpSampleDict\n\n";
        const jumpSample::SampleSettings settings = jumpSample::readSettings(args.casePath());
        jumpSample::RunOptions options;
        options.caseDir = args.casePath();
        options.times = args.selectTimes(io::Time::listTimes(options.caseDir));
        options.plots = !args.found("-noPlots");
        const jumpSample::RunResult result = jumpSample::run(settings, options, std::cout);
        std::cout << "\n" << result.report.text() << "\n";
        jumpSample::printWritten(result, std::cout);
        std::cout << "\n\nEnd\n";
        if (args.found("-check") && !result.report.allPassed()) {
            std::cerr << "jumpSample -check: " << result.report.failures() << " of "
                      << result.report.checks() << " targets failed\n";
            return exitFailure;
        }
        return exitSuccess;
    });
}
