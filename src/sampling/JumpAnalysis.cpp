#include "sampling/JumpAnalysis.hpp"

#include "sampling/Hydraulics.hpp"

#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace wcsph::sampling {

namespace {
constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

/// Mean of the finite values (NaN when there are none) and their count.
std::pair<Scalar, std::size_t> finiteMean(const std::vector<Scalar>& v) {
    Scalar sum = 0;
    std::size_t n = 0;
    for (Scalar x : v) {
        if (std::isfinite(x)) {
            sum += x;
            ++n;
        }
    }
    return {n > 0 ? sum / static_cast<Scalar>(n) : nan, n};
}

/// Undular crests of one smoothed profile: from the toe-level crossing to the end of the
/// downstream range.
std::vector<Crest> undularCrests(const DepthProfile& s, const JumpParams& params) {
    const auto front = firstRise(s, toeLevel(params), params.toeSearchFrom);
    if (!front) {
        return {};
    }
    return findCrests(s, *front, params.downstream.to, params.crestProminence);
}
} // namespace

Scalar toeLevel(const JumpParams& params) { return params.h1 + 0.5 * (params.h2 - params.h1); }

std::optional<Scalar> jumpToe(const DepthProfile& profile, const JumpParams& params) {
    const DepthProfile s = smoothed(profile, params.smoothing);
    if (!params.undular) {
        return firstRise(s, toeLevel(params), params.toeSearchFrom);
    }
    const std::vector<Crest> crests = undularCrests(s, params);
    if (crests.empty()) {
        return std::nullopt;
    }
    return crests.front().x;
}

JumpResult analyseJump(const std::vector<JumpSample>& window, const JumpParams& params) {
    JumpResult r;
    r.samples = window.size();
    std::vector<Scalar> h1s, h2s, qIns, qUps, qOuts;
    for (const JumpSample& s : window) {
        h1s.push_back(meanDepth(s.profile, params.upstream.from, params.upstream.to));
        h2s.push_back(meanDepth(s.profile, params.downstream.from, params.downstream.to));
        qIns.push_back(s.qIn);
        qUps.push_back(s.qUpstream);
        qOuts.push_back(s.qOut);
    }
    r.h1 = finiteMean(h1s).first;
    r.h2 = finiteMean(h2s).first;
    r.qIn = finiteMean(qIns).first;
    r.qUpstream = finiteMean(qUps).first;
    r.qOut = finiteMean(qOuts).first;
    r.U1 = r.qUpstream / r.h1;
    r.Fr1 = froude(r.U1, r.h1, params.g);
    r.h2FromMeasured = belanger(r.h1, r.Fr1);

    const auto energy = [&](Scalar h) { return specificEnergy(h, r.qIn / h, params.g); };
    r.energyLoss = energy(r.h1) - energy(r.h2);
    r.energyLossTheory = jumpHeadLoss(r.h1, r.h2);
    r.energyLossNominal = jumpHeadLoss(params.h1, params.h2);

    std::vector<Scalar> rollers, crestXs, crestHs, lambdas;
    for (const JumpSample& s : window) {
        r.times.push_back(s.t);
        const DepthProfile sm = smoothed(s.profile, params.smoothing);
        if (params.undular) {
            const std::vector<Crest> crests = undularCrests(sm, params);
            if (crests.empty()) {
                r.toe.push_back(nan);
                continue;
            }
            r.toe.push_back(crests.front().x);
            crestXs.push_back(crests.front().x);
            crestHs.push_back(crests.front().h);
            if (crests.size() >= 2) {
                lambdas.push_back((crests.back().x - crests.front().x) /
                                  static_cast<Scalar>(crests.size() - 1));
            }
        } else {
            const auto toe = firstRise(sm, toeLevel(params), params.toeSearchFrom);
            r.toe.push_back(toe ? *toe : nan);
            if (toe && std::isfinite(r.h2)) {
                const auto end = firstRise(sm, params.rollerLevel * r.h2, *toe);
                if (end) {
                    rollers.push_back(*end - *toe);
                }
            }
        }
    }
    std::tie(r.toeMean, r.toeFound) = finiteMean(r.toe);
    r.toeFit = fitLine(r.times, r.toe);
    std::tie(r.rollerLength, r.rollerFound) = finiteMean(rollers);

    r.crestX = r.crestDepth = r.crestAmplitude = r.crestEstimate = r.wavelength = nan;
    r.wavelengthTheory = nan;
    if (params.undular) {
        r.crestX = finiteMean(crestXs).first;
        r.crestDepth = finiteMean(crestHs).first;
        r.crestAmplitude = r.crestDepth - r.h2;
        const Scalar fr1 = froude(params.U1, params.h1, params.g);
        r.crestEstimate = params.h1 * fr1 * fr1;
        std::tie(r.wavelength, r.wavelengthFound) = finiteMean(lambdas);
        r.wavelengthTheory =
            stationaryWavelength(params.h1 * params.U1 / params.h2, params.h2, params.g);
        r.rollerLength = nan;
    }
    return r;
}

JumpResult analyseJumpAuto(const std::vector<JumpSample>& window, JumpParams& params,
                           bool& fellBack, std::size_t* undularToes) {
    fellBack = false;
    JumpResult r = analyseJump(window, params);
    if (undularToes != nullptr) {
        *undularToes = params.undular ? r.toeFound : 0;
    }
    if (!params.undular || !params.autoType || 2 * r.toeFound >= r.samples) {
        return r;
    }
    JumpParams full = params;
    full.undular = false;
    JumpResult f = analyseJump(window, full);
    if (f.toeFound <= r.toeFound) {
        return r;
    }
    params = full;
    fellBack = true;
    return f;
}

} // namespace wcsph::sampling
