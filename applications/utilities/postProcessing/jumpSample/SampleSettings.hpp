#pragma once
/// \file SampleSettings.hpp
/// \brief jumpSample's settings: system/jumpSampleDict over the defaults that
/// constant/particleProperties (written by jumpGenerate) implies. Every key is documented in
/// doc/jumpSample.md; unknown keys are errors with a suggestion.

#include "core/Types.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "sampling/DamBreakAnalysis.hpp"
#include "sampling/FreeSurface.hpp"
#include "sampling/JumpAnalysis.hpp"
#include "sampling/TankAnalysis.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcsph::jumpSample {

enum class ReportType { jump, tank, damBreak };

const char* reportName(ReportType t);

/// Which write times the report's means and fits use.
struct Averaging {
    enum class Mode { lastFraction, interval, lastTime } mode = Mode::lastFraction;
    Scalar fraction = 0.25; ///< lastFraction: the last fraction of the sampled time span
    Scalar startTime = 0;   ///< interval [startTime, endTime] [s]
    Scalar endTime = 1e300;
    /// Where the window came from, for the "no time in the window" error.
    std::string file;
    int line = 0;
};

struct PlotSettings {
    bool enabled = true;
    std::vector<Scalar> fieldTimes; ///< |U| and rho pictures at the nearest write times
    int profiles = 3;               ///< surfaceProfile.png shows the last N surfaces
};

struct SampleSettings {
    ReportType type = ReportType::jump;
    std::string caseType; ///< particleProperties type: channel | tank

    // Case constants (particleProperties).
    Scalar dx = 0.001;
    Scalar rho0 = 1000;
    Scalar g = 9.81;
    Scalar length = 1.4; ///< fluid domain [0, L]
    Scalar yMax = 1;     ///< top of the solver domain: the surface scans stop there
    Label initialParticles = -1; ///< non-wall particles at time 0 (-1 when unknown)

    std::vector<Scalar> sections; ///< depth probes [m]
    Averaging averaging;
    Scalar profileFrom = 0, profileTo = 1.4, profileSpacing = 0.001;
    sampling::SurfaceParams surface;

    // Jump report.
    sampling::JumpParams jump;
    Scalar inflowSection = 0, outflowSection = 0, sectionWidth = 0; ///< discharge bands [m]
    Scalar continuityDepth = 0; ///< h1 U1 / U2 from particleProperties (0 when absent)
    Scalar U2 = 0;

    sampling::DamBreakParams damBreak;
    sampling::TankParams tank;
    PlotSettings plots;
};

/// The default upstream range of a jump: [0.05 L, max(min(0.25 L, jumpPosition / 2),
/// 0.05 L + 2 h1)].
sampling::XRange defaultUpstream(Scalar L, Scalar jumpPosition, Scalar h1);
/// The default downstream range of a jump: [min(max(0.75 L, jumpPosition + 8 h2), 0.85 L),
/// 0.95 L].
sampling::XRange defaultDownstream(Scalar L, Scalar jumpPosition, Scalar h2);

/// Settings from the two parsed dictionaries (throws InputError naming file, line, key).
SampleSettings parseSettings(const io::Dictionary& sampleDict, const io::Dictionary& properties);

/// Read <case>/system/jumpSampleDict (optional: defaults when absent) and
/// <case>/constant/particleProperties (required), and parse them.
SampleSettings readSettings(const std::filesystem::path& caseDir);

/// The keys jumpSampleDict accepts at the top level.
const std::vector<std::string>& topLevelKeys();

} // namespace wcsph::jumpSample
