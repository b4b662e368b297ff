#include "sampling/LeastSquares.hpp"

#include "core/Error.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>

namespace wcsph::sampling {

LinearFit fitLine(const std::vector<Scalar>& t, const std::vector<Scalar>& y) {
    if (t.size() != y.size()) {
        throw Error("fitLine: t and y differ in length");
    }
    std::vector<double> ts, ys;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (std::isfinite(y[i]) && std::isfinite(t[i])) {
            ts.push_back(t[i]);
            ys.push_back(y[i]);
        }
    }
    LinearFit fit;
    if (ts.size() < 2) {
        fit.n = ts.size();
        fit.intercept = ts.empty() ? 0 : ys.front();
        return fit;
    }
    double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
    gsl_set_error_handler_off();
    const int status = gsl_fit_linear(ts.data(), 1, ys.data(), 1, ts.size(), &c0, &c1, &cov00,
                                      &cov01, &cov11, &sumsq);
    if (status != GSL_SUCCESS || !std::isfinite(c1)) {
        // All t equal: no slope can be fitted.
        fit.n = 1;
        fit.intercept = ys.front();
        return fit;
    }
    fit.slope = c1;
    fit.intercept = c0;
    fit.n = ts.size();
    // gsl's cov11 is sumsq/(n-2) times (X^T X)^-1: the usual standard error; 0 for n = 2.
    fit.slopeError = ts.size() > 2 ? std::sqrt(std::max(0.0, cov11)) : 0;
    return fit;
}

} // namespace wcsph::sampling
