#pragma once
/// \file Plots.hpp
/// \brief PNG pictures with gnuplot, run as an external program on a generated script
/// (postProcessing/jumpSample/plots.gp, kept so that a user can rerun or edit it). The
/// pngcairo terminal is used when gnuplot has it, else png. Without gnuplot the plots are
/// skipped with a warning: a missing plotter never fails the report.

#include "core/Types.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace wcsph::jumpSample {

struct PlotRequest {
    std::filesystem::path dir;             ///< postProcessing/jumpSample
    std::string title;                     ///< case name and report type
    std::vector<std::string> profileTimes; ///< folders holding surface.dat
    std::vector<std::pair<std::string, Scalar>> levels; ///< reference depths ("h1", 0.01)
    std::vector<std::string> fieldTimes;   ///< folders holding particles.dat
    Scalar xMin = 0, xMax = 1;             ///< [m]
    Scalar yMax = 0.05;                    ///< top of the pictures [m]
    Scalar pointSize = 0.3;                ///< gnuplot point size of the field pictures
    /// Solid outlines drawn grey in the field pictures (a basin's blocks and gate; the bed
    /// polyline as a closed outline down to the bottom of the picture).
    std::vector<std::vector<Vector2>> solids;
};

/// The gnuplot script; 'pngs' receives the final names of the pictures it makes (each is
/// written to <name>.tmp and renamed by makePlots, so a failed run leaves no half picture).
std::string plotScript(const PlotRequest& request, std::vector<std::string>& pngs);

/// True when a gnuplot executable is on PATH.
bool haveGnuplot();

/// Write plots.gp, run gnuplot, rename the pictures into place. Returns the pictures made;
/// warnings (no gnuplot, gnuplot failed: see gnuplot.log) go to 'log'.
std::vector<std::filesystem::path> makePlots(const PlotRequest& request, std::ostream& log);

} // namespace wcsph::jumpSample
