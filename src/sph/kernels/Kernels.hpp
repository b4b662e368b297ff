#pragma once
/// \file Kernels.hpp
/// \brief SPH kernels in 2D as small value types, inlined into the pair loops.
///
/// Each kernel K provides, for a pair at distance r (r2 = r*r):
///   K.support()      radius beyond which W = 0
///   K.W(r2)          kernel value [1/m2]
///   K.F(r2)          gradient factor: grad_i W_ij = rIJ * F(r2), with rIJ = r_i - r_j
///                    (F = (1/r) dW/dr <= 0)
/// Taking r2 avoids a sqrt in the Gaussian, the kernel of the hot path.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace wcsph::kernels {

/// Gaussian truncated at 3h and shifted so that W(3h) = 0 (C0-continuous), normalised to
/// integrate to exactly 1 on its support (physics.md 3.1):
///   W = [exp(-q^2) - e^-9] / (pi h^2 (1 - 10 e^-9)),  q = r/h <= 3.
/// The gradient is that of the shifted function: dW/dr = -2 r/h^2 exp(-q^2) / norm.
class RenormalisedGaussian {
public:
    static constexpr const char* name = "renormalisedGaussian";
    static constexpr double qMax = 3.0;

    /// The cut is widened by a relative 1e-10 so that lattice nodes lying exactly on the
    /// support circle (4 dx at h = 4/3 dx) are always inside, whatever the round-off: F does
    /// not vanish at 3h (the kernel is C0), so including them or not must not depend on x vs y.
    explicit RenormalisedGaussian(double h)
        : h_(h), invH2_(1.0 / (h * h)), support_(qMax * h),
          support2_(qMax * qMax * h * h * (1.0 + 1e-10)) {
        const double e9 = std::exp(-9.0);
        norm_ = 1.0 / (std::numbers::pi * h * h * (1.0 - 10.0 * e9));
        shift_ = e9;
        fNorm_ = -2.0 * invH2_ * norm_;
    }

    double h() const { return h_; }
    double support() const { return support_; }
    double support2() const { return support2_; }

    double W(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        const double w = std::exp(-r2 * invH2_) - shift_;
        return w > 0 ? norm_ * w : 0.0;
    }
    double F(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        return fNorm_ * std::exp(-r2 * invH2_);
    }
    /// W(0), the self contribution of a particle to Shepard sums.
    double W0() const { return norm_ * (1.0 - shift_); }

private:
    double h_, invH2_, support_, support2_;
    double norm_, shift_, fNorm_;
};

/// Wendland C2 in 2D, support 2h: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1).
class WendlandC2 {
public:
    static constexpr const char* name = "wendlandC2";
    static constexpr double qMax = 2.0;

    explicit WendlandC2(double h)
        : h_(h), invH_(1.0 / h), support_(2.0 * h), support2_(4.0 * h * h),
          alpha_(7.0 / (4.0 * std::numbers::pi * h * h)) {}

    double h() const { return h_; }
    double support() const { return support_; }
    double support2() const { return support2_; }

    double W(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        const double q = std::sqrt(r2) * invH_;
        const double a = 1.0 - 0.5 * q;
        const double a2 = a * a;
        return alpha_ * a2 * a2 * (2.0 * q + 1.0);
    }
    /// dW/dr = alpha (-5 q (1 - q/2)^3) / h, so F = dW/dr / r = -5 alpha (1 - q/2)^3 / h^2.
    double F(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        const double q = std::sqrt(r2) * invH_;
        const double a = 1.0 - 0.5 * q;
        return -5.0 * alpha_ * a * a * a * invH_ * invH_;
    }
    double W0() const { return alpha_; }

private:
    double h_, invH_, support_, support2_, alpha_;
};

enum class KernelType { renormalisedGaussian, wendlandC2 };

inline std::vector<std::string> kernelNames() {
    return {RenormalisedGaussian::name, WendlandC2::name};
}

} // namespace wcsph::kernels
