#include "sampling/JumpStructure.hpp"

#include "core/Error.hpp"
#include "sampling/Hydraulics.hpp"

#include <cmath>
#include <limits>

namespace wcsph::sampling {

namespace {
constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
} // namespace

JumpStructure analyseStructure(const StructureInput& in, const JumpParams& p,
                               const JumpResult& jr) {
    JumpStructure st;
    st.surface = surfaceWindow(in.profiles);
    const std::vector<Scalar>& xs = st.surface.mean.x;

    BinnedSums u(xs.size());
    for (const BinnedSums& b : in.surfaceU) {
        u.add(b);
    }
    // Pooled over a square of the top layer: surfaceLayer deep and surfaceLayer wide (2 dx by
    // default, the resolution of the SPH field itself): the model's roller at h1/dx = 4-5 is
    // only a few dx long, and a pooling over the profile smoothing (h1) would hide it.
    st.surfaceVelocity = pooledMean(u, xs, p.surfaceLayer);

    RollerParams rp;
    rp.h1 = jr.h1;
    rp.h2 = jr.h2;
    rp.toeSearchFrom = p.toeSearchFrom;
    rp.searchTo = p.downstream.to;
    rp.smoothing = p.smoothing;
    rp.rollerLevel = p.rollerLevel;
    rp.jumpLevel = p.jumpLevel;
    rp.crestProminence = p.crestProminence;
    st.roller = analyseRoller(st.surface.mean, st.surfaceVelocity, rp);

    const Scalar fr1 = froude(p.U1, p.h1, p.g);
    st.rollerHager = rollerLengthHager(p.h1, fr1);
    st.rollerWangChanson = rollerLengthWangChanson(p.h1, fr1);
    st.jumpUSBR = 6 * p.h2;
    st.jumpSilvester = jumpLengthSilvester(p.h1, fr1);

    // One Froude number for both measured ratios: the inflow-section q over the measured
    // h1, so that E1 = h1 (1 + Fr^2/2) is the same E1 in both and they differ only by
    // E1 - E2 against (h2 - h1)^3 / (4 h1 h2).
    const Scalar E1 = specificEnergy(jr.h1, jr.qIn / jr.h1, p.g);
    st.headLossMeasured = jr.energyLoss / E1;
    const Scalar frIn = froude(jr.qIn / jr.h1, jr.h1, p.g);
    st.headLossExactMeasured = headLossRatio(jr.h2 / jr.h1, frIn);
    st.headLossExactBelanger = headLossRatio(p.h2 / p.h1, fr1);

    st.toe = analyseOscillation(jr.times, jr.toe, minOscillationSamples);

    st.fluctuationDownstream = rangeMean(st.surface.rms, xs, p.downstream);
    const Scalar from = std::isfinite(st.roller.toe) ? st.roller.toe : p.upstream.to;
    const long iMax = rangeArgMax(st.surface.rms, xs, {from, p.downstream.to});
    st.fluctuationMax = iMax >= 0 ? st.surface.rms[static_cast<std::size_t>(iMax)] : nan;
    st.fluctuationMaxX = iMax >= 0 ? xs[static_cast<std::size_t>(iMax)] : nan;

    st.noiseSubcritical = meanPooledRms(in.pressureDeviation, xs, p.downstream);
    const Scalar Lr = st.roller.hager.length;
    st.noiseRoller = std::isfinite(Lr) && Lr > 0
                         ? meanPooledRms(in.pressureDeviation, xs,
                                         {st.roller.toe, st.roller.toe + Lr})
                         : nan;
    return st;
}

} // namespace wcsph::sampling
