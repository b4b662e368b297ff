#pragma once
/// \file SupportCut.hpp
/// \brief The support test shared by the kernels: W and F are zero from support2() on, and
/// the kernel's own formula (wInside, fInside) inside.

namespace wcsph::kernels {

/// CRTP base: Kernel provides support2(), wInside(r2) and fInside(r2).
template <class Kernel> class SupportCut {
public:
    /// Kernel value [1/m2].
    double W(double r2) const {
        const Kernel& k = static_cast<const Kernel&>(*this);
        return r2 >= k.support2() ? 0.0 : k.wInside(r2);
    }
    /// Gradient factor: grad_i W_ij = rIJ F(r2) [1/m4].
    double F(double r2) const {
        const Kernel& k = static_cast<const Kernel&>(*this);
        return r2 >= k.support2() ? 0.0 : k.fInside(r2);
    }
};

} // namespace wcsph::kernels
