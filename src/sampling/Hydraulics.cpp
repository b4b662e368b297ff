#include "sampling/Hydraulics.hpp"

#include "core/Error.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <functional>

namespace wcsph::sampling {

Scalar froude(Scalar U, Scalar h, Scalar g) { return U / std::sqrt(g * h); }

Scalar belanger(Scalar h1, Scalar Fr1) {
    return 0.5 * h1 * (std::sqrt(1 + 8 * Fr1 * Fr1) - 1);
}

Scalar jumpHeadLoss(Scalar h1, Scalar h2) {
    return (h2 - h1) * (h2 - h1) * (h2 - h1) / (4 * h1 * h2);
}

Scalar headLossRatio(Scalar Y, Scalar Fr1) {
    return (Y - 1) * (Y - 1) * (Y - 1) / (2 * Y * (2 + Fr1 * Fr1));
}

Scalar rollerLengthHager(Scalar h1, Scalar Fr1) { return h1 * (-12 + 160 * std::tanh(Fr1 / 20)); }

Scalar rollerLengthWangChanson(Scalar h1, Scalar Fr1) { return 6 * h1 * (Fr1 - 1); }

Scalar jumpLengthSilvester(Scalar h1, Scalar Fr1) {
    return Fr1 >= 1 ? 9.75 * h1 * std::pow(Fr1 - 1, 1.01) : std::nan("");
}

Scalar hagerProfile(Scalar xOverLr) { return std::tanh(1.5 * xOverLr); }

Scalar specificEnergy(Scalar h, Scalar U, Scalar g) { return h + U * U / (2 * g); }

Scalar criticalDepth(Scalar q, Scalar g) { return std::cbrt(q * q / g); }

namespace {

/// Brent root of f on [a, b] with GSL.
Scalar findRoot(const std::function<double(double)>& f, double a, double b) {
    gsl_function F;
    F.function = [](double x, void* p) { return (*static_cast<std::function<double(double)>*>(p))(x); };
    F.params = const_cast<std::function<double(double)>*>(&f);
    gsl_set_error_handler_off();
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (gsl_root_fsolver_set(s, &F, a, b) != GSL_SUCCESS) {
        gsl_root_fsolver_free(s);
        throw Error("hydraulics: root not bracketed");
    }
    double r = 0.5 * (a + b);
    for (int it = 0; it < 200; ++it) {
        gsl_root_fsolver_iterate(s);
        r = gsl_root_fsolver_root(s);
        const double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
        if (gsl_root_test_interval(lo, hi, 0, 1e-14) == GSL_SUCCESS) {
            break;
        }
    }
    gsl_root_fsolver_free(s);
    return r;
}

} // namespace

Scalar stationaryWavelength(Scalar U, Scalar h, Scalar g) {
    const Scalar Fr2 = U * U / (g * h);
    if (Fr2 >= 1 || Fr2 <= 0) {
        return 0;
    }
    // tanh(kh)/(kh) = Fr^2, for kh in (0, inf): decreasing from 1 to 0.
    const auto f = [Fr2](double kh) { return std::tanh(kh) / kh - Fr2; };
    const Scalar kh = findRoot(f, 1e-9, 1.0 / Fr2 + 10);
    return 2 * M_PI * h / kh;
}

StokerSolution stoker(Scalar h0, Scalar h1, Scalar g) {
    if (!(h0 > h1 && h1 > 0)) {
        throw Error("stoker: needs h0 > h1 > 0");
    }
    const auto state = [h1, g](double S) {
        const double r = std::sqrt(1 + 8 * S * S / (g * h1));
        StokerSolution st;
        st.S = S;
        st.hm = 0.5 * h1 * (r - 1);
        st.um = S - g * h1 / (4 * S) * (1 + r);
        return st;
    };
    const auto f = [&](double S) {
        const StokerSolution st = state(S);
        return st.um + 2 * std::sqrt(g * st.hm) - 2 * std::sqrt(g * h0);
    };
    const double c1 = std::sqrt(g * h1);
    const double S = findRoot(f, c1 * (1 + 1e-9), 10 * std::sqrt(g * h0));
    return state(S);
}

} // namespace wcsph::sampling
