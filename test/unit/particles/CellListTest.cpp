/// \file CellListTest.cpp
/// \brief CellList (src/particles/CellList.hpp) against brute force: the pairs within the
/// support found through build() + ParticleSet::permute + forEachRowRange are exactly the
/// N^2 pairs, on random sets (uniform and clustered, with particles on cell edges and on the
/// box boundary, and just outside it) and on a lattice; order() is a stable permutation;
/// particles outside the box are counted and kept in a border cell.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace {

using wcsph::CellList;
using wcsph::ParticleKind;
using wcsph::ParticleSet;
using wcsph::Vector2;

using Pair = std::pair<std::uint32_t, std::uint32_t>; // original indices, first < second
using PairSet = std::set<Pair>;

Pair makePair(std::uint32_t a, std::uint32_t b) { return a < b ? Pair(a, b) : Pair(b, a); }

/// Every pair i < j with |x_i - x_j|^2 < support2, computed as the pair loops do.
PairSet bruteForcePairs(const std::vector<Vector2>& x, double support2) {
    PairSet pairs;
    for (std::uint32_t i = 0; i < x.size(); ++i) {
        for (std::uint32_t j = i + 1; j < x.size(); ++j) {
            if ((x[i] - x[j]).squaredNorm() < support2) {
                pairs.insert(Pair(i, j));
            }
        }
    }
    return pairs;
}

struct CellListResult {
    PairSet pairs;             // in original indices
    std::size_t directed = 0;  // (i, j) visits with i != j within the support
    std::size_t outside = 0;   // build()'s return value
};

/// The solver's path: build, permute the particle set by order(), then visit the three row
/// ranges of every particle. The id field carries the original index through the permutation.
CellListResult cellListPairs(const std::vector<Vector2>& x, const CellList& prototype,
                             double support2) {
    CellList cells = prototype;
    ParticleSet set;
    for (std::size_t i = 0; i < x.size(); ++i) {
        set.add(x[i], Vector2::Zero(), 1000, 0, 1, ParticleKind::fluid,
                static_cast<wcsph::Label>(i));
    }
    CellListResult result;
    result.outside = cells.build(set.position);
    set.permute(cells.order());
    for (std::uint32_t i = 0; i < set.size(); ++i) {
        const Vector2 xi = set.position[i];
        cells.forEachRowRange(xi, [&](std::uint32_t begin, std::uint32_t end) {
            EXPECT_LE(begin, end);
            EXPECT_LE(end, set.size());
            for (std::uint32_t j = begin; j < end; ++j) {
                if (j != i && (xi - set.position[j]).squaredNorm() < support2) {
                    ++result.directed;
                    result.pairs.insert(makePair(static_cast<std::uint32_t>(set.id[i]),
                                                 static_cast<std::uint32_t>(set.id[j])));
                }
            }
        });
    }
    return result;
}

/// Asserts the cell-list pairs equal the brute-force pairs, and reports a few differences.
void expectSamePairs(const std::vector<Vector2>& x, const CellList& cells, double support2) {
    const PairSet expected = bruteForcePairs(x, support2);
    const CellListResult found = cellListPairs(x, cells, support2);
    EXPECT_EQ(found.pairs.size(), expected.size());
    // Each pair is seen once from each side.
    EXPECT_EQ(found.directed, 2 * found.pairs.size());
    int reported = 0;
    for (const Pair& p : expected) {
        if (!found.pairs.count(p) && reported++ < 5) {
            ADD_FAILURE() << "missed pair " << p.first << " (" << x[p.first].transpose()
                          << ") - " << p.second << " (" << x[p.second].transpose()
                          << "), r = " << (x[p.first] - x[p.second]).norm();
        }
    }
    for (const Pair& p : found.pairs) {
        if (!expected.count(p) && reported++ < 10) {
            ADD_FAILURE() << "spurious pair " << p.first << " - " << p.second;
        }
    }
}

/// Box, cell size and support of the random tests: the box is not a whole number of cells.
struct Geometry {
    Vector2 lo{-0.2, 0.1};
    Vector2 hi{0.83, 0.57};
    double support = 0.05;
    double cellSize = 0.05;
};

/// Random positions: uniform in the box, or clustered round a few centres (many particles
/// per cell), plus particles exactly on cell edges, on the box boundary and in its corners.
std::vector<Vector2> randomPositions(const Geometry& g, unsigned seed, bool clustered,
                                     std::size_t n, double outsideMargin = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(g.lo.x() - outsideMargin, g.hi.x() + outsideMargin);
    std::uniform_real_distribution<double> uy(g.lo.y() - outsideMargin, g.hi.y() + outsideMargin);
    std::vector<Vector2> x;
    if (clustered) {
        std::vector<Vector2> centres;
        for (int c = 0; c < 5; ++c) {
            centres.emplace_back(ux(rng), uy(rng));
        }
        std::normal_distribution<double> spread(0.0, 0.4 * g.support);
        for (std::size_t k = 0; k < n; ++k) {
            const Vector2& c = centres[k % centres.size()];
            // Clamping onto the box piles some particles up exactly on its boundary.
            x.emplace_back(std::clamp(c.x() + spread(rng), g.lo.x() - outsideMargin,
                                      g.hi.x() + outsideMargin),
                           std::clamp(c.y() + spread(rng), g.lo.y() - outsideMargin,
                                      g.hi.y() + outsideMargin));
        }
    } else {
        for (std::size_t k = 0; k < n; ++k) {
            x.emplace_back(ux(rng), uy(rng));
        }
    }
    // Exactly on cell edges (lo + k * cellSize) in x, in y, and in both.
    const int nCx = static_cast<int>((g.hi.x() - g.lo.x()) / g.cellSize);
    const int nCy = static_cast<int>((g.hi.y() - g.lo.y()) / g.cellSize);
    std::uniform_int_distribution<int> kx(0, nCx);
    std::uniform_int_distribution<int> ky(0, nCy);
    for (int k = 0; k < 40; ++k) {
        const double ex = g.lo.x() + kx(rng) * g.cellSize;
        const double ey = g.lo.y() + ky(rng) * g.cellSize;
        x.emplace_back(ex, uy(rng));
        x.emplace_back(ux(rng), ey);
        x.emplace_back(ex, ey);
    }
    // On the box boundary and its corners.
    for (int k = 0; k < 10; ++k) {
        x.emplace_back(g.lo.x(), uy(rng));
        x.emplace_back(g.hi.x(), uy(rng));
        x.emplace_back(ux(rng), g.lo.y());
        x.emplace_back(ux(rng), g.hi.y());
    }
    x.emplace_back(g.lo);
    x.emplace_back(g.hi);
    x.emplace_back(g.lo.x(), g.hi.y());
    x.emplace_back(g.hi.x(), g.lo.y());
    return x;
}

class CellListRandom : public ::testing::TestWithParam<unsigned> {};

TEST_P(CellListRandom, UniformPairsEqualBruteForce) {
    const Geometry g;
    const auto x = randomPositions(g, GetParam(), false, 1500);
    expectSamePairs(x, CellList(g.lo, g.hi, g.cellSize), g.support * g.support);
}

TEST_P(CellListRandom, ClusteredPairsEqualBruteForce) {
    const Geometry g;
    const auto x = randomPositions(g, GetParam(), true, 1500);
    expectSamePairs(x, CellList(g.lo, g.hi, g.cellSize), g.support * g.support);
}

// Cells larger than the support (e.g. a support that shrank with h): still exact.
TEST_P(CellListRandom, CellsLargerThanSupport) {
    Geometry g;
    g.cellSize = 0.071;
    const auto x = randomPositions(g, GetParam(), true, 1000);
    expectSamePairs(x, CellList(g.lo, g.hi, g.cellSize), g.support * g.support);
}

// Particles up to one support outside the box land in border cells and still see their
// neighbours on both sides of the boundary.
TEST_P(CellListRandom, ParticlesJustOutsideTheBox) {
    const Geometry g;
    const auto x = randomPositions(g, GetParam(), false, 1500, g.support);
    std::size_t outside = 0;
    for (const Vector2& p : x) {
        outside += !(p.x() >= g.lo.x() && p.x() <= g.hi.x() && p.y() >= g.lo.y() &&
                     p.y() <= g.hi.y());
    }
    ASSERT_GT(outside, 0u);
    const CellList cells(g.lo, g.hi, g.cellSize);
    EXPECT_EQ(cellListPairs(x, cells, g.support * g.support).outside, outside);
    expectSamePairs(x, cells, g.support * g.support);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CellListRandom, ::testing::Values(1u, 2u, 3u, 17u, 2024u));

// The still-water lattice of the solver: dx, h = 4/3 dx, support = cell = 3h = 4 dx, with
// the lattice starting on the box corner, so whole rows and columns lie on cell edges and
// many pairs sit at exactly one support (the brute force and the cell list must agree on
// those too, as both compute r^2 the same way).
TEST(CellList, LatticePairsEqualBruteForce) {
    const double dx = 0.01;
    const double support = 3.0 * (4.0 / 3.0) * dx;
    const Vector2 lo(0.0, 0.0);
    std::vector<Vector2> x;
    for (int i = 0; i < 70; ++i) {
        for (int j = 0; j < 30; ++j) {
            x.emplace_back(lo.x() + i * dx, lo.y() + j * dx);
        }
    }
    const Vector2 hi(lo.x() + 69 * dx, lo.y() + 29 * dx);
    const CellList cells(lo, hi, support);
    expectSamePairs(x, cells, support * support);
    // Interior particles have 44 neighbours with r < 4 dx (KernelTest counts them), and the
    // four at exactly 4 dx fall on either side of the cut by round-off: none may be counted
    // by one method and not by the other, which expectSamePairs checks.
}

// Same lattice shifted by an offset that is not a multiple of dx.
TEST(CellList, ShiftedLatticePairsEqualBruteForce) {
    const double dx = 0.013;
    const double support = 4.0 * dx;
    const Vector2 lo(-0.31, 0.07);
    std::vector<Vector2> x;
    for (int i = 0; i < 50; ++i) {
        for (int j = 0; j < 20; ++j) {
            x.emplace_back(lo.x() + 0.37 * dx + i * dx, lo.y() + 0.61 * dx + j * dx);
        }
    }
    const CellList cells(lo, Vector2(lo.x() + 51 * dx, lo.y() + 21 * dx), support);
    expectSamePairs(x, cells, support * support);
}

/// Cell of each particle in sorted order.
std::vector<int> sortedCells(const CellList& cells, const std::vector<Vector2>& x) {
    std::vector<int> c;
    for (std::uint32_t o : cells.order()) {
        c.push_back(cells.cellOf(x[o]));
    }
    return c;
}

TEST(CellList, OrderIsAStablePermutationByCell) {
    const Geometry g;
    const auto x = randomPositions(g, 7u, true, 2000);
    CellList cells(g.lo, g.hi, g.cellSize);
    EXPECT_EQ(cells.build(x), 0u);
    const auto& order = cells.order();
    ASSERT_EQ(order.size(), x.size());

    std::vector<std::uint32_t> sorted(order.begin(), order.end());
    std::sort(sorted.begin(), sorted.end());
    for (std::uint32_t i = 0; i < sorted.size(); ++i) {
        ASSERT_EQ(sorted[i], i) << "order() is not a permutation";
    }

    const std::vector<int> c = sortedCells(cells, x);
    for (std::size_t s = 1; s < c.size(); ++s) {
        ASSERT_LE(c[s - 1], c[s]) << "not sorted by cell at " << s;
        if (c[s - 1] == c[s]) {
            ASSERT_LT(order[s - 1], order[s]) << "not stable within cell " << c[s];
        }
    }

    // cellStart delimits exactly the particles of each cell.
    const int nCells = cells.nx() * cells.ny();
    EXPECT_EQ(cells.cellStart(0), 0u);
    EXPECT_EQ(cells.cellStart(nCells), x.size());
    for (int cell = 0; cell < nCells; ++cell) {
        ASSERT_LE(cells.cellStart(cell), cells.cellStart(cell + 1));
        for (std::uint32_t s = cells.cellStart(cell); s < cells.cellStart(cell + 1); ++s) {
            ASSERT_EQ(c[s], cell);
        }
    }
}

TEST(CellList, GhostRingStaysEmpty) {
    const Geometry g;
    const auto x = randomPositions(g, 11u, false, 1000, 3.0 * g.support);
    CellList cells(g.lo, g.hi, g.cellSize);
    cells.build(x);
    const int nx = cells.nx();
    const int ny = cells.ny();
    auto count = [&](int ix, int iy) {
        const int c = iy * nx + ix;
        return cells.cellStart(c + 1) - cells.cellStart(c);
    };
    for (int ix = 0; ix < nx; ++ix) {
        EXPECT_EQ(count(ix, 0), 0u);
        EXPECT_EQ(count(ix, ny - 1), 0u);
    }
    for (int iy = 0; iy < ny; ++iy) {
        EXPECT_EQ(count(0, iy), 0u);
        EXPECT_EQ(count(nx - 1, iy), 0u);
    }
}

TEST(CellList, BoxDimensions) {
    // 1.03 / 0.05 = 20.6 -> 21 cells (x == hi included) + 2 ghost; 0.47 / 0.05 -> 10 + 2.
    const Geometry g;
    const CellList cells(g.lo, g.hi, g.cellSize);
    EXPECT_EQ(cells.nx(), 23);
    EXPECT_EQ(cells.ny(), 12);
    EXPECT_EQ(cells.cellOf(g.lo), 1 * cells.nx() + 1);
    EXPECT_EQ(cells.cellOf(g.hi), (cells.ny() - 2) * cells.nx() + cells.nx() - 2);
    EXPECT_DOUBLE_EQ(cells.cellSize(), 0.05);
    EXPECT_EQ(cells.lo(), g.lo);
    EXPECT_EQ(cells.hi(), g.hi);
}

TEST(CellList, OutsideParticlesAreCountedAndKeptInABorderCell) {
    const Geometry g;
    CellList cells(g.lo, g.hi, g.cellSize);
    const double c = g.cellSize;
    const Vector2 mid = 0.5 * (g.lo + g.hi);
    std::vector<Vector2> x = {
        mid,                                          // inside
        Vector2(g.lo.x() - 0.3 * c, mid.y()),         // left, within one cell
        Vector2(g.hi.x() + 0.5 * c, mid.y()),         // right
        Vector2(mid.x(), g.lo.y() - 2.0 * c),         // below, two cells out
        Vector2(mid.x(), g.hi.y() + 7.0 * c),         // above
        Vector2(g.hi.x() + 100.0, g.hi.y() + 100.0),  // far beyond the top right corner
        Vector2(g.lo.x() - 1000.0, g.lo.y() - 1e3),   // far beyond the bottom left corner
        g.hi,                                         // on the boundary: inside
    };
    EXPECT_EQ(cells.build(x), 6u);
    const int nx = cells.nx();
    const int ny = cells.ny();
    auto ixOf = [&](const Vector2& p) { return cells.cellOf(p) % nx; };
    auto iyOf = [&](const Vector2& p) { return cells.cellOf(p) / nx; };
    EXPECT_EQ(ixOf(x[1]), 1);
    EXPECT_EQ(iyOf(x[1]), iyOf(mid));
    EXPECT_EQ(ixOf(x[2]), nx - 2);
    EXPECT_EQ(iyOf(x[2]), iyOf(mid));
    EXPECT_EQ(iyOf(x[3]), 1);
    EXPECT_EQ(ixOf(x[3]), ixOf(mid));
    EXPECT_EQ(iyOf(x[4]), ny - 2);
    EXPECT_EQ(cells.cellOf(x[5]), (ny - 2) * nx + nx - 2);
    EXPECT_EQ(cells.cellOf(x[6]), 1 * nx + 1);

    // Each particle sits in the index range of its (border) cell after sorting.
    const auto& order = cells.order();
    ASSERT_EQ(order.size(), x.size());
    for (std::uint32_t s = 0; s < order.size(); ++s) {
        const int cell = cells.cellOf(x[order[s]]);
        EXPECT_GE(s, cells.cellStart(cell));
        EXPECT_LT(s, cells.cellStart(cell + 1));
    }

    // A particle inside, next to the left wall, finds the one just outside it.
    std::vector<Vector2> y = {Vector2(g.lo.x() + 0.2 * c, mid.y()), x[1]};
    CellList near(g.lo, g.hi, g.cellSize);
    EXPECT_EQ(near.build(y), 1u);
    bool found = false;
    near.forEachRowRange(y[near.order()[0]], [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
            found = found || near.order()[j] != near.order()[0];
        }
    });
    EXPECT_TRUE(found);
}

// A particle that diverged very far (more than INT_MAX cells) must still be counted and go
// to the border cell on its own side. cellOf converts (x - lo) / cellSize to int before
// clamping, which is undefined behaviour beyond INT_MAX (and for NaN); on x86-64 the result is
// INT_MIN, so a particle far to the right or top lands in the *low* border cell. Harmless for
// the pair loops (it is far from everything), but it is UB. Disabled until cellOf clamps in
// double before converting; run with --gtest_also_run_disabled_tests.
TEST(CellList, FarOutsideParticlesGoToTheirOwnSide) {
    const Geometry g;
    CellList cells(g.lo, g.hi, g.cellSize);
    const std::vector<Vector2> x = {Vector2(1e12, 0.3), Vector2(0.3, 1e12)};
    EXPECT_EQ(cells.build(x), 2u);
    EXPECT_EQ(cells.cellOf(x[0]) % cells.nx(), cells.nx() - 2);
    EXPECT_EQ(cells.cellOf(x[1]) / cells.nx(), cells.ny() - 2);
}

TEST(CellList, EmptySet) {
    const Geometry g;
    CellList cells(g.lo, g.hi, g.cellSize);
    EXPECT_EQ(cells.build({}), 0u);
    EXPECT_TRUE(cells.order().empty());
    EXPECT_EQ(cells.cellStart(cells.nx() * cells.ny()), 0u);
}

TEST(CellList, RebuildAfterMotionReplacesTheOldBinning) {
    const Geometry g;
    CellList cells(g.lo, g.hi, g.cellSize);
    std::vector<Vector2> x = randomPositions(g, 5u, false, 300);
    cells.build(x);
    for (Vector2& p : x) {
        p = g.lo + (g.hi - p); // point reflection: every particle changes cell
    }
    // A second build with fewer particles must not keep counts from the first.
    x.resize(200);
    expectSamePairs(x, cells, g.support * g.support);
}

TEST(CellList, RejectsAnEmptyBoxOrBadCellSize) {
    EXPECT_THROW(CellList(Vector2(0, 0), Vector2(1, 1), 0.0), wcsph::Error);
    EXPECT_THROW(CellList(Vector2(0, 0), Vector2(1, 1), -0.1), wcsph::Error);
    EXPECT_THROW(CellList(Vector2(0, 0), Vector2(0, 1), 0.1), wcsph::Error);
    EXPECT_THROW(CellList(Vector2(0, 1), Vector2(1, 0), 0.1), wcsph::Error);
    EXPECT_THROW(CellList(Vector2(0, 0), Vector2(1, 1), std::nan("")), wcsph::Error);
    // 1e6 x 1e6 cells: refused instead of allocating terabytes.
    EXPECT_THROW(CellList(Vector2(0, 0), Vector2(1e3, 1e3), 1e-3), wcsph::Error);
}

} // namespace
