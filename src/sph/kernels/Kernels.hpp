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
///
/// The pair loops use the branch-free forms WIn(r2) and FIn(r2): the same functions without
/// the support test (the loop masks pairs beyond the support itself), with no library call,
/// so that they vectorise. They agree with W and F to a few ulp inside the support and stay
/// finite for any r2 >= 0. This header gathers the kernels and their names.

#include "sph/kernels/ExpNonPositive.hpp"
#include "sph/kernels/KernelType.hpp"
#include "sph/kernels/RenormalisedGaussian.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/kernels/WendlandC2.hpp"
