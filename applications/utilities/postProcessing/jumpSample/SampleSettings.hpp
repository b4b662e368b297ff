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

#include "generation/SolidGeometry.hpp"

#include <filesystem>
#include <memory>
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

/// A stilling basin (particleProperties blocks or gate): what the jump report adds.
struct BasinSettings {
    bool active = false;
    /// The apron ends at the first block's upstream end: the toe must stay upstream of it.
    Scalar apronEnd = 1e300;
    std::string firstBlock; ///< its name
    Scalar lastBlockEnd = 0; ///< the downstream end of the last block
    bool gate = false;
    Scalar gateX = 0, gateEnd = 0, opening = 0, contraction = 0.61;
    Scalar h0 = 0, U0 = 0;      ///< the reservoir's imposed depth and velocity (gate)
    sampling::XRange reservoir; ///< where its depth is measured (gate)
    /// controlDict's forces functions: their name (postProcessing/<name>) and patches.
    struct Force {
        std::string name;
        std::vector<std::string> patches;
    };
    std::vector<Force> forces;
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

    BasinSettings basin;
    /// A basin's solids (constant/particleProperties 'solids'): the exact distance of the
    /// fluid to the walls, as the solver's wall check measures it; null: the ghosts' rule.
    std::shared_ptr<const generation::SolidGeometry> solids;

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
/// controlDictFile: its forces functions are the structures' forces of a basin (absent: none).
SampleSettings parseSettings(const io::Dictionary& sampleDict, const io::Dictionary& properties,
                             const std::filesystem::path& controlDictFile = {});

/// Read <case>/system/jumpSampleDict (optional: defaults when absent) and
/// <case>/constant/particleProperties (required), and parse them.
SampleSettings readSettings(const std::filesystem::path& caseDir);

/// The bed, blocks and gate of constant/particleProperties (jumpGenerate's basin), or the
/// level bed at y = 0.
sampling::Floor readFloor(const io::Dictionary& particleProperties, Scalar yMax);

/// The keys jumpSampleDict accepts at the top level.
const std::vector<std::string>& topLevelKeys();

} // namespace wcsph::jumpSample
