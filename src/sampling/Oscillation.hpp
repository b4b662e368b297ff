#pragma once
/// \file Oscillation.hpp
/// \brief Amplitude and dominant frequency of a sampled series (the toe position over the
/// write times of the window).
///
/// - The series is detrended by its least-squares line (the drift), so that a drifting toe
///   does not read as a low-frequency oscillation.
/// - rms: the RMS of the residuals about that line.
/// - frequency: the peak of the periodogram P(f) = |SUM_j r_j exp(-2 pi i f t_j)|^2 of the
///   residuals r_j, evaluated at the actual times (a write interval that is not exactly
///   uniform is no error), on a grid 8 times finer than 1/T between 1/T and the Nyquist
///   frequency, with the peak refined by the parabola through its grid point and the two
///   neighbours. T = n dt, dt the median interval.
/// - Nyquist = 1/(2 dt): faster oscillations alias below it, so a report must say it.
/// NaN (n/a) for the rms with fewer than 3 samples, and for the frequency with fewer than
/// minSamples (the periodogram of a handful of points has no meaningful peak).

#include "core/Types.hpp"

#include <vector>

namespace wcsph::sampling {

struct Oscillation {
    std::size_t n = 0;  ///< finite samples used
    Scalar rms = 0;     ///< RMS about the least-squares line (NaN: too few samples)
    Scalar frequency = 0; ///< dominant frequency [Hz] (NaN: too few samples)
    Scalar nyquist = 0;   ///< 1 / (2 median dt) [Hz] (NaN with fewer than 2 samples)
    Scalar resolution = 0; ///< 1 / T [Hz], the width of a periodogram peak
};

/// The samples (t[i], y[i]) with finite y; t in increasing order.
Oscillation analyseOscillation(const std::vector<Scalar>& t, const std::vector<Scalar>& y,
                               std::size_t minSamples = 8);

} // namespace wcsph::sampling
