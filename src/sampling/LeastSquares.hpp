#pragma once
/// \file LeastSquares.hpp
/// \brief Straight-line least-squares fit (GSL gsl_fit_linear), for drift and bore speeds.

#include "core/Types.hpp"

#include <vector>

namespace wcsph::sampling {

/// y = intercept + slope t, with the standard error of the slope from the residuals.
struct LinearFit {
    Scalar slope = 0;
    Scalar intercept = 0;
    Scalar slopeError = 0; ///< 1-sigma standard error of the slope (0 with 2 points)
    std::size_t n = 0;     ///< points used
    bool valid() const { return n >= 2; }
};

/// Fit the points (t[i], y[i]) whose y is finite (NaN marks a missing value, e.g. a time
/// where no toe was found). Fewer than 2 points or all t equal: n < 2, slope 0.
LinearFit fitLine(const std::vector<Scalar>& t, const std::vector<Scalar>& y);

} // namespace wcsph::sampling
