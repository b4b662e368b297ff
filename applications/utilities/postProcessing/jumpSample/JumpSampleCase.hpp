#pragma once
/// \file JumpSampleCase.hpp
/// \brief jumpSample's work on a case: sample every selected write time, write the
/// postProcessing/jumpSample/ files, build the report, make the plots.
///
/// Outputs (all written atomically), under <case>/postProcessing/jumpSample/:
///   <time>/surface.dat     x h of the free surface at each sampled time
///   <time>/particles.dat   x y |U| rho kind of the non-wall particles (plot times only)
///   depthProbes.dat        '# Probe i (x)' lines, '# Time h0 h1 ...', a row per time
///   toe.dat (jump) | front.dat (damBreak) | tank.dat (tank)   a row per time
///   report.dat             the report printed to stdout
///   reportValues.dat       the report's figures, one 'key value' a line (nan: n/a)
///   meanSurface.dat, rollerProfile.dat (jump)   the window-mean surface, the roller profile
///   plots.gp, *.png        gnuplot script and pictures (when gnuplot is installed)

#include "SampleSettings.hpp"

#include "sampling/Report.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace wcsph::jumpSample {

struct RunOptions {
    std::filesystem::path caseDir = ".";
    /// The selected write times (value, folder name), in time order.
    std::vector<std::pair<Scalar, std::string>> times;
    bool plots = true; ///< false: skip gnuplot whatever jumpSampleDict says
};

struct RunResult {
    sampling::Report report{""};
    sampling::ReportValues values; ///< reportValues.dat
    std::filesystem::path outputDir;
    std::vector<std::filesystem::path> pngs; ///< pictures made (empty without gnuplot)
};

/// Sample the times, write the outputs and return the report. Progress lines go to 'log'.
/// Throws wcsph::Error (InputError for bad files) on failure.
RunResult run(const SampleSettings& settings, const RunOptions& options, std::ostream& log);

/// "Wrote <case>/postProcessing/jumpSample/report.dat" and the pictures, one a line.
void printWritten(const RunResult& result, std::ostream& log);

/// The write times whose values fall in the averaging window (indices into 'times').
/// Throws InputError (at the averaging entry) when the window holds no time.
std::vector<std::size_t> windowIndices(const Averaging& averaging,
                                       const std::vector<Scalar>& times);

} // namespace wcsph::jumpSample
