#pragma once
/// \file WendlandC2.hpp
/// \brief The Wendland C2 kernel in 2D (support 2h).

#include "sph/kernels/Simd.hpp"
#include "sph/kernels/KernelBase.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace wcsph::kernels {

/// Wendland C2 in 2D, support 2h: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1).
class WendlandC2 : public KernelBase<WendlandC2> {
public:
    explicit WendlandC2(double h)
        : KernelBase(h, 2.0 * h, 4.0 * h * h), invH_(1.0 / h),
          alpha_(7.0 / (4.0 * std::numbers::pi * h * h)) {}

    static constexpr const char* name = "wendlandC2";
    static constexpr double qMax = 2.0;

    double W0() const { return alpha_; }

    double wInside(double r2) const {
        const double q = std::sqrt(r2) * invH_;
        const double a = 1.0 - 0.5 * q;
        const double a2 = a * a;
        return alpha_ * a2 * a2 * (2.0 * q + 1.0);
    }
    /// dW/dr = alpha (-5 q (1 - q/2)^3) / h, so F = dW/dr / r = -5 alpha (1 - q/2)^3 / h^2.
    double fInside(double r2) const {
        const double q = std::sqrt(r2) * invH_;
        const double a = 1.0 - 0.5 * q;
        return -5.0 * alpha_ * a * a * a * invH_ * invH_;
    }

    /// W without the support test (0 beyond the support), for the masked pair loops; T is
    /// double or simd::Vd<W>.
    template <class T> [[gnu::always_inline]] T WIn(T r2) const {
        using E = simd::ElementOf<T>;
        const T q = sqrtLanes(r2) * E(invH_);
        T a = E(1) - E(0.5) * q;
        a = a > E(0) ? a : T{};
        const T a2 = a * a;
        return a2 * a2 * (E(2) * q + E(1)) * E(alpha_);
    }
    /// F without the support test (0 beyond the support), for the masked pair loops.
    template <class T> [[gnu::always_inline]] T FIn(T r2) const {
        using E = simd::ElementOf<T>;
        const T q = sqrtLanes(r2) * E(invH_);
        T a = E(1) - E(0.5) * q;
        a = a > E(0) ? a : T{};
        return a * a * a * E(-5.0 * alpha_ * invH_ * invH_);
    }
    /// W and F together, sharing the square root (the same arithmetic as WIn and FIn).
    template <class T> [[gnu::always_inline]] void WFIn(T r2, T& w, T& f) const {
        using E = simd::ElementOf<T>;
        const T q = sqrtLanes(r2) * E(invH_);
        T a = E(1) - E(0.5) * q;
        a = a > E(0) ? a : T{};
        const T a2 = a * a;
        w = a2 * a2 * (E(2) * q + E(1)) * E(alpha_);
        f = a * a * a * E(-5.0 * alpha_ * invH_ * invH_);
    }

private:
    template <class T> [[gnu::always_inline]] static T sqrtLanes(T r2) {
        if constexpr (std::is_arithmetic_v<T>) {
            return std::sqrt(r2);
        } else {
            T q{};
            for (int l = 0; l < simd::lanes<T>; ++l) {
                q[l] = std::sqrt(r2[l]);
            }
            return q;
        }
    }

    double invH_, alpha_;
};

} // namespace wcsph::kernels
