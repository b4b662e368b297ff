#pragma once
/// \file SurfaceStatistics.hpp
/// \brief Window statistics on the probe points of the surface profile: the time-mean
/// surface and its RMS fluctuation, and particle quantities binned by x (the surface
/// velocity of the top layer, the deviation of the pressure from hydrostatic).
///
/// Particle quantities are kept as sums and counts per probe bin (bins of the probe spacing
/// centred on the probes), not as means: a window pools its times by adding the sums, and a
/// moving average pools neighbouring bins the same way, so that an empty or thinly populated
/// bin (one particle in a dx-wide bin of the top layer) weighs by its count, not as a full
/// sample. Definitions in doc/jumpSample.md.

#include "core/Types.hpp"
#include "sampling/Floor.hpp"
#include "particles/ParticleSet.hpp"
#include "sampling/DepthProfile.hpp"

#include <vector>

namespace wcsph::sampling {

/// Sums and counts per probe bin.
struct BinnedSums {
    std::vector<Scalar> sum;
    std::vector<Scalar> count;

    explicit BinnedSums(std::size_t n = 0) : sum(n, 0), count(n, 0) {}
    std::size_t size() const { return sum.size(); }
    /// Add another set of the same size (throws Error otherwise).
    void add(const BinnedSums& other);
};

/// Bin of x on the uniform probes xs (the nearest probe), or -1 outside the bins or when
/// there are fewer than two probes.
long probeBin(const std::vector<Scalar>& xs, Scalar x);

/// Top-layer x-velocity: for each fluid particle with y >= floor(x) + eta(x) - layer, where eta
/// is the surface depth interpolated at the particle's x, add u_x to its probe bin.
BinnedSums surfaceVelocitySums(const ParticleSet& ps, const DepthProfile& surface, Scalar layer,
                               const Floor& floor);

/// Pressure deviation from hydrostatic: for each fluid particle add
/// ((p - rho0 g (floor(x) + eta(x) - y)) / pRef)^2 to its probe bin (eta interpolated at x).
BinnedSums pressureDeviationSums(const ParticleSet& ps, const DepthProfile& surface,
                                 Scalar rho0, Scalar g, Scalar pRef, const Floor& floor);

/// Pooled moving average: at each probe, the sum of the sums over the bins within width/2
/// divided by the sum of their counts (NaN where that count is 0). width <= 0: each bin alone.
std::vector<Scalar> pooledMean(const BinnedSums& bins, const std::vector<Scalar>& xs,
                               Scalar width);

/// sqrt(sum of the sums / sum of the counts) over the bins with x in the range (NaN when
/// the range holds no sample): the RMS of a binned squared quantity.
Scalar pooledRms(const BinnedSums& bins, const std::vector<Scalar>& xs, const XRange& range);

/// The mean over the times of pooledRms(perTime[k], xs, range), over the times where it is
/// finite (NaN when none): a per-time RMS over the particles, averaged over a window.
Scalar meanPooledRms(const std::vector<BinnedSums>& perTime, const std::vector<Scalar>& xs,
                     const XRange& range);

/// Mean surface and its fluctuation over a window of profiles on the same probes.
struct SurfaceWindow {
    DepthProfile mean;      ///< time mean of eta at each probe
    std::vector<Scalar> rms; ///< RMS over time of eta about that mean at each probe
};

/// Throws Error when the profiles are on different probes; empty input: empty result.
SurfaceWindow surfaceWindow(const std::vector<DepthProfile>& profiles);

/// Mean of v over the probes with x in the range (NaN when there are none).
Scalar rangeMean(const std::vector<Scalar>& v, const std::vector<Scalar>& xs,
                 const XRange& range);

/// Probe of the largest finite v with x in the range (-1 when there is none).
long rangeArgMax(const std::vector<Scalar>& v, const std::vector<Scalar>& xs,
                 const XRange& range);

} // namespace wcsph::sampling
