#include "generation/ChannelGeometry.hpp"
#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace wcsph;

namespace {

struct Channel {
    generation::ChannelSpec spec;
    ParticleSet ps;
    boundaries::OpenBoundaryParams open;
    solvers::SchemeParams scheme;
};

Channel makeChannel() {
    Channel c;
    auto& s = c.spec;
    s.dx = 0.004;
    s.length = 0.3;
    s.jumpPosition = 0.15;
    s.upstream = {0.02, 0.5};
    s.downstream = {0.02, 0.5};
    s.fluid.c0 = 10;
    c.ps = generation::generateChannel(s);
    c.open.dx = s.dx;
    c.open.c0 = s.fluid.c0;
    c.open.inflow = {true, -s.inflowLayers * s.dx, 0.0, 0.02, 0.5, s.inflowLayers};
    c.open.outflow = {true, s.length, s.length + s.outflowLayers * s.dx, 0.02, 0.5,
                      s.outflowLayers};
    const generation::Box box = generation::channelDomain(s, 0.1);
    c.scheme.dx = s.dx;
    c.scheme.h = 4.0 / 3.0 * s.dx;
    c.scheme.eos.c0 = s.fluid.c0;
    c.scheme.lo = box.min;
    c.scheme.hi = box.max;
    return c;
}

std::size_t nonWall(const ParticleSet& ps) { return ps.size() - ps.count(ParticleKind::wall); }

} // namespace

// Particles in minus particles out equals the change in count; ids stay unique and new ids
// come from the counter; inlet particles stay a full lattice.
TEST(OpenBoundaries, BookkeepingOverManySteps) {
    Channel c = makeChannel();
    boundaries::OpenBoundaries open(c.open);
    open.setNextId(c.ps.nextId());
    const std::size_t n0 = nonWall(c.ps);
    const std::size_t inlet0 = c.ps.count(ParticleKind::inlet);
    const std::size_t walls0 = c.ps.count(ParticleKind::wall);
    solvers::WcsphScheme scheme(c.scheme, c.ps, &open);
    double t = 0;
    while (t < 0.06) {
        const double dt = scheme.stableDeltaT(t);
        scheme.step(dt);
        t += dt;
        const auto& k = open.counters();
        ASSERT_EQ(nonWall(c.ps), n0 + k.created - k.removed - k.backflow);
        ASSERT_EQ(c.ps.count(ParticleKind::inlet), inlet0);
    }
    const auto& k = open.counters();
    EXPECT_GT(k.entered, 0);
    EXPECT_EQ(k.entered, k.created);
    EXPECT_GT(k.removed, 0);
    EXPECT_EQ(k.backflow, 0);
    EXPECT_EQ(c.ps.count(ParticleKind::wall), walls0);
    // Discharge in = U h / dx^2 particles per second per unit width, to within a column.
    const double expected = 0.5 * 0.02 / (c.spec.dx * c.spec.dx) * t;
    EXPECT_NEAR(static_cast<double>(k.entered), expected, 0.02 * 0.02 / (c.spec.dx * c.spec.dx) + 1);
    std::set<Label> ids(c.ps.id.begin(), c.ps.id.end());
    EXPECT_EQ(ids.size(), c.ps.size());
    EXPECT_EQ(*ids.rbegin() + 1, open.nextId());
    // The inflow buffer stays inside its zone.
    for (std::size_t i = 0; i < c.ps.size(); ++i) {
        if (c.ps.kind[i] == ParticleKind::inlet) {
            EXPECT_GE(c.ps.position[i].x(), c.open.inflow.xStart - 1e-12);
            EXPECT_LT(c.ps.position[i].x(), c.open.inflow.xEnd);
        }
    }
}

// The same run twice gives the same particles in the same order: creation and removal are
// deterministic.
TEST(OpenBoundaries, Deterministic) {
    auto run = []() {
        Channel c = makeChannel();
        boundaries::OpenBoundaries open(c.open);
        open.setNextId(c.ps.nextId());
        solvers::WcsphScheme scheme(c.scheme, c.ps, &open);
        double t = 0;
        for (int s = 0; s < 150; ++s) {
            const double dt = scheme.stableDeltaT(t);
            scheme.step(dt);
            t += dt;
        }
        return c.ps;
    };
    const ParticleSet a = run();
    const ParticleSet b = run();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.id, b.id);
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.position[i], b.position[i]);
        ASSERT_EQ(a.rho[i], b.rho[i]);
    }
}

// Imposed state: inlet particles carry U1 and the hydrostatic pressure of h1.
TEST(OpenBoundaries, ImposesHydrostaticInflowState) {
    Channel c = makeChannel();
    boundaries::OpenBoundaries open(c.open);
    for (std::size_t i = 0; i < c.ps.size(); ++i) {
        if (c.ps.kind[i] == ParticleKind::inlet) {
            c.ps.velocity[i].setZero();
            c.ps.p[i] = -1;
        }
    }
    open.impose(c.ps);
    for (std::size_t i = 0; i < c.ps.size(); ++i) {
        if (c.ps.kind[i] == ParticleKind::inlet) {
            EXPECT_DOUBLE_EQ(c.ps.velocity[i].x(), 0.5);
            const double p = 1000 * 9.81 * (0.02 - c.ps.position[i].y());
            EXPECT_NEAR(c.ps.p[i], p, 1e-9);
            EXPECT_NEAR(c.ps.rho[i], 1000 + p / 100, 1e-9);
        }
    }
}

// The tailgate's law: U2 plus the mass error over rho0 h2 timeScale, within 0 .. 3 U2; with
// no tailgate the velocity stays U2 whatever the mass.
TEST(OpenBoundaries, TailgateVelocityFollowsTheMassError) {
    Channel c = makeChannel();
    {
        boundaries::OpenBoundaries fixed(c.open);
        EXPECT_FALSE(fixed.hasTailgate());
        EXPECT_DOUBLE_EQ(fixed.controlOutflow(123.0), 0.5);
    }
    c.open.tailgate = {true, 2.0, 10.0, 3.0};
    boundaries::OpenBoundaries open(c.open);
    ASSERT_TRUE(open.hasTailgate());
    EXPECT_DOUBLE_EQ(open.controlOutflow(10.0), 0.5);
    // 0.2 kg/m too much: 0.2 / (1000 * 0.02 * 2) = 0.005 m/s faster.
    EXPECT_NEAR(open.controlOutflow(10.2), 0.505, 1e-12);
    EXPECT_NEAR(open.outflowVelocity(), 0.505, 1e-12);
    EXPECT_NEAR(open.controlOutflow(9.8), 0.495, 1e-12);
    EXPECT_DOUBLE_EQ(open.controlOutflow(-1e9), 0.0); // never back into the flume
    EXPECT_DOUBLE_EQ(open.controlOutflow(1e9), 1.5);  // at most 3 U2
    // The outlet particles move with the velocity set.
    open.controlOutflow(10.2);
    open.impose(c.ps);
    for (std::size_t i = 0; i < c.ps.size(); ++i) {
        if (c.ps.kind[i] == ParticleKind::outlet) {
            ASSERT_NEAR(c.ps.velocity[i].x(), 0.505, 1e-12);
        }
    }
}

// An outflow that drains too slowly (U2 0.4 m/s under a 0.5 m/s stream) fills the flume;
// the tailgate holds the fluid mass near its start value by opening up. A particle here is
// 0.27 % of the mass, so the velocity moves in steps (0.08 m/s a particle at a time scale
// of 0.01 s): the figures are means over the last quarter of the run.
TEST(OpenBoundaries, TailgateHoldsTheFluidMass) {
    auto run = [](bool tailgate, double& uOut) {
        Channel c = makeChannel();
        c.open.outflow.velocity = 0.4;
        auto fluidMass = [&c]() {
            double m = 0;
            for (std::size_t i = 0; i < c.ps.size(); ++i) {
                m += c.ps.kind[i] == ParticleKind::fluid ? c.ps.mass[i] : 0.0;
            }
            return m;
        };
        const double m0 = fluidMass();
        c.open.tailgate = {tailgate, 0.01, m0, 3.0};
        boundaries::OpenBoundaries open(c.open);
        open.setNextId(c.ps.nextId());
        solvers::WcsphScheme scheme(c.scheme, c.ps, &open);
        double t = 0, mSum = 0, uSum = 0;
        int n = 0;
        while (t < 0.2) {
            const double dt = scheme.stableDeltaT(t);
            if (tailgate) {
                EXPECT_NEAR(scheme.fluidMass(), fluidMass(), 1e-6 * m0); // what it saw
            } else {
                EXPECT_TRUE(std::isnan(scheme.fluidMass()));
            }
            scheme.step(dt);
            t += dt;
            if (t > 0.15) {
                mSum += fluidMass();
                uSum += open.outflowVelocity();
                ++n;
            }
        }
        uOut = uSum / n;
        return mSum / n / m0 - 1;
    };
    double uFixed = 0, uGate = 0;
    const double grown = run(false, uFixed);
    const double held = run(true, uGate);
    EXPECT_NEAR(uFixed, 0.4, 1e-12);
    EXPECT_GT(grown, 0.008); // 1.4 %: the flume fills (the stream slows as the level rises)
    EXPECT_LT(std::abs(held), 0.2 * grown) << held;
    EXPECT_GT(uGate, 0.45) << uGate; // opened towards the stream's 0.5 m/s
    EXPECT_LT(uGate, 0.6);
}
