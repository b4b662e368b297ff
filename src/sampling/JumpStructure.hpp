#pragma once
/// \file JumpStructure.hpp
/// \brief The jump report's figures beyond the conjugate depths, from the window: the
/// mean surface and its fluctuation, the top-layer velocity, the roller and jump lengths
/// with their literature values, the relative head loss, the toe's oscillation and the
/// pressure noise (definitions, sources and ranges of validity in doc/jumpSample.md).

#include "core/Types.hpp"
#include "sampling/DepthProfile.hpp"
#include "sampling/JumpAnalysis.hpp"
#include "sampling/Oscillation.hpp"
#include "sampling/RollerAnalysis.hpp"
#include "sampling/SurfaceStatistics.hpp"

#include <vector>

namespace wcsph::sampling {

/// The window's raw surfaces and binned particle sums, one entry per window time.
struct StructureInput {
    std::vector<DepthProfile> profiles;
    std::vector<BinnedSums> surfaceU;          ///< surfaceVelocitySums
    std::vector<BinnedSums> pressureDeviation; ///< pressureDeviationSums
};

struct JumpStructure {
    SurfaceWindow surface;               ///< mean surface and RMS of eta
    std::vector<Scalar> surfaceVelocity; ///< mean top-layer u, pooled over surfaceLayer [m/s]
    RollerResult roller;

    // Literature values from the nominal h1, Fr1 (and Belanger's h2) [m].
    Scalar rollerHager = 0;       ///< Hager et al. 1990, Fr1 >= 2.5
    Scalar rollerWangChanson = 0; ///< Wang & Chanson 2015, 3.8 < Fr1 < 10
    Scalar jumpUSBR = 0;          ///< 6 h2, 4 < Fr1 < 20
    Scalar jumpSilvester = 0;     ///< 9.75 h1 (Fr1 - 1)^1.01

    // Relative head loss (E1 - E2) / E1.
    Scalar headLossMeasured = 0;      ///< E = h + q^2/(2 g h^2), measured h1, h2, q inflow
    Scalar headLossExactMeasured = 0; ///< (Y-1)^3/(2Y(2+Fr^2)), Y = h2/h1 and Fr measured
    Scalar headLossExactBelanger = 0; ///< same with h1 and Belanger's h2, nominal Fr1

    Oscillation toe; ///< of the toe series of the window (JumpResult::toe)

    Scalar fluctuationDownstream = 0; ///< mean over the downstream range of RMS eta [m]
    Scalar fluctuationMax = 0;        ///< largest RMS eta from the toe to the range end [m]
    Scalar fluctuationMaxX = 0;       ///< its x [m]

    Scalar noiseSubcritical = 0; ///< pressure noise over the downstream range
    Scalar noiseRoller = 0;      ///< over toe .. toe + Lr (NaN without a roller)
};

/// Toe samples with fewer than this many are too few for a frequency.
inline constexpr std::size_t minOscillationSamples = 8;

/// 'jr' is analyseJump of the same window; the pressure sums must be normalised by
/// rho0 g h1 (nominal h1).
JumpStructure analyseStructure(const StructureInput& in, const JumpParams& params,
                               const JumpResult& jr);

} // namespace wcsph::sampling
