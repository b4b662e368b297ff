#include "boundaries/ChannelGeometry.hpp"
#include "boundaries/walls/GhostWalls.hpp"
#include "sph/schemes/WcsphScheme.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace wcsph;

namespace {

sph::SchemeParams tankParams(double dx, double c0, const boundaries::Box& box) {
    sph::SchemeParams p;
    p.dx = dx;
    p.h = 4.0 / 3.0 * dx;
    p.eos.rho0 = 1000;
    p.eos.c0 = c0;
    p.lo = box.min;
    p.hi = box.max;
    return p;
}

Vector2 totalMomentum(const ParticleSet& ps) {
    Vector2 m = Vector2::Zero();
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            m += ps.mass[i] * ps.velocity[i];
        }
    }
    return m;
}

} // namespace

// An isolated patch of fluid with random velocities, no walls, no gravity: the pair forces
// are antisymmetric, so the total momentum must stay constant to round-off.
TEST(WcsphScheme, IsolatedPatchConservesMomentum) {
    const double dx = 0.001;
    ParticleSet ps;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> du(-0.1, 0.1);
    Label id = 0;
    for (int i = 0; i < 20; ++i) {
        for (int j = 0; j < 20; ++j) {
            const double rho = 1000 + du(rng) * 10;
            ps.add(Vector2((i + 0.5) * dx, (j + 0.5) * dx), Vector2(du(rng), du(rng)), rho,
                   100 * (rho - 1000), 1000 * dx * dx, ParticleKind::fluid, id++);
        }
    }
    sph::SchemeParams p;
    p.dx = dx;
    p.h = 4.0 / 3.0 * dx;
    p.eos.c0 = 10;
    p.g = Vector2::Zero();
    p.lo = Vector2(-0.05, -0.05);
    p.hi = Vector2(0.07, 0.07);
    p.densityBand = 0.5;
    sph::WcsphScheme scheme(p, ps);
    const Vector2 m0 = totalMomentum(ps);
    double scale = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        scale += ps.mass[i] * ps.velocity[i].norm();
    }
    for (int s = 0; s < 50; ++s) {
        const double dt = scheme.stableDeltaT(0);
        scheme.step(dt);
    }
    const Vector2 m1 = totalMomentum(ps);
    EXPECT_LT((m1 - m0).norm(), 1e-12 * scale) << "momentum drift " << (m1 - m0).transpose();
    EXPECT_GT(scheme.interactions(), 0u);
}

// Hydrostatic tank at rest: velocities stay small and the bottom pressure hydrostatic.
TEST(WcsphScheme, CoarseHydrostaticTankStaysAtRest) {
    boundaries::TankSpec t;
    t.dx = 0.005;
    t.length = 0.1;
    t.depth = 0.05;
    t.fluid.c0 = 10 * std::sqrt(9.81 * t.depth);
    ParticleSet ps = boundaries::generateTank(t);
    const boundaries::Box box = boundaries::tankDomain(t);
    sph::SchemeParams p = tankParams(t.dx, t.fluid.c0, box);
    sph::WcsphScheme scheme(p, ps);
    double time = 0;
    while (time < 0.5) {
        const double dt = scheme.stableDeltaT(time);
        scheme.step(dt);
        time += dt;
    }
    double sum2 = 0;
    std::size_t n = 0;
    double pBottom = 0;
    int nBottom = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        sum2 += ps.velocity[i].squaredNorm();
        ++n;
        if (ps.position[i].y() < t.dx) {
            pBottom += ps.p[i] + 1000 * 9.81 * ps.position[i].y();
            ++nBottom;
        }
    }
    const double rms = std::sqrt(sum2 / n);
    EXPECT_LT(rms, 0.02 * std::sqrt(9.81 * t.depth)) << "rms velocity " << rms;
    pBottom /= nBottom;
    EXPECT_NEAR(pBottom / (1000 * 9.81 * t.depth), 1.0, 0.05);
}
