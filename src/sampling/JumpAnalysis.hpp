#pragma once
/// \file JumpAnalysis.hpp
/// \brief The conjugate-depth report of a hydraulic jump, from depth profiles over a time
/// window (definitions in doc/jumpSample.md).
///
/// - Upstream / downstream depths h1, h2: the window mean of meanDepth over the upstream /
///   downstream x range.
/// - Toe (full jump): the first x >= toeSearchFrom where the smoothed depth reaches
///   h1 + 0.5 (h2 - h1), with the nominal h1 and Belanger's h2. Roller end: the first x past
///   the toe where the smoothed depth reaches rollerLevel times the measured downstream depth;
///   roller length = end - toe, averaged over the times where both were found.
/// - Toe (undular jump): the first crest past that same level crossing; its amplitude is the
///   crest depth minus the measured downstream depth; the wavelength is the mean crest spacing
///   from the first crest to the end of the downstream range.
/// - Drift: slope of a least-squares line through toe(t) over the window.
/// - Energy loss: E1 - E2 with E = h + q^2 / (2 g h^2), the measured depths and the measured
///   inflow discharge, against (h2 - h1)^3 / (4 h1 h2) of the measured depths and of the
///   nominal ones.

#include "core/Types.hpp"
#include "sampling/DepthProfile.hpp"
#include "sampling/LeastSquares.hpp"

#include <optional>
#include <vector>

namespace wcsph::sampling {

struct JumpParams {
    Scalar h1 = 0.01;        ///< nominal inflow depth [m]
    Scalar U1 = 0.589;       ///< nominal inflow velocity [m/s]
    Scalar g = 9.81;         ///< [m/s2]
    Scalar h2 = 0;           ///< Belanger's conjugate depth of (h1, U1) [m]
    Scalar length = 1.4;     ///< flume length L [m]
    XRange upstream;         ///< range of the upstream mean depth [m]
    XRange downstream;       ///< range of the downstream mean depth [m]
    Scalar smoothing = 0.01; ///< moving-average width of the feature searches [m]
    Scalar toeSearchFrom = 0; ///< x where the toe search starts [m]
    bool undular = false;    ///< undular jump: toe = first crest, report the wave train
    /// The type was chosen from Fr1 (jump.type auto): an undular analysis that finds no
    /// crest at most write times is redone as a full jump's (analyseJumpAuto).
    bool autoType = false;
    Scalar crestProminence = 0.0005; ///< hysteresis of the crest search [m]
    Scalar rollerLevel = 0.95; ///< roller end at this fraction of the downstream depth
    Scalar jumpLevel = 0.99;   ///< jump end at this fraction of the downstream depth
    Scalar surfaceLayer = 0.002; ///< top layer of the surface velocity: within this of eta [m]
    Scalar jumpPosition = 0.7; ///< x of the initial jump (particleProperties) [m]
};

/// Depth profile and discharges at one write time.
struct JumpSample {
    Scalar t = 0;
    DepthProfile profile; ///< raw (unsmoothed) surface depths
    Scalar qIn = 0;       ///< discharge at the inflow section [m2/s]
    Scalar qUpstream = 0; ///< discharge averaged over the upstream range [m2/s]
    Scalar qOut = 0;      ///< discharge at the outflow section [m2/s]
};

/// Level whose first crossing marks the toe: h1 + 0.5 (h2 - h1).
Scalar toeLevel(const JumpParams& params);

/// Toe of one profile (raw depths, smoothed here with params.smoothing); empty when no toe
/// is found (a jump washed out of the flume).
std::optional<Scalar> jumpToe(const DepthProfile& profile, const JumpParams& params);

struct JumpResult {
    std::size_t samples = 0;
    Scalar h1 = 0, h2 = 0;            ///< measured mean depths [m]
    Scalar qIn = 0, qUpstream = 0, qOut = 0; ///< window-mean discharges [m2/s]
    Scalar U1 = 0, Fr1 = 0;           ///< measured upstream: qUpstream / h1, U1 / sqrt(g h1)
    Scalar h2FromMeasured = 0;        ///< Belanger depth of the measured (h1, Fr1) [m]
    std::vector<Scalar> times, toe;   ///< toe per window time (NaN where not found)
    std::size_t toeFound = 0;
    Scalar toeMean = 0;               ///< NaN when never found
    LinearFit toeFit;                 ///< toe(t): slope = drift speed [m/s]
    Scalar rollerLength = 0;          ///< NaN when never found (full jump only)
    std::size_t rollerFound = 0;
    Scalar energyLoss = 0;            ///< E1 - E2 measured [m]
    Scalar energyLossTheory = 0;      ///< (h2 - h1)^3/(4 h1 h2), measured depths [m]
    Scalar energyLossNominal = 0;     ///< same with the nominal h1 and Belanger h2 [m]
    // Undular jump (NaN when not undular or not found):
    Scalar crestX = 0;                ///< mean first-crest position [m]
    Scalar crestDepth = 0;            ///< mean first-crest depth [m]
    Scalar crestAmplitude = 0;        ///< crestDepth - h2 [m]
    Scalar crestEstimate = 0;         ///< solitary-wave estimate h1 Fr1^2 (nominal) [m]
    Scalar wavelength = 0;            ///< mean crest spacing [m]
    std::size_t wavelengthFound = 0;  ///< times with at least two crests
    Scalar wavelengthTheory = 0;      ///< stationaryWavelength(q/h2, h2, g), nominal [m]
};

/// Analyse the samples of the averaging window (in time order).
JumpResult analyseJump(const std::vector<JumpSample>& window, const JumpParams& params);

/// analyseJump, but with params.autoType an undular analysis whose first crest is missing at
/// more than half of the write times is redone with the full jump's toe (the first rise to
/// h1 + (h2 - h1)/2), when that finds more toes: a weak jump whose undulations the
/// numerical dissipation has smoothed away still has a toe. 'params' becomes the analysis
/// used; fellBack says whether it changed; undularToes (if given) gets the times at which
/// the undular analysis found its first crest.
JumpResult analyseJumpAuto(const std::vector<JumpSample>& window, JumpParams& params,
                           bool& fellBack, std::size_t* undularToes = nullptr);

} // namespace wcsph::sampling
