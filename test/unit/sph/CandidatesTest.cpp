/// \file CandidatesTest.cpp
/// \brief The candidate loop against brute force (Cabana's checkFullNeighborList idea):
/// on a random set and on a lattice (points on cell edges and on the support circle), the
/// pairs within the support found by forEachCandidate are exactly the N^2 ones, for the
/// scalar loop and the 2- and 4-wide masked loops.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/neighbours/Candidates.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace wcsph;

namespace {

using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;

struct Set {
    std::vector<Vector2> x;
    CellList cells;
    PairArrays a;
};

Set sorted(std::vector<Vector2> x, double cell) {
    Set s;
    s.cells = CellList(Vector2(0, 0), Vector2(1, 0.5), cell, 4);
    s.cells.build(x);
    std::vector<Vector2> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        y[i] = x[s.cells.order()[i]];
    }
    s.x = y;
    s.cells.build(s.x);
    ParticleSet ps;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        ps.add(s.x[i], Vector2::Zero(), 1000, 0, 1, ParticleKind::fluid, static_cast<Label>(i));
    }
    s.a.pack(ps);
    return s;
}

Pairs bruteForce(const std::vector<Vector2>& x, double s2) {
    Pairs p;
    for (std::uint32_t i = 0; i < x.size(); ++i) {
        for (std::uint32_t j = 0; j < x.size(); ++j) {
            const double rx = x[i].x() - x[j].x(), ry = x[i].y() - x[j].y();
            const double r2 = rx * rx + ry * ry;
            if (i != j && r2 < s2) {
                p.insert({i, j});
            }
        }
    }
    return p;
}

template <class T> Pairs found(const Set& s, double s2, std::uint64_t& count) {
    Pairs p;
    count = 0;
    const sph::FlatPositions<double> pos{s.a.x.data(), s.a.y.data()};
    for (std::uint32_t i = 0; i < s.x.size(); ++i) {
        count += sph::forEachCandidate<T, true>(
            s.cells, s.x[i], s.x[i].x(), s.x[i].y(), pos, s2,
            [&](std::uint32_t j, T, T, T, auto in) {
                if constexpr (std::is_arithmetic_v<T>) {
                    p.insert({i, j});
                } else {
                    for (int l = 0; l < kernels::simd::lanes<T>; ++l) {
                        if (in[l]) {
                            p.insert({i, j + static_cast<std::uint32_t>(l)});
                        }
                    }
                }
            });
    }
    return p;
}

void checkAllPaths(const std::vector<Vector2>& x, double support) {
    const Set s = sorted(x, support * 1.1);
    const double s2 = support * support;
    const Pairs ref = bruteForce(s.x, s2);
    ASSERT_GT(ref.size(), x.size());
    std::uint64_t n1 = 0, n2 = 0, n4 = 0;
    EXPECT_EQ(found<double>(s, s2, n1), ref);
    EXPECT_EQ(found<kernels::simd::Vd<2>>(s, s2, n2), ref);
    EXPECT_EQ(found<kernels::simd::Vd<4>>(s, s2, n4), ref);
    EXPECT_EQ(n1, ref.size());
    EXPECT_EQ(n2, ref.size());
    EXPECT_EQ(n4, ref.size());
}

} // namespace

TEST(Candidates, RandomSetMatchesBruteForce) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.0, 0.5);
    std::vector<Vector2> x;
    for (int i = 0; i < 1500; ++i) {
        x.emplace_back(ux(rng), uy(rng));
    }
    checkAllPaths(x, 0.04);
}

TEST(Candidates, LatticeOnCellEdgesMatchesBruteForce) {
    // Spacing 0.01, support 4 spacings (on-support nodes at exactly 4 dx), cells 1.1 support.
    std::vector<Vector2> x;
    for (int i = 0; i < 100; ++i) {
        for (int j = 0; j < 40; ++j) {
            x.emplace_back(0.005 + 0.01 * i, 0.005 + 0.01 * j);
        }
    }
    checkAllPaths(x, 0.04);
}
