#include "generation/ChannelGeometry.hpp"
#include "boundaries/walls/GhostWalls.hpp"
#include "particles/CellList.hpp"
#include "solvers/wcsph/PairLoops.hpp"
#include "solvers/wcsph/ParticleShifting.hpp"
#include "solvers/wcsph/SummationDensity.hpp"
#include "solvers/wcsph/SummationDensity.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"
#include "sph/physics/FluidPair.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace wcsph;

namespace {

solvers::SchemeParams tankParams(double dx, double c0, const generation::Box& box) {
    solvers::SchemeParams p;
    p.dx = dx;
    p.h = 4.0 / 3.0 * dx;
    p.eos.rho0 = 1000;
    p.eos.c0 = c0;
    p.lo = box.min;
    p.hi = box.max;
    return p;
}

/// The coarse tank of the tests below: dx 5 mm, 0.1 m long, 0.05 m deep.
generation::TankSpec coarseTank() {
    generation::TankSpec t;
    t.dx = 0.005;
    t.length = 0.1;
    t.depth = 0.05;
    t.fluid.c0 = 10 * std::sqrt(9.81 * t.depth);
    return t;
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

/// Steps 'scheme' from t = 0 until t >= end; returns the time reached.
double runTo(solvers::WcsphScheme& scheme, double end) {
    double time = 0;
    while (time < end) {
        const double dt = scheme.stableDeltaT(time);
        scheme.step(dt);
        time += dt;
    }
    return time;
}

/// The still tank after a run: the RMS speed of the fluid [m/s] and the mean pressure of
/// the lowest row extrapolated to the bed, over rho0 g H.
struct TankRest {
    double rms = 0;
    double bedPressure = 0;
};
TankRest tankRest(const ParticleSet& ps, const generation::TankSpec& t) {
    double sum2 = 0, pBottom = 0;
    std::size_t n = 0;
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
    return {std::sqrt(sum2 / n), pBottom / nBottom / (1000 * 9.81 * t.depth)};
}

/// The tank t run to 0.5 s with the scheme p, walls checked: at rest (RMS velocity below
/// 2 % of sqrt(g H)) and hydrostatic on the bed (within 5 %).
void expectTankStaysAtRest(const generation::TankSpec& t, const solvers::SchemeParams& p) {
    ParticleSet ps = generation::generateTank(t);
    solvers::WcsphScheme scheme(p, ps);
    const double time = runTo(scheme, 0.5);
    scheme.checkWalls(time);
    const TankRest r = tankRest(ps, t);
    EXPECT_LT(r.rms, 0.02 * std::sqrt(9.81 * t.depth)) << "rms velocity " << r.rms;
    EXPECT_NEAR(r.bedPressure, 1.0, 0.05);
}

/// What the isolated patch's momentum did over 50 steps: |m(50) - m(0)| and the scale
/// SUM m |u| it is compared with.
struct MomentumDrift {
    double drift;
    double scale;
    std::uint64_t interactions;
};

/// A 20 x 20 patch of fluid with random velocities and densities, no walls, no gravity,
/// stepped 50 times with the double or the float pair loops.
MomentumDrift isolatedPatchDrift(bool singlePairs) {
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
    solvers::SchemeParams p;
    p.dx = dx;
    p.h = 4.0 / 3.0 * dx;
    p.eos.c0 = 10;
    p.g = Vector2::Zero();
    p.lo = Vector2(-0.05, -0.05);
    p.hi = Vector2(0.07, 0.07);
    p.densityBand = 0.5;
    p.singlePairs = singlePairs;
    solvers::WcsphScheme scheme(p, ps);
    const Vector2 m0 = totalMomentum(ps);
    double scale = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        scale += ps.mass[i] * ps.velocity[i].norm();
    }
    for (int s = 0; s < 50; ++s) {
        const double dt = scheme.stableDeltaT(0);
        scheme.step(dt);
    }
    return {(totalMomentum(ps) - m0).norm(), scale, scheme.interactions()};
}

/// The indices of the wall particles of ps (in its current order).
std::vector<std::uint32_t> wallIndices(const ParticleSet& ps) {
    std::vector<std::uint32_t> walls;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::wall) {
            walls.push_back(static_cast<std::uint32_t>(i));
        }
    }
    return walls;
}

/// ps's walls updated by 'loops' from the fluid, then ps packed with the float copies, as
/// the scheme packs it before a force evaluation (ps in the order of 'cells').
PairArrays packedAfterWalls(const solvers::PairLoops& loops, ParticleSet& ps,
                            const CellList& cells, double rho0) {
    PairArrays a;
    a.single = true;
    a.rhoRef = rho0;
    a.pack(ps);
    loops.walls(ps, a, cells, wallIndices(ps));
    a.pack(ps);
    return a;
}

} // namespace

// An isolated patch of fluid with random velocities, no walls, no gravity: the pair forces
// are antisymmetric, so the total momentum must stay constant to round-off (double loops:
// 1e-12; the float loops: the test further down).
TEST(WcsphScheme, IsolatedPatchConservesMomentum) {
    const MomentumDrift m = isolatedPatchDrift(false);
    EXPECT_LT(m.drift, 1e-12 * m.scale) << "momentum drift " << m.drift;
    EXPECT_GT(m.interactions, 0u);
}

// Hydrostatic tank at rest: velocities stay small and the bottom pressure hydrostatic.
TEST(WcsphScheme, CoarseHydrostaticTankStaysAtRest) {
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    const generation::Box box = generation::tankDomain(t);
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, box);
    solvers::WcsphScheme scheme(p, ps);
    runTo(scheme, 0.5);
    const TankRest r = tankRest(ps, t);
    EXPECT_LT(r.rms, 0.02 * std::sqrt(9.81 * t.depth)) << "rms velocity " << r.rms;
    EXPECT_NEAR(r.bedPressure, 1.0, 0.05);
}

// The same tank with particle shifting on (sph/physics/ShiftingPair.hpp): a lattice at
// rest has nothing to shift, so it stays at rest as well, and no particle crosses a wall.
TEST(WcsphScheme, CoarseHydrostaticTankWithShiftingStaysAtRest) {
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    p.shifting.active = true;
    solvers::WcsphScheme scheme(p, ps);
    const double time = runTo(scheme, 0.5);
    scheme.checkWalls(time);
    double sum2 = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            sum2 += ps.velocity[i].squaredNorm();
            ++n;
        }
    }
    EXPECT_LT(std::sqrt(sum2 / n), 0.02 * std::sqrt(9.81 * t.depth));
    // The first row starts 0.5 dx above the bed and stays there.
    EXPECT_GT(scheme.minWallDistance(), 0.4);
    EXPECT_LT(scheme.minWallDistance(), 0.6);
}

// The surface band of the shifting (sph/physics/ShiftingPair.hpp) on the coarse tank's
// lattice, with a large Ma so that every shift is visible: no fluid particle of the two top
// rows moves along the vertical, the surface particles by their kernel sum and the second
// row through the band. Without the band (surfaceBand 0) the second row moves up, out of the
// water: the swelling of issue 11. (Within a support of the side walls, the ghosts above the
// water tilt the normal of the surface particles; those are left out.)
/// The shifts of one shifting pass over ps at Ma = 0.3 (ps is put in cell order).
std::vector<Vector2> shiftsOf(const solvers::SchemeParams& p, ParticleSet& ps) {
    const auto loops = solvers::makePairLoops(p);
    CellList cells(p.lo, p.hi, loops->support() + p.skin * p.h);
    cells.build(ps.position);
    ps.permute(cells.order());
    PairArrays a;
    a.single = p.singlePairs; // the float loops read the float copies
    a.rhoRef = p.eos.rho0;
    a.pack(ps);
    std::vector<Vector2> shift;
    std::vector<Scalar> div;
    loops->shifts(a, cells, ps.kind.data(), 0.3 * p.eos.c0, shift, div);
    return shift;
}

TEST(WcsphScheme, ShiftingKeepsTheSurfaceRowsInTheWater) {
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    p.shifting.active = true;
    auto secondRowLift = [&](double band) {
        p.shifting.surfaceBand = band;
        const std::vector<Vector2> shift = shiftsOf(p, ps);
        double topY = -1e9;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] == ParticleKind::fluid) {
                topY = std::max(topY, ps.position[i].y());
            }
        }
        double lift = 0, topLift = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            // Away from the side walls, whose ghosts above the water tilt the normal.
            const double x = ps.position[i].x();
            if (ps.kind[i] != ParticleKind::fluid || x < 4 * t.dx || x > t.length - 4 * t.dx) {
                continue;
            }
            const double below = (topY - ps.position[i].y()) / t.dx;
            if (std::abs(below - 1) < 0.01) {
                lift = std::max(lift, shift[i].y() / t.dx);
            } else if (std::abs(below) < 0.01) {
                topLift = std::max(topLift, std::abs(shift[i].y()) / t.dx);
            }
        }
        EXPECT_LT(topLift, 1e-12) << "band " << band;
        return lift;
    };
    EXPECT_LT(secondRowLift(1.5), 1e-12);
    EXPECT_GT(secondRowLift(0.0), 1e-6);
}

// shifting { wallBand N; }: only fluid particles with a wall particle closer than N dx
// shift. On the coarse tank's lattice, disturbed so that every particle has a shift, the
// particles farther than the band from every wall do not move, those next to the bed do,
// and with no band (0) the far ones move too.
TEST(WcsphScheme, ShiftingWallBandLeavesTheBulkAlone) {
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) { // a deterministic disorder of 0.1 dx
            ps.position[i] += 0.1 * t.dx * Vector2(std::sin(37.0 * i), std::cos(91.0 * i));
        }
    }
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    p.shifting.active = true;
    p.shifting.surfaceBand = 0;
    auto moved = [&](double wallBand, double& near, double& far) {
        p.shifting.wallBand = wallBand;
        ParticleSet q = ps;
        const std::vector<Vector2> shift = shiftsOf(p, q);
        near = far = 0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            if (q.kind[i] != ParticleKind::fluid) {
                continue;
            }
            // Distance to the nearest wall particle, in dx.
            double d2 = 1e300;
            for (std::size_t j = 0; j < q.size(); ++j) {
                if (q.kind[j] == ParticleKind::wall) {
                    d2 = std::min(d2, (q.position[i] - q.position[j]).squaredNorm());
                }
            }
            const double d = std::sqrt(d2) / t.dx;
            const double s = shift[i].norm() / t.dx;
            if (d < 1.2) {
                near = std::max(near, s);
            } else if (d > 2.2) {
                far = std::max(far, s);
            }
        }
    };
    double near = 0, far = 0;
    moved(2.0, near, far);
    EXPECT_GT(near, 1e-4);
    EXPECT_EQ(far, 0.0);
    moved(0.0, near, far);
    EXPECT_GT(near, 1e-4);
    EXPECT_GT(far, 1e-4);
}

// The divergence pass of the density correction (solvers/wcsph/ParticleShifting.hpp) on the
// coarse tank's lattice, for fields whose divergence is known: a uniform shift moves the
// water rigidly and changes no density (zero to round-off more than a support from the
// walls, the free surface included: the truncated kernel does not matter); a linear one,
// dr = e r, spreads it evenly, div = 2 e in 2D, inside the water (more than a support from
// the surface and the walls; the lattice sum of the Gaussian at h = 4/3 dx is exact to a few
// 1e-4). The wall ghosts count as water that does not shift, so a uniform shift down moves
// the bed row onto them and compresses it.
TEST(WcsphScheme, ShiftDivergenceOfKnownFields) {
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    const solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    const kernels::RenormalisedGaussian K(p.h);
    CellList cells(p.lo, p.hi, K.support() + p.skin * p.h);
    cells.build(ps.position);
    ps.permute(cells.order());
    PairArrays a;
    a.pack(ps);
    const std::size_t n = ps.size();
    std::vector<double> dx(n + PairArrays::padding, 0.0), dy(n + PairArrays::padding, 0.0);
    std::vector<Scalar> div(n);
    solvers::CompactSubset shifted;
    const sph::NeighbourLoop<solvers::ShiftDivergence<kernels::RenormalisedGaussian>> loop;
    auto run = [&](auto field) {
        for (std::size_t i = 0; i < n; ++i) {
            const Vector2 d = ps.kind[i] == ParticleKind::fluid ? field(ps.position[i])
                                                                : Vector2::Zero();
            dx[i] = d.x();
            dy[i] = d.y();
        }
        shifted.build(a, n, [&](std::size_t i) { return dx[i] != 0 || dy[i] != 0; });
        const solvers::ShiftDivergence<kernels::RenormalisedGaussian> body{
            a, cells, ps.kind.data(), K, dx.data(), dy.data(), 1.0, div.data(), shifted};
        loop(body, static_cast<std::ptrdiff_t>(n));
    };
    const double e = 1e-3;
    run([&](const Vector2&) { return Vector2(0.3 * e * t.dx, -0.2 * e * t.dx); });
    auto awayFromWalls = [&](const Vector2& r) {
        return r.y() > 4 * t.dx && r.x() > 4 * t.dx && r.x() < t.length - 4 * t.dx;
    };
    int compressed = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2 r = ps.position[i];
        if (ps.kind[i] != ParticleKind::fluid) {
            EXPECT_EQ(div[i], 0.0);
        } else if (awayFromWalls(r)) {
            EXPECT_NEAR(div[i], 0.0, 1e-15) << "particle " << i;
        } else if (r.y() < t.dx && r.x() > 4 * t.dx && r.x() < t.length - 4 * t.dx) {
            EXPECT_LT(div[i], -1e-6) << "particle " << i;
            ++compressed;
        }
    }
    EXPECT_GT(compressed, 5);
    run([&](const Vector2& r) { return Vector2(e * r); });
    int inside = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2 r = ps.position[i];
        if (ps.kind[i] == ParticleKind::fluid && awayFromWalls(r) && r.y() < t.depth - 4 * t.dx) {
            EXPECT_NEAR(div[i] / (2 * e), 1.0, 1e-3) << "particle " << i;
            ++inside;
        }
    }
    EXPECT_GT(inside, 10);

    // Only the bed row shifts (a wall band): the particles that do not shift take the
    // shortcut over their shifted neighbours alone; every particle's divergence must still
    // be the sum over all of its neighbours, summed here pair by pair over the whole tank.
    run([&](const Vector2& r) {
        return r.y() < t.dx ? Vector2(0.3 * e * t.dx * std::sin(40 * r.x()), 0.2 * e * t.dx)
                            : Vector2::Zero();
    });
    int still = 0, reached = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        double s = 0;
        for (std::size_t j = 0; j < n; ++j) {
            const Vector2 rij = ps.position[i] - ps.position[j];
            const double r2 = rij.squaredNorm();
            if (j == i || r2 >= K.support2()) {
                continue;
            }
            s += ((dx[j] - dx[i]) * rij.x() + (dy[j] - dy[i]) * rij.y()) * K.F(r2) * a.vol[j];
        }
        EXPECT_NEAR(div[i], s, 1e-12 + 1e-9 * std::abs(s)) << "particle " << i;
        if (dx[i] == 0 && dy[i] == 0) {
            ++still;
            reached += s != 0 ? 1 : 0;
        }
    }
    EXPECT_GT(still, 100);
    EXPECT_GT(reached, 20); // still particles with shifted neighbours: the shortcut's sums
}

// SummationDensity (the input of sphSchemes densityRelaxation) on the hydrostatic tank's
// lattice: inside the water the summation density is the particle's own density (the
// kernel average of a density linear in depth), and the edge measure is zero; on the top
// row 30 % of the support is air and the edge reads about 0.5, and on the fourth row down it
// is below edgeFull. The same lattice stretched by 5 % reads a summation density 1.05^2
// times lower, with the edge still zero inside: the measure sees the spacing, not the
// volumes m / rho.
TEST(WcsphScheme, SummationDensityOfALatticeAndOfAStretchedOne) {
    const generation::TankSpec t = coarseTank();
    const ParticleSet ps = generation::generateTank(t);
    const solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    const kernels::RenormalisedGaussian K(p.h);
    const Scalar invS = 1.0 / solvers::latticeKernelSum(K, t.dx);
    EXPECT_NEAR(invS, 1.0, 0.01); // the kernel is normalised: its lattice sum is near 1
    const sph::NeighbourLoop<solvers::SummationDensity<kernels::RenormalisedGaussian>> loop;
    for (const Scalar stretch : {1.0, 1.05}) {
        ParticleSet q = ps;
        for (auto& r : q.position) {
            r *= stretch;
        }
        CellList cells(p.lo * stretch, p.hi * stretch, K.support() + p.skin * p.h);
        cells.build(q.position);
        q.permute(cells.order());
        PairArrays a;
        a.pack(q);
        std::vector<Scalar> rhoSum(q.size(), -1), edge(q.size(), -1);
        const solvers::SummationDensity<kernels::RenormalisedGaussian> body{
            a, cells, q.kind.data(), K, invS, p.h * t.dx * t.dx, rhoSum.data(), edge.data()};
        loop(body, static_cast<std::ptrdiff_t>(q.size()));
        const Scalar L = stretch * t.dx; // the spacing
        const Scalar yTop = stretch * (t.depth - 0.5 * t.dx);
        int inside = 0, top = 0, fourth = 0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const Vector2 r = q.position[i];
            if (q.kind[i] != ParticleKind::fluid) {
                EXPECT_EQ(rhoSum[i], q.rho[i]);
                EXPECT_EQ(edge[i], 1.0);
                continue;
            }
            if (!(r.x() > 4 * L && r.x() < stretch * t.length - 4 * L)) {
                continue; // the side walls' ghosts
            }
            if (r.y() > 3.5 * L && r.y() < yTop - 3.9 * L) {
                // Exact on the lattice itself; stretched, the lattice sum of W at 1.05 dx
                // is the kernel's integral over (1.05 dx)^2 to 4e-5.
                EXPECT_NEAR(rhoSum[i] * stretch * stretch / q.rho[i], 1.0,
                            stretch == 1.0 ? 1e-9 : 1e-4)
                    << "particle " << i;
                EXPECT_LT(edge[i], 1e-9) << "particle " << i;
                ++inside;
            } else if (std::abs(r.y() - yTop) < 0.1 * L) {
                EXPECT_GT(edge[i], 0.4) << "particle " << i;
                EXPECT_LT(edge[i], 0.6) << "particle " << i;
                // The top row sits dx/2 under the surface: erfc(0.375) / 2 = 30 % of its
                // support is air.
                EXPECT_NEAR(rhoSum[i] * stretch * stretch / q.rho[i], 0.71, 0.02) << "particle " << i;
                ++top;
            } else if (std::abs(r.y() - (yTop - 3 * L)) < 0.1 * L) {
                EXPECT_LT(edge[i], solvers::DensityRelaxation{}.edgeFull) << "particle " << i;
                ++fourth;
            }
        }
        EXPECT_GT(inside, 5);
        EXPECT_GT(top, 5);
        EXPECT_GT(fourth, 5);
    }
}

// densityRelaxation on the still tank: a lattice at rest is its own summation density, so
// the relaxation leaves it at rest (the bounds of the test without it), and no particle
// crosses a wall.
TEST(WcsphScheme, CoarseHydrostaticTankWithDensityRelaxationStaysAtRest) {
    const generation::TankSpec t = coarseTank();
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    p.relaxation.time = 0.01;
    p.relaxation.period = 0.001;
    expectTankStaysAtRest(t, p);
}

// A loose field: the tank's water spread 4 % apart in each direction at the start, its
// densities left hydrostatic (as the continuity equation leaves a field that came apart).
// Without relaxation it keeps the volume its spacing gives (the continuity equation sees no
// compression); with it the density falls towards the summation density and the water
// settles lower.
TEST(WcsphScheme, DensityRelaxationClosesALooseParticleField) {
    const generation::TankSpec t = coarseTank();
    auto topAfter = [&](Scalar relaxationTime) {
        ParticleSet ps = generation::generateTank(t);
        std::vector<std::uint8_t> outside(ps.size(), 0);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != ParticleKind::fluid) {
                continue;
            }
            const Vector2 r = ps.position[i];
            ps.position[i] = Vector2(0.5 * t.length + 1.04 * (r.x() - 0.5 * t.length), 1.04 * r.y());
            const Scalar x = ps.position[i].x();
            // The widened water's outer columns would lie in the side walls: dropped.
            outside[i] = !(x > 0.5 * t.dx && x < t.length - 0.5 * t.dx);
        }
        ps.removeIf(outside);
        solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
        p.relaxation.time = relaxationTime;
        solvers::WcsphScheme scheme(p, ps);
        const double time = runTo(scheme, 0.3);
        scheme.checkWalls(time);
        Scalar top = 0, sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] == ParticleKind::fluid) {
                top = std::max(top, ps.position[i].y());
            }
        }
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] == ParticleKind::fluid && ps.position[i].y() > top - 0.5 * t.dx) {
                sum += ps.position[i].y();
                ++n;
            }
        }
        return sum / n; // the mean height of the top row
    };
    const Scalar loose = topAfter(0);
    const Scalar relaxed = topAfter(0.02);
    // 10 rows 4 % apart stand 0.4 dx above the lattice's; relaxed, most of that goes (the
    // first build read 0.0496 m without and 0.0445 m with: the loose field also sank at the
    // sides, where its outer columns were dropped).
    EXPECT_GT(loose - relaxed, 0.2 * t.dx) << "top row without " << loose << ", with " << relaxed;
}

namespace {

bool isFloat(double v) { return static_cast<double>(static_cast<float>(v)) == v; }

/// The coarse tank with a random velocity field (so every field moves), stepped 'steps'
/// times.
ParticleSet steppedTank(const solvers::SchemeParams* override, int steps) {
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> du(-0.01, 0.01);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            ps.velocity[i] = Vector2(du(rng), du(rng));
        }
    }
    const solvers::SchemeParams p =
        override ? *override : tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    solvers::WcsphScheme scheme(p, ps);
    double time = 0;
    for (int s = 0; s < steps; ++s) {
        const double dt = scheme.stableDeltaT(time);
        scheme.step(dt);
        time += dt;
    }
    return ps;
}

solvers::SchemeParams coarseTankParams(bool single) {
    const generation::TankSpec t = coarseTank();
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    p.singleFields = single;
    return p;
}

} // namespace

// fieldPrecision single: after a step every velocity, density and pressure (fluid and walls)
// is a float; positions are not rounded. fieldPrecision double is the default, bitwise.
TEST(WcsphScheme, SingleFieldsAreFloatAfterAStep) {
    const solvers::SchemeParams single = coarseTankParams(true);
    const ParticleSet ps = steppedTank(&single, 3);
    std::size_t notFloatX = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        EXPECT_TRUE(isFloat(ps.rho[i])) << "rho[" << i << "] = " << ps.rho[i];
        EXPECT_TRUE(isFloat(ps.p[i])) << "p[" << i << "] = " << ps.p[i];
        EXPECT_TRUE(isFloat(ps.velocity[i].x()) && isFloat(ps.velocity[i].y()))
            << "U[" << i << "] = " << ps.velocity[i].transpose();
        notFloatX += ps.kind[i] == ParticleKind::fluid && !isFloat(ps.position[i].y());
    }
    EXPECT_GT(notFloatX, 0u) << "positions must stay double";

    const ParticleSet byDefault = steppedTank(nullptr, 3);
    const solvers::SchemeParams dbl = coarseTankParams(false);
    const ParticleSet explicitDouble = steppedTank(&dbl, 3);
    ASSERT_EQ(byDefault.size(), explicitDouble.size());
    ASSERT_EQ(byDefault.size(), ps.size());
    std::size_t differ = 0, notFloatRho = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        EXPECT_EQ(byDefault.position[i], explicitDouble.position[i]) << i;
        EXPECT_EQ(byDefault.velocity[i], explicitDouble.velocity[i]) << i;
        EXPECT_EQ(byDefault.rho[i], explicitDouble.rho[i]) << i;
        EXPECT_EQ(byDefault.p[i], explicitDouble.p[i]) << i;
        differ += byDefault.rho[i] != ps.rho[i];
        notFloatRho += !isFloat(byDefault.rho[i]);
    }
    // The option does something: the double run is not already float, and single differs.
    EXPECT_GT(notFloatRho, 0u);
    EXPECT_GT(differ, 0u);
}

// The three force-loop paths (branchy scalar for CPUs without AVX2, 2-wide masked, 4-wide
// AVX2 where the CPU has it; chosen at construction, WCSPH_SIMD_WIDTH forces a narrower one)
// compute the same sums in different orders: after 5 steps of a moving tank they agree to
// round-off, and each path is bitwise reproducible.
TEST(WcsphScheme, ScalarAndSimdPathsAgree) {
    const char* old = std::getenv("WCSPH_SIMD_WIDTH");
    const std::string saved = old ? old : "";
    solvers::SchemeParams dbl = coarseTankParams(false);
    dbl.singlePairs = false; // the double loops at every width
    const auto run = [&dbl](const char* width) {
        setenv("WCSPH_SIMD_WIDTH", width, 1);
        return steppedTank(&dbl, 5);
    };
    const ParticleSet scalar = run("1");
    const ParticleSet scalarAgain = run("1");
    const ParticleSet sse = run("2");
    const ParticleSet widest = run("4"); // 4 where the CPU has AVX2, else its best path
    if (old) {
        setenv("WCSPH_SIMD_WIDTH", saved.c_str(), 1);
    } else {
        unsetenv("WCSPH_SIMD_WIDTH");
    }
    ASSERT_EQ(scalar.size(), sse.size());
    ASSERT_EQ(scalar.size(), widest.size());
    double maxDx = 0, maxDu = 0, maxDrho = 0;
    for (std::size_t i = 0; i < scalar.size(); ++i) {
        EXPECT_EQ(scalar.position[i], scalarAgain.position[i]) << i;
        EXPECT_EQ(scalar.rho[i], scalarAgain.rho[i]) << i;
        for (const ParticleSet* other : {&sse, &widest}) {
            ASSERT_EQ(scalar.id[i], other->id[i]) << i;
            maxDx = std::max(maxDx, (scalar.position[i] - other->position[i]).norm());
            maxDu = std::max(maxDu, (scalar.velocity[i] - other->velocity[i]).norm());
            maxDrho = std::max(maxDrho, std::abs(scalar.rho[i] - other->rho[i]));
        }
    }
    // Measured on the development machine: 4e-19 m, 2e-17 m/s, 1.1e-13 kg/m3 (last bits).
    EXPECT_LT(maxDx, 1e-16);  // positions ~0.1 m
    EXPECT_LT(maxDu, 1e-15);  // velocities ~0.01 m/s
    EXPECT_LT(maxDrho, 1e-11); // rho ~1000 kg/m3: 1e-14 relative
}

// ---- pair terms on two hand-placed particles ----

TEST(Physics, LinearEquationOfState) {
    const sph::EosParams e{1000, 12};
    EXPECT_DOUBLE_EQ(sph::pressure(1000, e), 0.0);
    EXPECT_DOUBLE_EQ(sph::pressure(1001, e), 144.0);
    EXPECT_DOUBLE_EQ(sph::pressure(999, e), -144.0);
    EXPECT_NEAR(sph::density(sph::pressure(1003.25, e), e), 1003.25, 1e-12);
}

namespace {

/// The pair terms of i and its one neighbour j, from the solver's pair function.
sph::FluidSums<double> onePair(const kernels::RenormalisedGaussian& K, const Vector2& xi,
                               const Vector2& xj, const sph::PairState<double>& si,
                               const sph::PairState<double>& sj, double Vj,
                               const sph::FluidPairParams<double>& c) {
    const Vector2 r = xi - xj;
    const double r2 = r.squaredNorm();
    sph::FluidSums<double> s;
    sph::fluidPair(si, sj, r.x(), r.y(), r2, K.F(r2) * Vj, kernels::simd::AllLanes{}, c, s);
    return s;
}

} // namespace

TEST(Physics, PairForcesAreAntisymmetric) {
    const kernels::RenormalisedGaussian K(0.0013);
    const Vector2 xi(0.001, 0.002), xj(0.0021, 0.0013);
    const double mi = 1.1e-3, mj = 0.9e-3;
    const sph::PairState<double> si{0.3, -0.1, 1002, 200}, sj{-0.2, 0.05, 998, -200};
    sph::FluidPairParams<double> c;
    c.eta2 = 0.01 * K.h() * K.h();
    c.viscCoeff = 1; // pressure plus viscous acceleration, no gravity
    c.gy = 0;
    auto force = [&](const Vector2& xa, const Vector2& xb, const sph::PairState<double>& sa,
                     const sph::PairState<double>& sb, double ma, double mb) {
        const sph::FluidSums<double> s = onePair(K, xa, xb, sa, sb, mb / sb.rho, c);
        const sph::FluidRates<double> r = sph::fluidRates(sa, s, c);
        return Vector2(ma * Vector2(r.ax, r.ay));
    };
    const Vector2 fij = force(xi, xj, si, sj, mi, mj);
    const Vector2 fji = force(xj, xi, sj, si, mj, mi);
    EXPECT_GT(fij.norm(), 0);
    EXPECT_NEAR((fij + fji).norm(), 0.0, 1e-15 * fij.norm());
}

TEST(Physics, ContinuityAndDiffusionSigns) {
    const kernels::RenormalisedGaussian K(0.0013);
    const Vector2 xi(0, 0), xj(0.001, 0); // j to the right of i
    sph::FluidPairParams<double> c;
    c.eta2 = 0.01 * K.h() * K.h();
    // i moving towards j: density of i grows.
    EXPECT_GT(onePair(K, xi, xj, {0.1, 0, 1000, 0}, {0, 0, 1000, 0}, 1e-6, c).div, 0);
    // Diffusion moves density from the denser particle to the lighter one.
    EXPECT_GT(onePair(K, xi, xj, {0, 0, 1000, 0}, {0, 0, 1001, 0}, 1e-6, c).diff, 0);
    EXPECT_LT(onePair(K, xi, xj, {0, 0, 1001, 0}, {0, 0, 1000, 0}, 1e-6, c).diff, 0);
    // Fourtakas form: a hydrostatic density difference diffuses nothing.
    const double hydroCoeff = 1000 / 100.0;
    const Vector2 above(0, 0.001), below(0, 0); // i above j
    const double rhoJ = 1000, rhoI = rhoJ - hydroCoeff * 9.81 * 0.001; // hydrostatic
    const sph::PairState<double> si{0, 0, rhoI, 0}, sj{0, 0, rhoJ, 0};
    const double without = onePair(K, above, below, si, sj, 1e-6, c).diff;
    c.hgy = hydroCoeff * -9.81;
    const double withCorrection = onePair(K, above, below, si, sj, 1e-6, c).diff;
    EXPECT_GT(std::abs(without), 0);
    EXPECT_LT(std::abs(withCorrection), 1e-9 * std::abs(without));
}

// Free-slip ghost: a fluid layer moving along the bed gives its ghosts the same tangential
// velocity and the opposite normal one, and the hydrostatic pressure below the bed.
TEST(GhostWalls, FreeSlipMirrorsNormalVelocityAndCarriesHydrostatics) {
    generation::TankSpec t;
    t.dx = 0.005;
    t.length = 0.2;
    t.depth = 0.05;
    t.fluid.c0 = 10;
    ParticleSet ps = generation::generateTank(t);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            ps.velocity[i] = Vector2(0.2, -0.05);
        }
    }
    const generation::Box box = generation::tankDomain(t);
    const kernels::RenormalisedGaussian K(4.0 / 3.0 * t.dx);
    CellList cells(box.min, box.max, K.support());
    cells.build(ps.position);
    ps.permute(cells.order());
    const std::vector<std::uint32_t> walls = wallIndices(ps);
    boundaries::WallParams wp;
    wp.eos.c0 = 10;
    boundaries::updateGhostWalls(ps, cells, K, wp, walls);
    int checked = 0;
    for (std::uint32_t k : walls) {
        const Vector2 x = ps.position[k];
        // Bed ghosts in the middle third, away from the side walls.
        if (x.y() < 0 && x.x() > 0.07 && x.x() < 0.13) {
            EXPECT_NEAR(ps.velocity[k].x(), 0.2, 1e-9);
            EXPECT_NEAR(ps.velocity[k].y(), 0.05, 1e-9);
            const double pExpected = 1000 * 9.81 * (t.depth - x.y());
            // Within the weak compressibility: the extrapolation uses rho_j = rho0 (1 + 0.5 %)
            // at c0 = 10 m/s where the generator's profile uses rho0.
            EXPECT_NEAR(ps.p[k] / pExpected, 1.0, 3e-3) << "ghost at " << x.transpose();
            ++checked;
        }
    }
    EXPECT_GT(checked, 20);
}

// sphSchemes pairPrecision single: the AVX2 force and wall loops in 8 float lanes (relative
// positions, pair terms) with the sums in double. CPUs without AVX2 run the double loops
// whatever the setting (nothing to compare there).
// One evaluation on the tank lattice with random velocities: the same interactions (lattice
// nodes at exactly the support radius stay inside the float cut), rates and wall states
// within float's round-off of the pair terms.
TEST(WcsphScheme, FloatPairLoopsAgreeWithDouble) {
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: pairPrecision single runs the double loops";
    }
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> du(-0.01, 0.01);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            ps.velocity[i] = Vector2(du(rng), du(rng));
        }
    }
    solvers::SchemeParams pd = coarseTankParams(false);
    pd.singlePairs = false;
    solvers::SchemeParams pf = pd;
    pf.singlePairs = true;
    pf.symmetricPairs = false; // the gather form (SymmetricPairsAgreeWithGather: the other)
    const auto loopsD = solvers::makePairLoops(pd);
    const auto loopsF = solvers::makePairLoops(pf);
    CellList cells(pd.lo, pd.hi, loopsD->support() + pd.skin * pd.h, 4);
    cells.build(ps.position);
    ps.permute(cells.order());
    const std::vector<std::uint32_t> walls = wallIndices(ps);
    PairArrays a;
    a.single = true;
    a.rhoRef = pd.eos.rho0;
    a.pack(ps);
    // Walls from the fluid: p within float's 6e-8 of the sums (largest wall p ~ 660 Pa).
    ParticleSet wd = ps, wf = ps;
    loopsD->walls(wd, a, cells, walls);
    loopsF->walls(wf, a, cells, walls);
    double pMax = 0, dp = 0, dwu = 0;
    for (const std::uint32_t k : walls) {
        pMax = std::max(pMax, std::abs(wd.p[k]));
        dp = std::max(dp, std::abs(wd.p[k] - wf.p[k]));
        dwu = std::max(dwu, (wd.velocity[k] - wf.velocity[k]).norm());
    }
    EXPECT_GT(pMax, 100.0);
    EXPECT_LT(dp, 1e-6 * pMax) << dp; // measured 2.6e-8 of pMax
    EXPECT_LT(dwu, 1e-8) << dwu;       // velocities 0.01 m/s; measured 5e-10
    a.pack(wd);

    sph::ParticleRates rd, rf;
    rd.resize(ps.size());
    rf.resize(ps.size());
    const solvers::ForceMax md = loopsD->forces(a, cells, wd.kind.data(), rd);
    const solvers::ForceMax mf = loopsF->forces(a, cells, wd.kind.data(), rf);
    EXPECT_EQ(md.count, mf.count) << "the float cut must hold the same lattice neighbours";
    double da = 0, dr = 0, rMax = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            da = std::max(da, (rd.acceleration[i] - rf.acceleration[i]).norm());
            dr = std::max(dr, std::abs(rd.densityRate[i] - rf.densityRate[i]));
            rMax = std::max(rMax, std::abs(rd.densityRate[i]));
        }
    }
    // The pressure terms of one pair are ~100 m/s2 at this depth (p / (rho dx)), 46 of them
    // nearly cancelling: float's 6e-8 each gives ~4e-5 m/s2 at worst. Measured 3e-6.
    EXPECT_LT(da, 4e-5) << da;
    EXPECT_LT(dr, 1e-6 * rMax) << dr; // measured 1.7e-7 of the largest rate
    EXPECT_NEAR(mf.visc, md.visc, 1e-6 * md.visc);
}

// sphSchemes pairLoop symmetric (solvers/wcsph/SymmetricForces.hpp): each pair once, its
// terms applied to both particles. On a tank 1 m long and 0.1 m deep (5000 particles, the
// loop runs parallel) with random velocities and pressures, its particles moved by up to
// 0.04 h after the cells were built (the pairs must come from the cells the particles are
// stored in, not from their current cells), and with the fluid at x > 0.7 m marked as not
// owned (the halo of a decomposed run: its sums dropped, its state still seen):
//  - the same interactions and the same largest pi as the float gather loop (the same float
//    r^2 from either side of a pair);
//  - the rates of the owned fluid as the double gather loop gives them, within float's
//    round-off (the j side sums about 23 terms in float, the gather's lanes about 6);
//  - not owned particles get zero rates;
//  - bitwise the same with 1, 2 and 3 threads (the two colours of chunks).
TEST(WcsphScheme, SymmetricPairsAgreeWithGather) {
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: the symmetric loop needs the float lanes";
    }
    generation::TankSpec t;
    t.dx = 0.005;
    t.length = 1.0;
    t.depth = 0.1;
    t.fluid.c0 = 10 * std::sqrt(9.81 * t.depth);
    ParticleSet ps = generation::generateTank(t);
    solvers::SchemeParams pd = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    pd.singlePairs = false;
    solvers::SchemeParams pg = pd;
    pg.singlePairs = true;
    pg.symmetricPairs = false;
    solvers::SchemeParams pt = pg;
    pt.symmetricPairs = true;
    const auto loopsD = solvers::makePairLoops(pd);
    const auto loopsG = solvers::makePairLoops(pg);
    const auto loopsS = solvers::makePairLoops(pt);
    CellList cells(pd.lo, pd.hi, loopsD->support() + pd.skin * pd.h, 4);
    cells.build(ps.position);
    ps.permute(cells.order());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> du(-0.05, 0.05), dp(-30.0, 30.0), dr(-1.0, 1.0);
    std::vector<ParticleKind> own = ps.kind;
    std::size_t notOwned = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        ps.velocity[i] = Vector2(du(rng), du(rng));
        ps.p[i] += dp(rng);
        ps.rho[i] += 0.01 * dp(rng);
        ps.position[i] += 0.04 * pd.h * Vector2(dr(rng), dr(rng)).normalized();
        if (ps.position[i].x() > 0.7) {
            own[i] = ParticleKind::wall;
            ++notOwned;
        }
    }
    const PairArrays a = packedAfterWalls(*loopsD, ps, cells, pd.eos.rho0);
    ASSERT_GT(ps.size(), 4096u); // the parallel loop (SymmetricForces: 4 blocks of 1024)
    ASSERT_GT(notOwned, 500u);

    sph::ParticleRates rd, rg, rs;
    for (auto* r : {&rd, &rg, &rs}) {
        r->resize(ps.size());
    }
    const solvers::ForceMax md = loopsD->forces(a, cells, own.data(), rd);
    const solvers::ForceMax mg = loopsG->forces(a, cells, own.data(), rg);
    const solvers::ForceMax ms = loopsS->forces(a, cells, own.data(), rs);
    EXPECT_EQ(ms.count, mg.count) << "each pair within the support exactly once";
    EXPECT_GT(ms.count, 40u * (ps.size() / 2));
    EXPECT_EQ(ms.visc, mg.visc);
    EXPECT_NEAR(ms.a2, md.a2, 1e-5 * md.a2);
    EXPECT_DOUBLE_EQ(ms.u2, md.u2);
    double daS = 0, daG = 0, drS = 0, drG = 0, rMax = 0;
    std::size_t zero = 0, owned = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (own[i] != ParticleKind::fluid) {
            zero += rs.acceleration[i].squaredNorm() == 0 && rs.densityRate[i] == 0 ? 1 : 0;
            continue;
        }
        ++owned;
        daS = std::max(daS, (rd.acceleration[i] - rs.acceleration[i]).norm());
        daG = std::max(daG, (rd.acceleration[i] - rg.acceleration[i]).norm());
        drS = std::max(drS, std::abs(rd.densityRate[i] - rs.densityRate[i]));
        drG = std::max(drG, std::abs(rd.densityRate[i] - rg.densityRate[i]));
        rMax = std::max(rMax, std::abs(rd.densityRate[i]));
    }
    EXPECT_EQ(zero, ps.size() - owned);
    // Measured: acceleration within 5.3e-5 m/s2 of the double loop (the float gather: 3.3e-5),
    // density rate within 1.9e-7 of the largest (the gather: 1.5e-7).
    std::printf("symmetric: |da| %.3g (gather %.3g) m/s2, |drho| %.3g (gather %.3g) of %.3g\n",
                daS, daG, drS / rMax, drG / rMax, rMax);
    EXPECT_LT(daS, 1e-4) << daS;
    EXPECT_LT(drS, 1e-6 * rMax) << drS;

    // The thread count does not enter.
    for (int threads : {1, 3}) {
        omp_set_num_threads(threads);
        sph::ParticleRates r;
        r.resize(ps.size());
        const solvers::ForceMax m = loopsS->forces(a, cells, own.data(), r);
        omp_set_num_threads(2);
        EXPECT_EQ(m.count, ms.count);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            differ += r.acceleration[i] != rs.acceleration[i] ||
                              r.densityRate[i] != rs.densityRate[i]
                          ? 1
                          : 0;
        }
        EXPECT_EQ(differ, 0u) << threads << " threads";
    }
}

// The shifting passes (solvers/wcsph/ParticleShifting.hpp) in float lanes (pairPrecision
// single): the shift and the divergence of the density correction as the double loops give
// them, to float's round-off, on a tank whose particles were moved off the lattice (the
// shift is then not zero inside the water), for the whole water and for a wall band. The
// surface test (kernel sum against 0.9) must pick the same particles.
TEST(WcsphScheme, FloatShiftingLoopsAgreeWithDouble) {
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: pairPrecision single runs the double loops";
    }
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.15 * t.dx, 0.15 * t.dx);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            ps.position[i] += Vector2(jitter(rng), jitter(rng));
        }
    }
    for (const double wallBand : {0.0, 1.5}) {
        solvers::SchemeParams pd = coarseTankParams(false);
        pd.shifting.active = true;
        pd.shifting.wallBand = wallBand;
        pd.singlePairs = false;
        solvers::SchemeParams pf = pd;
        pf.singlePairs = true;
        const auto loopsD = solvers::makePairLoops(pd);
        const auto loopsF = solvers::makePairLoops(pf);
        ParticleSet q = ps;
        CellList cells(pd.lo, pd.hi, loopsD->support() + pd.skin * pd.h, 4);
        cells.build(q.position);
        q.permute(cells.order());
        PairArrays a;
        a.single = true;
        a.rhoRef = pd.eos.rho0;
        a.pack(q);
        std::vector<Vector2> shiftD, shiftF;
        std::vector<Scalar> divD, divF;
        const double maxSpeed = 0.1;
        loopsD->shifts(a, cells, q.kind.data(), maxSpeed, shiftD, divD);
        loopsF->shifts(a, cells, q.kind.data(), maxSpeed, shiftF, divF);
        ASSERT_EQ(shiftD.size(), shiftF.size());
        double sMax = 0, ds = 0, dMax = 0, dd = 0;
        std::size_t movedD = 0, movedF = 0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            sMax = std::max(sMax, shiftD[i].norm());
            ds = std::max(ds, (shiftD[i] - shiftF[i]).norm());
            dMax = std::max(dMax, std::abs(divD[i]));
            dd = std::max(dd, std::abs(divD[i] - divF[i]));
            movedD += shiftD[i] != Vector2::Zero();
            movedF += shiftF[i] != Vector2::Zero();
        }
        EXPECT_GT(sMax, 1e-4 * t.dx) << "wallBand " << wallBand;
        EXPECT_GT(dMax, 1e-6) << "wallBand " << wallBand;
        EXPECT_EQ(movedD, movedF) << "wallBand " << wallBand;
        // Each shift is a sum of ~46 pair terms of either sign; float's 6e-8 of each term.
        EXPECT_LT(ds, 1e-5 * sMax) << "wallBand " << wallBand;
        EXPECT_LT(dd, 1e-4 * dMax) << "wallBand " << wallBand;
        std::printf("wallBand %.1f: %zu shifted, largest shift %.3g dx, |float - double| %.3g "
                    "of it; divergence %.3g, |float - double| %.3g of it\n",
                    wallBand, movedD, sMax / t.dx, ds / sMax, dMax, dd / dMax);
    }
}

// The float force loop packs each particle's neighbours before the pair terms
// (sph/neighbours/CompactedCandidates.hpp) with WCSPH_FLOAT_LOOP=packed; the default is the
// one-pass masked float loop. Both must find the same neighbours and give the same rates to float's
// round-off (the lanes hold other neighbours, so the float sums round differently), and the
// packed loop must give the same rates from one run to the next.
TEST(WcsphScheme, PackedFloatForceLoopAgreesWithMasked) {
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: pairPrecision single runs the double loops";
    }
    const generation::TankSpec t = coarseTank();
    ParticleSet ps = generation::generateTank(t);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> du(-0.01, 0.01);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            ps.velocity[i] = Vector2(du(rng), du(rng));
        }
    }
    solvers::SchemeParams pf = coarseTankParams(false);
    pf.singlePairs = true;
    pf.symmetricPairs = false; // both are forms of the gather loop
    ::unsetenv("WCSPH_FLOAT_LOOP");
    const auto masked = solvers::makePairLoops(pf);
    ::setenv("WCSPH_FLOAT_LOOP", "packed", 1);
    const auto packed = solvers::makePairLoops(pf);
    ::unsetenv("WCSPH_FLOAT_LOOP");
    CellList cells(pf.lo, pf.hi, packed->support() + pf.skin * pf.h, 4);
    cells.build(ps.position);
    ps.permute(cells.order());
    const PairArrays a = packedAfterWalls(*packed, ps, cells, pf.eos.rho0);
    sph::ParticleRates rm, rp, rp2;
    rm.resize(ps.size());
    rp.resize(ps.size());
    rp2.resize(ps.size());
    const solvers::ForceMax mm = masked->forces(a, cells, ps.kind.data(), rm);
    const solvers::ForceMax mp = packed->forces(a, cells, ps.kind.data(), rp);
    packed->forces(a, cells, ps.kind.data(), rp2);
    EXPECT_EQ(mm.count, mp.count);
    EXPECT_GT(mp.count, 40 * ps.count(ParticleKind::fluid));
    double da = 0, dr = 0, rMax = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        EXPECT_EQ(rp.acceleration[i], rp2.acceleration[i]) << i;
        EXPECT_EQ(rp.densityRate[i], rp2.densityRate[i]) << i;
        if (ps.kind[i] == ParticleKind::fluid) {
            da = std::max(da, (rm.acceleration[i] - rp.acceleration[i]).norm());
            dr = std::max(dr, std::abs(rm.densityRate[i] - rp.densityRate[i]));
            rMax = std::max(rMax, std::abs(rm.densityRate[i]));
        } else {
            EXPECT_EQ(rp.acceleration[i], Vector2::Zero()) << i;
            EXPECT_EQ(rp.densityRate[i], 0.0) << i;
        }
    }
    // The same bounds as float against double (FloatPairLoopsAgreeWithDouble): both sides
    // are float sums of the same pairs in another order.
    EXPECT_LT(da, 4e-5) << da;
    EXPECT_LT(dr, 1e-6 * rMax) << dr;
    EXPECT_GT(da + dr, 0.0) << "both loops ran the same code: WCSPH_FLOAT_LOOP not read?";
    EXPECT_NEAR(mp.visc, mm.visc, 1e-6 * mm.visc);
    std::printf("packed - masked float force loop: |da| max %.3g m/s2, |drho/dt| max %.3g "
                "(largest %.3g)\n", da, dr, rMax);
}

// Five steps of the moving tank: the float loops are bitwise reproducible, and the state
// follows the double loops to round-off, except where a pair moves across the support radius
// within the float cut's widening (5e-7 of the radius): such a pair counts in one loop and not
// the other, worth F(3h) = 1.2e-4 F(0) for the C0 Gaussian. So most particles agree to
// round-off (the median), and the others to a pair at the support radius.
TEST(WcsphScheme, FloatPairLoopsFollowDoubleOverSteps) {
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: pairPrecision single runs the double loops";
    }
    solvers::SchemeParams single = coarseTankParams(false);
    single.singlePairs = true;
    solvers::SchemeParams dbl = single;
    dbl.singlePairs = false;
    const ParticleSet f = steppedTank(&single, 5);
    const ParticleSet fAgain = steppedTank(&single, 5);
    const ParticleSet d = steppedTank(&dbl, 5);
    ASSERT_EQ(f.size(), d.size());
    std::vector<double> du, drho;
    for (std::size_t i = 0; i < f.size(); ++i) {
        ASSERT_EQ(f.id[i], d.id[i]) << i;
        EXPECT_EQ(f.position[i], fAgain.position[i]) << i;
        EXPECT_EQ(f.rho[i], fAgain.rho[i]) << i;
        if (f.kind[i] == ParticleKind::fluid) {
            du.push_back((f.velocity[i] - d.velocity[i]).norm());
            drho.push_back(std::abs(f.rho[i] - d.rho[i]));
        }
    }
    std::sort(du.begin(), du.end());
    std::sort(drho.begin(), drho.end());
    const std::size_t mid = du.size() / 2;
    std::printf("float - double after 5 steps: |du| median %.3g max %.3g m/s, |drho| median "
                "%.3g max %.3g kg/m3\n", du[mid], du.back(), drho[mid], drho.back());
    EXPECT_GT(drho.back(), 0.0) << "the float loops must actually run";
    // Velocities change by ~1e-3 m/s per step here; float sums carry ~1e-6 of that. The
    // median particle is not reached by the few pairs that cross the support radius.
    EXPECT_LT(du[mid], 1e-8) << du[mid];
    EXPECT_LT(drho[mid], 1e-6) << drho[mid];
    // One pair at the support radius over 5 steps: (p_i + p_j) F(3h) r V / rho dt ~ 4e-6 m/s.
    EXPECT_LT(du.back(), 2e-5) << du.back();
}

// The isolated patch with the float loops: momentum is conserved to float's round-off of
// the pair terms (each side of a pair rounds its own volumes), not to double's.
TEST(WcsphScheme, FloatPairLoopsConserveMomentumToFloatRoundOff) {
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: pairPrecision single runs the double loops";
    }
    const MomentumDrift m = isolatedPatchDrift(true);
    RecordProperty("relativeDrift", std::to_string(m.drift / m.scale));
    EXPECT_LT(m.drift, 1e-6 * m.scale) << "momentum drift " << m.drift;
    EXPECT_GT(m.drift, 0.0) << "float round-off should show (or the loops are double)";
}

namespace {

/// The coarse tank with every fluid pressure set to p (rho from the EOS), at rest; the
/// walls listed in cell order.
struct UniformTank {
    generation::TankSpec t = coarseTank();
    ParticleSet ps;
    generation::Box box;
    std::vector<std::uint32_t> walls;
};

UniformTank uniformTank(double p, double depth = 0.05) {
    UniformTank u;
    u.t.depth = depth;
    u.t.wallHeight = 0.1; // side walls standing dry above the water
    u.ps = generation::generateTank(u.t);
    u.box = generation::tankDomain(u.t);
    for (std::size_t i = 0; i < u.ps.size(); ++i) {
        if (u.ps.kind[i] == ParticleKind::fluid) {
            u.ps.p[i] = p;
            u.ps.rho[i] = 1000 + p / (u.t.fluid.c0 * u.t.fluid.c0);
        }
    }
    return u;
}

} // namespace

// Wall separation at the ghosts: water at -300 Pa (no gravity in the ghost extrapolation).
// 10 rows deep, a bed ghost's node has no air within its support: it keeps the water's
// -300 Pa, with the paper's walls and with separation alike. 2 rows deep, air is within the
// support of the nodes: separation clamps those ghosts to 0. The ghosts of the dry side
// walls above the water are flagged dry (their image is air; the scheme asks for the flags
// only with separation), those under the water not.
TEST(GhostWalls, SeparationClampsTensionWhereAirIsNearAndFlagsTheDryNodes) {
    for (double depth : {0.05, 0.01}) {
        for (bool separation : {false, true}) {
            UniformTank u = uniformTank(-300, depth);
            const kernels::RenormalisedGaussian K(4.0 / 3.0 * u.t.dx);
            CellList cells(u.box.min, u.box.max, K.support());
            cells.build(u.ps.position);
            u.ps.permute(cells.order());
            for (std::size_t i = 0; i < u.ps.size(); ++i) {
                if (u.ps.kind[i] == ParticleKind::wall) {
                    u.walls.push_back(static_cast<std::uint32_t>(i));
                }
            }
            boundaries::WallParams wp;
            wp.eos.c0 = u.t.fluid.c0;
            wp.g = Vector2::Zero();
            wp.separation = separation;
            wp.solidReach2 = 0.5625 * u.t.dx * u.t.dx;
            std::vector<std::uint8_t> dry;
            boundaries::updateGhostWalls(u.ps, cells, K, wp, u.walls, &dry);
            ASSERT_EQ(dry.size(), u.walls.size());
            const bool clamped = separation && depth < 0.02;
            int bed = 0, dryAbove = 0, wetSide = 0;
            for (std::size_t w = 0; w < u.walls.size(); ++w) {
                const std::uint32_t k = u.walls[w];
                const Vector2 x = u.ps.position[k];
                const bool side = x.x() < 0 || x.x() > u.t.length;
                if (!side && x.y() < 0 && x.y() > -2 * u.t.dx && x.x() > 0.03 && x.x() < 0.07) {
                    EXPECT_NEAR(u.ps.p[k], clamped ? 0.0 : -300.0, 1e-6)
                        << "depth " << depth << ", ghost at " << x.transpose();
                    EXPECT_EQ(dry[w], 0);
                    ++bed;
                }
                if (side && x.y() > depth + 4 * u.t.dx) { // the support above the water
                    EXPECT_EQ(dry[w], 1) << x.transpose();
                    EXPECT_EQ(u.ps.p[k], 0.0);
                    ++dryAbove;
                }
                if (side && x.y() > 0 && x.y() < depth - 4 * u.t.dx) {
                    EXPECT_EQ(dry[w], 0) << x.transpose();
                    ++wetSide;
                }
            }
            EXPECT_GT(bed, 10);
            EXPECT_GT(dryAbove, 10);
            EXPECT_EQ(wetSide > 0, depth > 0.02);
        }
    }
}

// Wall separation in the scheme: water at -300 Pa and at rest, without gravity; the mean
// vertical acceleration of the bed row (x = 0.03 .. 0.07 m) after one step.
// - 10 rows deep: the bed row's support is full (water above, the ghosts' image below), so
//   the uniform pressure pulls it nowhere, with the paper's walls and with separation alike:
//   water under tension with no air within its support is held by the wall.
// - 2 rows deep: air is within the support. The paper's walls pull the bed row down onto the
//   bed (their ghosts carry the water's -300 Pa); with separation the bed holds nothing under
//   tension and the water's own pull lifts the bed row off it.
TEST(WcsphScheme, WallSeparationReleasesWaterUnderTensionWhereAirIsNear) {
    auto bedRow = [](bool separation, double depth) {
        UniformTank u = uniformTank(-300, depth);
        solvers::SchemeParams p = tankParams(u.t.dx, u.t.fluid.c0, u.box);
        p.g = Vector2::Zero();
        p.diffusion = sph::DensityDiffusion::none;
        p.wallSeparation = separation;
        solvers::WcsphScheme scheme(p, u.ps);
        const double dt = scheme.stableDeltaT(0);
        scheme.step(dt);
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < u.ps.size(); ++i) {
            const Vector2 x = u.ps.position[i];
            if (u.ps.kind[i] == ParticleKind::fluid && x.x() > 0.03 && x.x() < 0.07 &&
                x.y() < u.t.dx) {
                sum += u.ps.velocity[i].y() / dt;
                ++n;
            }
        }
        return sum / n;
    };
    // The pull of 300 Pa over one spacing of water: 300 / (1000 * 0.005) = 60 m/s2 in scale.
    const double deepPaper = bedRow(false, 0.05), deepSeparation = bedRow(true, 0.05);
    const double thinPaper = bedRow(false, 0.01), thinSeparation = bedRow(true, 0.01);
    EXPECT_LT(std::abs(deepPaper), 0.5) << deepPaper << " m/s2";
    EXPECT_NEAR(deepSeparation, deepPaper, 1e-9 + 1e-6 * std::abs(deepPaper));
    EXPECT_LT(thinPaper, -5.0) << "the paper's walls pull the thin layer down: " << thinPaper;
    EXPECT_GT(thinSeparation, 5.0) << "separation lets it go: " << thinSeparation;
}

// The still tank with separation on stays at rest: its walls push as before (the bed's
// pressure is positive) and its dry side walls above the water take no part.
TEST(WcsphScheme, CoarseHydrostaticTankWithWallSeparationStaysAtRest) {
    generation::TankSpec t = coarseTank();
    t.wallHeight = 2 * t.depth;
    solvers::SchemeParams p = tankParams(t.dx, t.fluid.c0, generation::tankDomain(t));
    p.wallSeparation = true;
    expectTankStaysAtRest(t, p);
}
