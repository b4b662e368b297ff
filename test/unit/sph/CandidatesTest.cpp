/// \file CandidatesTest.cpp
/// \brief The candidate loop against brute force (Cabana's checkFullNeighborList idea):
/// on a random set and on a lattice (points on cell edges and on the support circle), the
/// pairs within the support found by forEachCandidate are exactly the N^2 ones, for the
/// scalar loop and the 2- and 4-wide masked loops, and for the packed float loop
/// (CompactedCandidates.hpp) on CPUs with AVX2, including a point with more neighbours
/// than its buffers hold.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/neighbours/CompactedCandidates.hpp"
#include "sph/neighbours/SimdDispatch.hpp"
#include "sph/physics/FluidPair.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace wcsph;

// The vector types never cross a call here (the packed loop's pair is inlined).
#pragma GCC diagnostic ignored "-Wpsabi"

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

#if WCSPH_COMPACTED_LOOPS
/// The packed float loop: each packed entry carries j (as a float field, exact below 2^24),
/// its relative position and r^2, which must be those of the candidate it came from.
struct PackedFound {
    Pairs pairs;
    std::uint64_t count = 0;
    int passes = 0;         ///< pair passes (more than one per point past the capacity)
    double worstRel = 0;    ///< largest |packed rx - (float)(xi - xj)|, same for ry
};

__attribute__((target("arch=x86-64-v3"), noinline)) PackedFound packedFound(const Set& s,
                                                                            float s2) {
    using V = kernels::simd::Vf<8>;
    PackedFound out;
    std::vector<float> index(s.x.size() + PairArrays::padding, 0.0f);
    for (std::size_t j = 0; j < s.x.size(); ++j) {
        index[j] = static_cast<float>(j);
    }
    const float* const fields[1] = {index.data()};
    const sph::FlatPositions<double> pos{s.a.x.data(), s.a.y.data()};
    sph::CompactedNeighbours<1> buf;
    for (std::uint32_t i = 0; i < s.x.size(); ++i) {
        const double xi = s.x[i].x(), yi = s.x[i].y();
        out.count += sph::forEachNeighbourCompacted<1, true>(
            s.cells, s.x[i], xi, yi, pos, s2, fields, buf,
            // Inlined into this AVX2 function: a call would pass the vectors across two ABIs.
            [&](V rx, V ry, V r2, const V (&f)[1], auto in) __attribute__((always_inline)) {
                ++out.passes;
                for (int l = 0; l < 8; ++l) {
                    if (!in[l]) {
                        EXPECT_EQ(f[0][l], 0.0f) << "lanes past the packed entries hold 0";
                        continue;
                    }
                    const auto j = static_cast<std::uint32_t>(f[0][l]);
                    out.pairs.insert({i, j});
                    const float ex = static_cast<float>(xi - s.x[j].x());
                    const float ey = static_cast<float>(yi - s.x[j].y());
                    out.worstRel = std::max({out.worstRel, std::abs(double(rx[l] - ex)),
                                             std::abs(double(ry[l] - ey))});
                    EXPECT_EQ(r2[l], rx[l] * rx[l] + ry[l] * ry[l]);
                }
            });
    }
    return out;
}
#endif

void checkPacked(const std::vector<Vector2>& x, double support, double cell) {
#if WCSPH_COMPACTED_LOOPS
    if (sph::simdWidth() != 4) {
        GTEST_SKIP() << "no AVX2: the packed float loop does not run here";
    }
    const Set s = sorted(x, cell);
    // The float cut of the solver's loops, and the brute force at that cut (in double, of
    // the float r^2: the pairs right at the cut are the ones float and double may differ on).
    const float s2 = sph::floatCut(support * support);
    Pairs ref;
    for (std::uint32_t i = 0; i < s.x.size(); ++i) {
        for (std::uint32_t j = 0; j < s.x.size(); ++j) {
            const float rx = static_cast<float>(s.x[i].x() - s.x[j].x());
            const float ry = static_cast<float>(s.x[i].y() - s.x[j].y());
            const float r2 = rx * rx + ry * ry;
            if (i != j && r2 < s2) {
                ref.insert({i, j});
            }
        }
    }
    const PackedFound p = packedFound(s, s2);
    EXPECT_EQ(p.pairs, ref);
    EXPECT_EQ(p.count, ref.size());
    EXPECT_EQ(p.worstRel, 0.0) << "relative positions: the double difference, rounded once";
    EXPECT_GT(p.passes, 0);
#else
    (void)x;
    (void)support;
    (void)cell;
    GTEST_SKIP() << "no packed float loop on this platform";
#endif
}

} // namespace

TEST(Candidates, PackedFloatLoopMatchesBruteForce) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.0, 0.5);
    std::vector<Vector2> x;
    for (int i = 0; i < 1500; ++i) {
        x.emplace_back(ux(rng), uy(rng));
    }
    checkPacked(x, 0.04, 0.044);
}

TEST(Candidates, PackedFloatLoopOnTheLattice) {
    std::vector<Vector2> x;
    for (int i = 0; i < 100; ++i) {
        for (int j = 0; j < 40; ++j) {
            x.emplace_back(0.005 + 0.01 * i, 0.005 + 0.01 * j);
        }
    }
    checkPacked(x, 0.04, 0.044);
}

// 900 points within one support radius: every point has more neighbours (899) than the
// packing buffers hold (256), so the pair pass runs several times per point.
TEST(Candidates, PackedFloatLoopPastItsCapacity) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 0.02);
    std::vector<Vector2> x;
    for (int i = 0; i < 900; ++i) {
        x.emplace_back(0.3 + u(rng), 0.2 + u(rng));
    }
    checkPacked(x, 0.04, 0.044);
}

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
