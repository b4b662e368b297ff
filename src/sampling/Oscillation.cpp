#include "sampling/Oscillation.hpp"

#include "core/Error.hpp"
#include "sampling/LeastSquares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace wcsph::sampling {

namespace {
constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

Scalar power(const std::vector<Scalar>& t, const std::vector<Scalar>& r, Scalar f) {
    Scalar re = 0, im = 0;
    const Scalar w = 2 * std::numbers::pi * f;
    for (std::size_t j = 0; j < t.size(); ++j) {
        re += r[j] * std::cos(w * t[j]);
        im -= r[j] * std::sin(w * t[j]);
    }
    return re * re + im * im;
}
} // namespace

Oscillation analyseOscillation(const std::vector<Scalar>& tIn, const std::vector<Scalar>& yIn,
                               std::size_t minSamples) {
    if (tIn.size() != yIn.size()) {
        throw Error("analyseOscillation: t and y differ in length");
    }
    std::vector<Scalar> t, y;
    for (std::size_t i = 0; i < tIn.size(); ++i) {
        if (std::isfinite(tIn[i]) && std::isfinite(yIn[i])) {
            t.push_back(tIn[i]);
            y.push_back(yIn[i]);
        }
    }
    Oscillation o;
    o.n = t.size();
    o.rms = o.frequency = o.nyquist = o.resolution = nan;
    if (o.n < 2) {
        return o;
    }
    std::vector<Scalar> dts;
    for (std::size_t i = 1; i < t.size(); ++i) {
        dts.push_back(t[i] - t[i - 1]);
    }
    std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
    const Scalar dt = dts[dts.size() / 2];
    if (!(dt > 0)) {
        return o;
    }
    o.nyquist = 0.5 / dt;
    o.resolution = 1 / (static_cast<Scalar>(o.n) * dt);
    if (o.n < 3) {
        return o;
    }
    const LinearFit fit = fitLine(t, y);
    std::vector<Scalar> r(o.n);
    Scalar ss = 0;
    for (std::size_t j = 0; j < o.n; ++j) {
        r[j] = y[j] - (fit.valid() ? fit.intercept + fit.slope * t[j] : y[j]);
        ss += r[j] * r[j];
    }
    o.rms = std::sqrt(ss / static_cast<Scalar>(o.n));
    if (o.n < std::max<std::size_t>(minSamples, 3) || !(o.rms > 0)) {
        return o;
    }
    // Periodogram on a grid 8x finer than 1/T from 1/T to Nyquist; the times are shifted to
    // start at 0 so that the phases stay accurate for late windows.
    const Scalar t0 = t.front();
    for (Scalar& tj : t) {
        tj -= t0;
    }
    const Scalar step = o.resolution / 8;
    const auto nf = static_cast<std::size_t>(std::floor((o.nyquist - o.resolution) / step)) + 1;
    std::vector<Scalar> P(nf);
    std::size_t best = 0;
    for (std::size_t k = 0; k < nf; ++k) {
        P[k] = power(t, r, o.resolution + static_cast<Scalar>(k) * step);
        if (P[k] > P[best]) {
            best = k;
        }
    }
    Scalar shift = 0;
    if (best > 0 && best + 1 < nf) {
        const Scalar curv = P[best - 1] - 2 * P[best] + P[best + 1];
        if (curv < 0) {
            shift = 0.5 * (P[best - 1] - P[best + 1]) / curv;
        }
    }
    o.frequency = o.resolution + (static_cast<Scalar>(best) + shift) * step;
    return o;
}

} // namespace wcsph::sampling
