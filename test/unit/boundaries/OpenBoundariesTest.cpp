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

namespace {

boundaries::OpenBoundaryParams variableHeightParams(double flowRate) {
    boundaries::OpenBoundaryParams p;
    p.dx = 0.004;
    p.c0 = 10;
    p.inflow = {true, -0.016, 0.0, 0.02, 0.5, 4};
    p.variableHeight = {true, flowRate, 0.016, 0.056, 0.08};
    return p;
}

} // namespace

// The rows of a variable-height inflow are the water depth in whole rows (at least one, at
// most what fits under maxDepth), and they move at flowRate / (rows dx); a level that is
// not a number keeps the rows it had. A fixed inflow ignores the level.
TEST(OpenBoundaries, VariableHeightInflowRowsFollowTheLevel) {
    boundaries::InflowBuffer in(variableHeightParams(0.01));
    ASSERT_TRUE(in.variableHeight());
    EXPECT_EQ(in.rows(), 5); // the starting depth 0.02 m
    in.setLevel(0.031);      // 7.75 rows
    EXPECT_EQ(in.rows(), 8);
    EXPECT_NEAR(in.depth(), 0.032, 1e-15);
    EXPECT_NEAR(in.velocity(), 0.01 / 0.032, 1e-15);
    in.setLevel(std::nan(""));
    EXPECT_EQ(in.rows(), 8);
    in.setLevel(0.0);
    EXPECT_EQ(in.rows(), 1);
    EXPECT_NEAR(in.velocity(), 0.01 / 0.004, 1e-12);
    in.setLevel(1e3);
    EXPECT_EQ(in.rows(), 20); // floor(0.08 / 0.004)
    boundaries::OpenBoundaryParams fixed = variableHeightParams(0.01);
    fixed.variableHeight.active = false;
    boundaries::InflowBuffer f(fixed);
    f.setLevel(0.031);
    EXPECT_EQ(f.rows(), 5);
    EXPECT_DOUBLE_EQ(f.velocity(), 0.5);
}

// A column of 5 rows reaches xEnd while the level asks for 3: its bottom particle refills a
// whole column of 3 rows one buffer length upstream, with the hydrostatic state of the new
// level and the velocity that carries the flow rate; its other rows refill nothing.
TEST(OpenBoundaries, VariableHeightInflowRefillsWholeColumns) {
    boundaries::InflowBuffer in(variableHeightParams(0.006));
    in.setLevel(0.0125); // 3.1 rows
    ASSERT_EQ(in.rows(), 3);
    ParticleSet ps;
    const double dx = 0.004, x = 0.0003;
    for (int k = 0; k < 5; ++k) {
        ps.add(Vector2(x, (k + 0.5) * dx), Vector2(0.5, 0), 1000, 0, 1000 * dx * dx,
               ParticleKind::inlet, k);
    }
    in.setNextId(5);
    boundaries::BufferCounters c;
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_TRUE(in.release(ps, i, c));
    }
    ASSERT_EQ(ps.size(), 8u);
    EXPECT_EQ(c.entered, 5);
    EXPECT_EQ(c.created, 3);
    EXPECT_EQ(in.nextId(), 8);
    for (std::size_t i = 5; i < 8; ++i) {
        const double y = (static_cast<double>(i - 5) + 0.5) * dx;
        EXPECT_EQ(ps.kind[i], ParticleKind::inlet);
        EXPECT_NEAR(ps.position[i].x(), x - 4 * dx, 1e-15);
        EXPECT_NEAR(ps.position[i].y(), y, 1e-15);
        EXPECT_NEAR(ps.velocity[i].x(), 0.006 / 0.012, 1e-15);
        const double p = 1000 * 9.81 * (0.012 - y);
        EXPECT_NEAR(ps.p[i], p, 1e-9);
        EXPECT_NEAR(ps.rho[i], 1000 + p / 100, 1e-9);
        EXPECT_NEAR(ps.mass[i], ps.rho[i] * dx * dx, 1e-15);
    }
    // A particle not yet at xEnd stays inlet and creates nothing.
    ps.position[5].x() = -0.001;
    EXPECT_FALSE(in.release(ps, 5, c));
    EXPECT_EQ(ps.size(), 8u);
}

// Through the scheme: the inflow starts at 3 rows (0.012 m) over water 0.02 m deep; the
// level band reads the water's depth, so the inflow grows to its 5 rows at flowRate / 0.02,
// and the mass let in is rho0 q t to within one column. The bookkeeping holds throughout.
TEST(OpenBoundaries, VariableHeightInflowTakesItsLevelFromTheWater) {
    Channel c = makeChannel();
    c.open.inflow.depth = 0.012;
    c.open.variableHeight = {true, 0.01, 0.016, 0.056, 0.08};
    boundaries::OpenBoundaries open(c.open);
    ASSERT_TRUE(open.hasVariableInflow());
    EXPECT_NEAR(open.inflowDepth(), 0.012, 1e-15);
    open.setNextId(c.ps.nextId());
    const std::size_t n0 = nonWall(c.ps);
    solvers::WcsphScheme scheme(c.scheme, c.ps, &open);
    double t = 0;
    while (t < 0.06) {
        const double dt = scheme.stableDeltaT(t);
        ASSERT_NEAR(open.inflowDepth(), 0.02, 1e-15);
        ASSERT_NEAR(open.inflowVelocity(), 0.5, 1e-12);
        scheme.step(dt);
        t += dt;
        const auto& k = open.counters();
        ASSERT_EQ(nonWall(c.ps), n0 + k.created - k.removed - k.backflow);
    }
    const auto& k = open.counters();
    EXPECT_GT(k.entered, 0);
    const double column = 5 * 1000.5 * c.spec.dx * c.spec.dx;
    EXPECT_NEAR(k.massIn, 1000 * 0.01 * t, column);
    std::set<Label> ids(c.ps.id.begin(), c.ps.id.end());
    EXPECT_EQ(ids.size(), c.ps.size());
}
