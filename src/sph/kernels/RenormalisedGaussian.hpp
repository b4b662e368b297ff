#pragma once
/// \file RenormalisedGaussian.hpp
/// \brief The truncated, shifted and renormalised Gaussian kernel (support 3h).

#include "sph/kernels/ExpNonPositive.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/kernels/KernelBase.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace wcsph::kernels {

/// Gaussian truncated at 3h and shifted so that W(3h) = 0 (C0-continuous), normalised to
/// integrate to exactly 1 on its support (physics.md 3.1):
///   W = [exp(-q^2) - e^-9] / (pi h^2 (1 - 10 e^-9)),  q = r/h <= 3.
/// The gradient is that of the shifted function: dW/dr = -2 r/h^2 exp(-q^2) / norm.
class RenormalisedGaussian : public KernelBase<RenormalisedGaussian> {
public:
    static constexpr const char* name = "renormalisedGaussian";
    static constexpr double qMax = 3.0;

    /// The cut is widened by a relative 1e-10 so that lattice nodes lying exactly on the
    /// support circle (4 dx at h = 4/3 dx) are always inside, whatever the round-off: F does
    /// not vanish at 3h (the kernel is C0), so including them or not must not depend on x vs y.
    explicit RenormalisedGaussian(double h)
        : KernelBase(h, qMax * h, qMax * qMax * h * h * (1.0 + 1e-10)), invH2_(1.0 / (h * h)) {
        const double e9 = std::exp(-9.0);
        norm_ = 1.0 / (std::numbers::pi * h * h * (1.0 - 10.0 * e9));
        shift_ = e9;
        fNorm_ = -2.0 * invH2_ * norm_;
    }

    /// W(0), the self contribution of a particle to Shepard sums.
    double W0() const { return norm_ * (1.0 - shift_); }

    /// W inside the support (std::exp: the reference form).
    double wInside(double r2) const {
        const double w = std::exp(-r2 * invH2_) - shift_;
        return w > 0 ? norm_ * w : 0.0;
    }
    double fInside(double r2) const { return fNorm_ * std::exp(-r2 * invH2_); }

    /// W without the support test, for the masked pair loops (>= 0 for any r2); T is double
    /// or simd::Vd<W>.
    /// With float lanes the constants are rounded to float (sphSchemes pairPrecision single).
    template <class T> [[gnu::always_inline]] T WIn(T r2) const {
        using E = simd::ElementOf<T>;
        const T w = expNonPositive(r2 * E(-invH2_)) - E(shift_);
        if constexpr (std::is_arithmetic_v<T>) {
            return w > 0 ? E(norm_) * w : E(0);
        } else {
            return simd::maxOf(w, T{}) * E(norm_);
        }
    }
    /// F without the support test, for the masked pair loops.
    template <class T> [[gnu::always_inline]] T FIn(T r2) const {
        using E = simd::ElementOf<T>;
        return expNonPositive(r2 * E(-invH2_)) * E(fNorm_);
    }
    /// W and F together from one exponential (the shifting sums need both): the same
    /// arithmetic as WIn and FIn, so the same bits.
    template <class T> [[gnu::always_inline]] void WFIn(T r2, T& w, T& f) const {
        using E = simd::ElementOf<T>;
        const T e = expNonPositive(r2 * E(-invH2_));
        const T ws = e - E(shift_);
        if constexpr (std::is_arithmetic_v<T>) {
            w = ws > 0 ? E(norm_) * ws : E(0);
        } else {
            w = simd::maxOf(ws, T{}) * E(norm_);
        }
        f = e * E(fNorm_);
    }

private:
    double invH2_, norm_, shift_, fNorm_;
};

} // namespace wcsph::kernels
