/// \file KernelTest.cpp
/// \brief Properties of the 2D kernels of src/sph/kernels/Kernels.hpp: normalisation,
/// compact support, sign, gradient factor, and the particle sums on a square lattice at the
/// smoothing ratios the solver uses (Gaussian h = 4/3 dx, Wendland C2 h = 2 dx).
///
/// The lattice figures quoted in the comments were measured with this file (dx = 0.01,
/// lattice origin off the coordinate origin so that positions carry round-off as in a run).

#include "sph/kernels/Kernels.hpp"

#include "core/Types.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <type_traits>

namespace {

using wcsph::kernels::RenormalisedGaussian;
using wcsph::kernels::WendlandC2;

constexpr double pi = std::numbers::pi;

/// Composite 5-point Gauss-Legendre rule on [a, b] with m panels; exact for polynomials of
/// degree 9 on each panel, so the Wendland integrands (polynomials in r) are exact and the
/// Gaussian converges to round-off with a few hundred panels.
template <class G> double integrate(G&& g, double a, double b, int m) {
    static constexpr std::array<double, 5> x = {0.0, -0.5384693101056831, 0.5384693101056831,
                                                -0.9061798459386640, 0.9061798459386640};
    static constexpr std::array<double, 5> w = {0.5688888888888889, 0.4786286704993665,
                                                0.4786286704993665, 0.2369268850561891,
                                                0.2369268850561891};
    const double len = (b - a) / m;
    double sum = 0;
    for (int k = 0; k < m; ++k) {
        const double mid = a + (k + 0.5) * len;
        for (std::size_t n = 0; n < x.size(); ++n) {
            sum += w[n] * g(mid + 0.5 * len * x[n]);
        }
    }
    return 0.5 * len * sum;
}

/// Per-kernel settings: the smoothing ratio the solver uses and the tolerances of the lattice
/// sums, each set a few times above the measured value quoted beside it.
template <class K> struct Setup;

template <> struct Setup<RenormalisedGaussian> {
    static constexpr double hOverDx = 4.0 / 3.0;
    // Measured: sum W dx^2 - 1 = +9.7e-7 (the untruncated Gaussian's lattice error would be
    // exp(-(2 pi h/dx)^2 / 4) ~ 2e-8; the rest is the truncation at 3h).
    static constexpr double shepardTol = 1e-5;
    // Measured: first moment + I = +1.06e-3 on the diagonal, with the on-support nodes left
    // out; +2.7e-4 with them counted at F(3h-) (see OnSupportNodesOfTheLattice).
    static constexpr double firstMomentTol = 1.5e-3;
};

template <> struct Setup<WendlandC2> {
    static constexpr double hOverDx = 2.0;
    // Measured: sum W dx^2 - 1 = +1.21e-3 (Wendland's lattice error is larger).
    static constexpr double shepardTol = 2e-3;
    // Measured: first moment + I = +8.0e-4 on the diagonal.
    static constexpr double firstMomentTol = 1.5e-3;
};

template <class K> class KernelTest : public ::testing::Test {};
using KernelTypes = ::testing::Types<RenormalisedGaussian, WendlandC2>;
TYPED_TEST_SUITE(KernelTest, KernelTypes);

// The integral over the plane: 2 pi int_0^R r W dr = 1. The Gaussian's normalisation
// 1 / (pi h^2 (1 - 10 e^-9)) is exact for the truncated, shifted form, so 1e-10 holds.
TYPED_TEST(KernelTest, IntegratesToOneOverThePlane) {
    for (double h : {1.0, 0.0133, 2.5}) {
        const TypeParam k(h);
        const double integral = integrate(
            [&](double r) { return 2.0 * pi * r * k.W(r * r); }, 0.0, k.support(), 400);
        EXPECT_NEAR(integral, 1.0, 1e-10) << "h = " << h;
    }
}

// int r (x) grad W dA = -I (integration by parts, valid because W(support) = 0): in polar
// coordinates the xx entry is pi int_0^R r^3 F dr and the xy entry vanishes by symmetry.
TYPED_TEST(KernelTest, ContinuousFirstMomentIsMinusIdentity) {
    const double h = 0.7;
    const TypeParam k(h);
    const double xx = integrate(
        [&](double r) { return pi * r * r * r * k.F(r * r); }, 0.0, k.support(), 400);
    EXPECT_NEAR(xx, -1.0, 1e-10);
}

TYPED_TEST(KernelTest, VanishesAtAndBeyondSupportAndIsContinuousThere) {
    const TypeParam k(0.02);
    const double r2 = k.support2();
    EXPECT_EQ(k.W(r2), 0.0);
    EXPECT_EQ(k.F(r2), 0.0);
    EXPECT_EQ(k.W(1.5 * r2), 0.0);
    EXPECT_EQ(k.F(4.0 * r2), 0.0);
    // Approaching the support from inside, W goes to 0 linearly (Gaussian, C0) or faster.
    EXPECT_LT(k.W(r2 * (1.0 - 1e-10)), 1e-9 * k.W0());
    EXPECT_LT(k.W(r2 * (1.0 - 1e-6)), 1e-5 * k.W0());
    EXPECT_GT(k.W(r2 * (1.0 - 1e-6)), 0.0);
}

TYPED_TEST(KernelTest, IsNonNegativeAndDecreasing) {
    const TypeParam k(1.0);
    double previous = k.W(0.0);
    EXPECT_DOUBLE_EQ(previous, k.W0());
    const int n = 2000;
    for (int s = 1; s <= n; ++s) {
        const double r = k.support() * s / n;
        const double w = k.W(r * r);
        EXPECT_GE(w, 0.0) << "r = " << r;
        EXPECT_LE(w, previous) << "r = " << r;
        EXPECT_LE(k.F(r * r), 0.0) << "r = " << r;
        previous = w;
    }
}

// F = (1/r) dW/dr, against a central difference of W in r.
TYPED_TEST(KernelTest, GradientFactorMatchesFiniteDifference) {
    const double h = 0.013;
    const TypeParam k(h);
    const double d = 1e-6 * h;
    const double scale = std::abs(k.support() * k.F(0.0)); // a typical |dW/dr|
    for (int s = 1; s < 100; ++s) {
        const double r = k.support() * s / 100.0;
        const double fd = (k.W((r + d) * (r + d)) - k.W((r - d) * (r - d))) / (2.0 * d);
        EXPECT_NEAR(r * k.F(r * r), fd, 1e-7 * scale) << "r/h = " << r / h;
    }
}

// W_h(r) h^2 depends on q = r/h only (a 2D kernel).
TYPED_TEST(KernelTest, ScalesAsOneOverHSquared) {
    const TypeParam a(1.0);
    const TypeParam b(0.01);
    for (double q : {0.0, 0.3, 1.0, 1.7}) {
        EXPECT_NEAR(b.W(q * q * 1e-4) * 1e-4, a.W(q * q), 1e-14);
        EXPECT_NEAR(b.F(q * q * 1e-4) * 1e-8, a.F(q * q), 1e-13);
    }
}

TEST(KernelValues, RenormalisedGaussianAtQEqualsOne) {
    const double h = 0.5;
    const RenormalisedGaussian k(h);
    const double e9 = std::exp(-9.0);
    const double norm = 1.0 / (pi * h * h * (1.0 - 10.0 * e9));
    EXPECT_DOUBLE_EQ(k.W(h * h), norm * (std::exp(-1.0) - e9));
    EXPECT_DOUBLE_EQ(k.F(h * h), -2.0 / (h * h) * norm * std::exp(-1.0));
    EXPECT_DOUBLE_EQ(k.support(), 1.5);
}

TEST(KernelValues, WendlandC2AtQEqualsOne) {
    const double h = 0.5;
    const WendlandC2 k(h);
    // 7/(4 pi h^2) (1/2)^4 3 and -5 7/(4 pi h^2) (1/2)^3 / h^2.
    EXPECT_DOUBLE_EQ(k.W(h * h), 21.0 / (64.0 * pi * h * h));
    EXPECT_DOUBLE_EQ(k.F(h * h), -35.0 / (32.0 * pi * h * h * h * h));
    EXPECT_DOUBLE_EQ(k.support(), 1.0);
}

/// Sums over a square lattice of spacing dx around particle i at x0 (itself a lattice node).
///
/// At the solver's ratios the support is exactly 4 dx, so the nodes (+-4, 0) and (0, +-4)
/// lie on the support circle, where the kernel is cut. In exact arithmetic r = support and
/// W = F = 0 there; in floating point r^2 lands on either side of support^2 by round-off,
/// differently for x and y. For W that does not matter (W -> 0 at the support), but the
/// Gaussian's F does not vanish there (C0 kernel: F(3h-) = -2 e^-9 / (h^2 pi h^2 (1 - 10 e^-9))),
/// so those four nodes change the first moment by a visible amount (edgeMoment). The sums
/// below follow exact arithmetic: nodes within 1e-12 of the support count as on it and are
/// left out; their would-be contribution from inside is collected in edgeMoment.
struct LatticeSums {
    double shepard = 0;         // sum_j W_ij dx^2 (j = i included)
    wcsph::Vector2 gradient;    // sum_j grad_i W_ij dx^2
    Eigen::Matrix2d moment;     // sum_j r_ij (x) grad_i W_ij dx^2, r_ij = x_i - x_j
    Eigen::Matrix2d edgeMoment; // the same over the on-support nodes, with F(support-)
    double maxGradientTerm = 0; // largest |grad_i W_ij| dx^2, the round-off scale
    int inside = 0;             // nodes with r < support (1 - 1e-12), i included
    int insideOrOn = 0;         // nodes with r <= support (1 + 1e-12), i included
    double maxOnEdgeW = 0;      // largest W of the on-support nodes, as round-off puts them
};

template <class K> LatticeSums latticeSums(const K& k, double dx, const wcsph::Vector2& x0) {
    LatticeSums s;
    s.gradient.setZero();
    s.moment.setZero();
    s.edgeMoment.setZero();
    const int m = static_cast<int>(std::ceil(k.support() / dx)) + 1;
    const double dx2 = dx * dx;
    // Geometric support radius (support2() is the kernel's own, slightly widened cut).
    const double s2 = k.support() * k.support();
    const double lo = s2 * (1.0 - 2e-12);
    const double hi = s2 * (1.0 + 2e-12);
    for (int a = -m; a <= m; ++a) {
        for (int b = -m; b <= m; ++b) {
            const wcsph::Vector2 xj = x0 + wcsph::Vector2(a * dx, b * dx);
            const wcsph::Vector2 rij = x0 - xj;
            const double r2 = rij.squaredNorm();
            s.insideOrOn += r2 <= hi;
            if (r2 >= lo) {
                if (r2 <= hi) {
                    s.maxOnEdgeW = std::max(s.maxOnEdgeW, k.W(r2));
                    s.edgeMoment += rij * (rij * k.F(lo)).transpose() * dx2;
                }
                continue;
            }
            ++s.inside;
            const wcsph::Vector2 g = rij * k.F(r2);
            s.shepard += k.W(r2) * dx2;
            s.gradient += g * dx2;
            s.moment += rij * g.transpose() * dx2;
            s.maxGradientTerm = std::max(s.maxGradientTerm, g.norm() * dx2);
        }
    }
    return s;
}

TYPED_TEST(KernelTest, LatticeSumsAtTheSolverSmoothingRatio) {
    const double dx = 0.01;
    const TypeParam k(Setup<TypeParam>::hOverDx * dx);
    const wcsph::Vector2 x0(0.3712, 1.0851);
    const LatticeSums s = latticeSums(k, dx, x0);
    std::printf("[ measured ] %s, h = %.4g dx: sum W dx^2 - 1 = %.3e, first moment + I = "
                "(%.3e %.3e; %.3e %.3e), on-support nodes add %.3e, |sum grad W dx^2| = "
                "%.3e\n",
                TypeParam::name, Setup<TypeParam>::hOverDx, s.shepard - 1.0,
                s.moment(0, 0) + 1.0, s.moment(0, 1), s.moment(1, 0), s.moment(1, 1) + 1.0,
                s.edgeMoment(0, 0), s.gradient.norm());

    // Zeroth moment (Shepard sum) close to 1.
    EXPECT_NEAR(s.shepard, 1.0, Setup<TypeParam>::shepardTol);
    // The gradient sum cancels pair by pair (j and its mirror image), up to round-off.
    EXPECT_LT(s.gradient.norm(), 1e-12 * s.maxGradientTerm);
    // First-order consistency: sum_j (x_i - x_j) (x) grad_i W_ij dx^2 = -I. (Equivalently
    // sum_j (x_j - x_i) (x) grad_i W_ij dx^2 = +I, the SPH gradient
    // <grad f>_i = sum_j (f_j - f_i) grad_i W_ij V_j applied to f = x.)
    const double tol = Setup<TypeParam>::firstMomentTol;
    EXPECT_NEAR(s.moment(0, 0), -1.0, tol);
    EXPECT_NEAR(s.moment(1, 1), -1.0, tol);
    EXPECT_NEAR(s.moment(0, 1), 0.0, 1e-12);
    EXPECT_NEAR(s.moment(1, 0), 0.0, 1e-12);
    // The square lattice makes the moment isotropic.
    EXPECT_NEAR(s.moment(0, 0), s.moment(1, 1), 1e-12);
}

// The contribution of the four on-support nodes to the first moment: zero for Wendland
// (F -> 0 at 2h), 2 (4 dx)^2 F(3h-) dx^2 = -(81/4) e^-9 / (pi (1 - 10 e^-9)) = -7.96e-4 on
// each diagonal entry for the Gaussian at h = 4/3 dx. That is the size of the x/y asymmetry
// that round-off can put into a lattice (wall layers, the initial state): it is why these
// tests leave those nodes out explicitly rather than trusting r^2 < support^2.
TYPED_TEST(KernelTest, OnSupportNodesOfTheLattice) {
    const double dx = 0.01;
    const TypeParam k(Setup<TypeParam>::hOverDx * dx);
    const LatticeSums s = latticeSums(k, dx, wcsph::Vector2(0.3712, 1.0851));
    double expected = 0;
    if constexpr (std::is_same_v<TypeParam, RenormalisedGaussian>) {
        const double e9 = std::exp(-9.0);
        expected = -81.0 / 4.0 * e9 / (pi * (1.0 - 10.0 * e9));
    }
    EXPECT_NEAR(s.edgeMoment(0, 0), expected, 1e-9);
    EXPECT_NEAR(s.edgeMoment(1, 1), expected, 1e-9);
    EXPECT_NEAR(s.edgeMoment(0, 1), 0.0, 1e-15);
}

// The kernel's own cut includes the on-support lattice nodes along x and along y alike,
// whatever round-off does to 16 dx^2 (the Gaussian's F does not vanish there).
TEST(KernelCut, OnSupportNodesAreInsideAlongBothAxes) {
    for (double dx : {0.001, 0.0025, 0.01, 0.0123}) {
        const RenormalisedGaussian k(4.0 / 3.0 * dx);
        const wcsph::Vector2 xi(0.3712, 1.0851);
        const double rx2 = (xi - (xi + wcsph::Vector2(4 * dx, 0))).squaredNorm();
        const double ry2 = (xi - (xi + wcsph::Vector2(0, 4 * dx))).squaredNorm();
        EXPECT_LT(rx2, k.support2()) << "dx " << dx;
        EXPECT_LT(ry2, k.support2()) << "dx " << dx;
        EXPECT_EQ(k.F(rx2) != 0, k.F(ry2) != 0);
        EXPECT_GE(k.W(rx2), 0.0);
        EXPECT_LT(k.W(rx2), 1e-9 * k.W0());
    }
}

// Both kernels reach 4 dx at the solver's ratio (3 * 4/3 and 2 * 2). Lattice nodes with
// a^2 + b^2 < 16: 7 + 2*7 + 2*7 + 2*5 = 45 (i included, so 44 neighbours with W > 0);
// with a^2 + b^2 <= 16 the four nodes (+-4, 0), (0, +-4) on the support circle make 49.
// Those four have W = 0 exactly in exact arithmetic, and W ~ 0 whichever side round-off
// puts them, so a neighbour count of 44 or up to 48 is the same physics.
TYPED_TEST(KernelTest, NeighbourCountWithinSupportOnTheLattice) {
    int exactInside = 0;
    int exactInsideOrOn = 0;
    for (int a = -5; a <= 5; ++a) {
        for (int b = -5; b <= 5; ++b) {
            exactInside += a * a + b * b < 16;
            exactInsideOrOn += a * a + b * b <= 16;
        }
    }
    ASSERT_EQ(exactInside, 45);
    ASSERT_EQ(exactInsideOrOn, 49);

    const double dx = 0.01;
    const TypeParam k(Setup<TypeParam>::hOverDx * dx);
    EXPECT_NEAR(k.support(), 4.0 * dx, 1e-15);
    const LatticeSums s = latticeSums(k, dx, wcsph::Vector2(0.3712, 1.0851));
    EXPECT_EQ(s.inside, exactInside);
    EXPECT_EQ(s.insideOrOn, exactInsideOrOn);
    EXPECT_LT(s.maxOnEdgeW, 1e-12 * k.W0());
}

} // namespace

// The hot path's own exp (for x <= 0) against std::exp, and the branch-free in-support
// forms WIn/FIn against W/F.
TEST(KernelFast, ExpNonPositiveMatchesStdExp) {
    double worst = 0;
    for (int i = 0; i <= 20000; ++i) {
        const double x = -9.5 * i / 20000.0;
        const double e = std::exp(x);
        worst = std::max(worst, std::abs(wcsph::kernels::expNonPositive(x) - e) / e);
    }
    EXPECT_LT(worst, 4e-16) << "largest relative error " << worst;
}

// The float exp of the float pair loops (pairPrecision single) against std::exp over the
// range the kernels use (q^2 up to about 50 for the farthest candidates) and down to its
// clamp at -87: within 2 float ulp.
TEST(KernelFast, FloatExpMatchesStdExp) {
    namespace simd = wcsph::kernels::simd;
    using V = simd::Vf<8>;
    double worst = 0;
    for (int i = 0; i < 80000; i += 8) {
        V x;
        for (int l = 0; l < 8; ++l) {
            x[l] = static_cast<float>(-87.0 * (i + l) / 80000.0); // down to the clamp
        }
        const V e = wcsph::kernels::expNonPositive(x);
        for (int l = 0; l < 8; ++l) {
            const double ref = std::exp(static_cast<double>(x[l]));
            worst = std::max(worst, std::abs(e[l] - ref) / ref);
        }
    }
    EXPECT_LT(worst, 2.5e-7) << "largest relative error " << worst;
}

// The float forms of both kernels (constants rounded to float) against the double ones:
// within a few float ulp of W(0) and F(0) over the support, 0 beyond it.
TEST(KernelFast, FloatFormsMatchDouble) {
    namespace simd = wcsph::kernels::simd;
    using V = simd::Vf<8>;
    const RenormalisedGaussian g(0.0013);
    const wcsph::kernels::WendlandC2 w(0.002);
    auto check = [](const auto& K) {
        const double w0 = K.W(0), f0 = std::abs(K.F(1e-14));
        for (int i = 0; i < 1200; i += 8) {
            V r2;
            for (int l = 0; l < 8; ++l) {
                r2[l] = static_cast<float>(K.support2() * (i + l) / 1000.0);
            }
            const V Wf = K.WIn(r2), Ff = K.FIn(r2);
            for (int l = 0; l < 8; ++l) {
                const double r2d = r2[l];
                EXPECT_NEAR(Wf[l], K.WIn(r2d), 1e-6 * w0) << i + l;
                EXPECT_NEAR(Ff[l], K.FIn(r2d), 1e-6 * f0) << i + l;
            }
        }
    };
    check(g);
    check(w);
}

// Relative positions for the float lanes: the difference is taken in double and rounded
// once, so two points 1 m from the origin and 1e-3 apart differ by float(1e-3) exactly.
TEST(KernelFast, FloatRelativePositionsRoundTheDifference) {
    namespace simd = wcsph::kernels::simd;
    double x[8];
    for (int l = 0; l < 8; ++l) {
        x[l] = 1.0 + 1e-3 * (l + 1) + 1e-9 * l;
    }
    const double xi = 1.0;
    const auto d = simd::differenceFrom<simd::Vf<8>>(xi, x);
    for (int l = 0; l < 8; ++l) {
        EXPECT_EQ(d[l], static_cast<float>(xi - x[l])) << l;
    }
}

TEST(KernelFast, InSupportFormsMatch) {
    const RenormalisedGaussian g(0.0013);
    const wcsph::kernels::WendlandC2 w(0.002);
    for (int i = 1; i < 1000; ++i) {
        const double r2g = g.support2() * i / 1000.0 * (1 - 1e-9);
        EXPECT_NEAR(g.WIn(r2g), g.W(r2g), 1e-13 * g.W0());
        EXPECT_NEAR(g.FIn(r2g), g.F(r2g), 1e-13 * std::abs(g.F(1e-12)));
        const double r2w = w.support2() * i / 1000.0 * (1 - 1e-9);
        EXPECT_NEAR(w.WIn(r2w), w.W(r2w), 1e-13 * w.W0());
        EXPECT_NEAR(w.FIn(r2w), w.F(r2w), 1e-13 * std::abs(w.F(1e-12)));
    }
}

// The shared form (one exponential or square root for both) gives the same bits as WIn and
// FIn, inside the support and beyond it (where both are 0), in double and in the vectors.
TEST(KernelFast, SharedFormMatchesBitwise) {
    namespace simd = wcsph::kernels::simd;
    const RenormalisedGaussian g(0.0013);
    const wcsph::kernels::WendlandC2 w(0.002);
    auto check = [](const auto& K) {
        for (int i = 0; i < 1200; ++i) {
            const double r2 = K.support2() * i / 1000.0;
            double W = -1, F = -1;
            K.WFIn(r2, W, F);
            EXPECT_EQ(W, K.WIn(r2)) << i;
            EXPECT_EQ(F, K.FIn(r2)) << i;
            using V = simd::Vd<4>;
            const V r2v = V{} + r2;
            V Wv, Fv;
            K.WFIn(r2v, Wv, Fv);
            EXPECT_EQ(simd::sum(Wv), simd::sum(K.WIn(r2v))) << i;
            EXPECT_EQ(simd::sum(Fv), simd::sum(K.FIn(r2v))) << i;
        }
    };
    check(g);
    check(w);
}
