#pragma once
/// \file KernelBase.hpp
/// \brief What every kernel shares: its smoothing length and support, and the support test
/// of W and F (zero from support2() on, the kernel's own formula inside).

namespace wcsph::kernels {

/// CRTP base: Kernel provides wInside(r2) and fInside(r2).
template <class Kernel> class KernelBase {
public:
    double h() const { return h_; }               ///< smoothing length [m]
    double support() const { return support_; }   ///< radius beyond which W = 0 [m]
    double support2() const { return support2_; } ///< the cut on r^2 [m2]

    /// Kernel value [1/m2].
    double W(double r2) const {
        return r2 >= support2_ ? 0.0 : static_cast<const Kernel&>(*this).wInside(r2);
    }
    /// Gradient factor: grad_i W_ij = rIJ F(r2) [1/m4].
    double F(double r2) const {
        return r2 >= support2_ ? 0.0 : static_cast<const Kernel&>(*this).fInside(r2);
    }

protected:
    KernelBase(double h, double support, double support2)
        : h_(h), support_(support), support2_(support2) {}

private:
    double h_, support_, support2_;
};

} // namespace wcsph::kernels
