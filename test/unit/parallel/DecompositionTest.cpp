/// \file DecompositionTest.cpp
/// \brief The slab decomposition without MPI: cuts at equal counts within the buffers'
/// limits and a halo apart, the processorN/decomposition file and its refusals, and
/// SlabExchange over a two-slab in-process communicator (two threads): migration, halo
/// copies, their refresh through a permutation, and dropping them.

#include "core/Error.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/SlabExchange.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <barrier>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <thread>

using namespace wcsph;
namespace fs = std::filesystem;

namespace {

const Scalar inf = std::numeric_limits<Scalar>::infinity();

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("wcsph-decomposition-" + name + "-" +
                                                    std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// Two processors in one process: each is a thread, the messages go through shared
/// buffers between two barriers.
class PairComm final : public parallel::Communicator {
public:
    struct Shared {
        std::barrier<> sync{2};
        std::vector<char> toLeft[2], toRight[2];
        double values[2][16] = {};
    };
    PairComm(Shared& s, int rank) : s_(s), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return 2; }
    void exchange(const std::vector<char>& toLeft, const std::vector<char>& toRight,
                  std::vector<char>& fromLeft, std::vector<char>& fromRight) override {
        s_.toLeft[rank_] = toLeft;
        s_.toRight[rank_] = toRight;
        s_.sync.arrive_and_wait();
        fromLeft = rank_ == 1 ? s_.toRight[0] : std::vector<char>{};
        fromRight = rank_ == 0 ? s_.toLeft[1] : std::vector<char>{};
        s_.sync.arrive_and_wait();
    }
    void maxAll(double* v, int n) override {
        reduce(v, n, [](double a, double b) { return std::max(a, b); });
    }
    void minAll(double* v, int n) override {
        reduce(v, n, [](double a, double b) { return std::min(a, b); });
    }
    void sumAll(double* v, int n) override {
        reduce(v, n, [](double a, double b) { return a + b; });
    }
    void barrier() override { s_.sync.arrive_and_wait(); }

private:
    template <class Op> void reduce(double* v, int n, Op op) {
        ASSERT_LE(n, 16);
        std::copy(v, v + n, s_.values[rank_]);
        s_.sync.arrive_and_wait();
        for (int k = 0; k < n; ++k) {
            v[k] = op(s_.values[0][k], s_.values[1][k]);
        }
        s_.sync.arrive_and_wait();
    }
    Shared& s_;
    int rank_;
};

ParticleSet lattice(Scalar x0, Scalar x1, Scalar dx, Label firstId) {
    ParticleSet ps;
    Label id = firstId;
    for (Scalar x = x0 + 0.5 * dx; x < x1; x += dx) {
        for (int j = 0; j < 3; ++j) {
            ps.add(Vector2(x, (j + 0.5) * dx), Vector2(0.1, 0), 1000, 0, 0.001,
                   ParticleKind::fluid, id++, Vector2::Zero());
        }
    }
    return ps;
}

} // namespace

TEST(Decomposition, CutsAtEqualCounts) {
    // 3/4 of the particles in [0, 1), the rest in [1, 4): equal counts, not equal widths.
    std::vector<Scalar> x;
    for (int i = 0; i < 300; ++i) {
        x.push_back(i / 300.0);
    }
    for (int i = 0; i < 100; ++i) {
        x.push_back(1 + 3 * i / 100.0);
    }
    const parallel::Decomposition d = parallel::cutAtEqualCounts(x, 4, -inf, inf, 0.01);
    ASSERT_EQ(d.cuts.size(), 3u);
    std::vector<int> counts(4, 0);
    for (const Scalar xi : x) {
        ++counts[static_cast<std::size_t>(d.owner(xi))];
    }
    for (const int c : counts) {
        EXPECT_EQ(c, 100);
    }
    EXPECT_LT(d.cuts[2], 1.0 + 1e-9); // three slabs within the dense first metre
    EXPECT_EQ(d.lo(0), -inf);
    EXPECT_EQ(d.hi(3), inf);
    EXPECT_EQ(d.owner(d.cuts[0]), 1) << "a particle on a cut belongs to the slab above";
}

TEST(Decomposition, CutsKeepTheBuffersAndTheHalo) {
    std::vector<Scalar> x(1000);
    std::iota(x.begin(), x.end(), 0.0);
    for (auto& v : x) {
        v /= 1000.0;
    }
    // Equal counts would cut at 0.5: the limits move it.
    parallel::Decomposition d = parallel::cutAtEqualCounts(x, 2, 0.6, 0.9, 0.1);
    EXPECT_DOUBLE_EQ(d.cuts[0], 0.6);
    d = parallel::cutAtEqualCounts(x, 2, 0.0, 0.3, 0.1);
    EXPECT_DOUBLE_EQ(d.cuts[0], 0.3);
    // Four slabs in [0.2, 0.5] a halo of 0.15 apart cannot fit (three cuts need 0.3 between
    // the first and the last, leaving slabs of 0.15 only if equal counts allow): refused.
    EXPECT_THROW(parallel::cutAtEqualCounts(x, 5, 0.2, 0.5, 0.15), Error);
    EXPECT_THROW(parallel::cutAtEqualCounts(x, 0, -inf, inf, 0.1), Error);
    d.cuts = {0.5, 0.52};
    d.processors = 3;
    EXPECT_THROW(parallel::checkCuts(d, -inf, inf, 0.1), Error);
    d.cuts = {0.1, 0.52};
    EXPECT_THROW(parallel::checkCuts(d, 0.2, inf, 0.1), Error);
    d.cuts = {0.3, 0.52};
    EXPECT_NO_THROW(parallel::checkCuts(d, 0.2, 0.6, 0.1));
}

TEST(Decomposition, FileRoundTripAndRefusals) {
    const fs::path dir = tempDir("file");
    parallel::Decomposition d;
    d.processors = 3;
    d.cuts = {0.123456789012345678, 0.8};
    d.time = "0.5";
    d.particles = 4242;
    parallel::writeDecomposition(dir, d, 1);
    const parallel::Decomposition r = parallel::readDecomposition(dir, 1);
    EXPECT_EQ(r.processors, 3);
    EXPECT_EQ(r.cuts, d.cuts) << "17 digits: the cuts round-trip exactly";
    EXPECT_EQ(r.time, "0.5");
    EXPECT_EQ(r.particles, 4242);
    EXPECT_EQ(r.signature(), d.signature());
    EXPECT_THROW(parallel::readDecomposition(dir, 2), InputError) << "the folder of another";
    {
        std::ifstream in(dir / "decomposition");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto at = text.find("cuts");
        std::string bad = text;
        bad.replace(at, text.find(';', at) - at, "cuts            (0.9 0.8)");
        std::ofstream(dir / "decomposition") << bad;
    }
    EXPECT_THROW(parallel::readDecomposition(dir, 1), InputError) << "decreasing cuts";
    fs::remove(dir / "decomposition");
    EXPECT_THROW(parallel::readDecomposition(dir, 1), InputError) << "missing file";
    fs::remove_all(dir);
}

// Two slabs cut at x = 0.5 in two threads: every particle ends on its owner, the halo holds
// exactly the neighbour's particles within the halo width, a refresh after a permutation
// lands each copy's state on the right slot, and dropping the halo leaves the owned ones.
TEST(SlabExchange, MigrationHaloAndRefreshBetweenTwoSlabs) {
    PairComm::Shared shared;
    const Scalar dx = 0.01, width = 0.1;
    auto run = [&](int rank) {
        PairComm comm(shared, rank);
        parallel::Decomposition d;
        d.processors = 2;
        d.cuts = {0.5};
        parallel::SlabExchange ex(comm, d, width);
        // Processor 0 starts with [0, 0.6): the particles of [0.5, 0.6) are not its own.
        ParticleSet ps = rank == 0 ? lattice(0.0, 0.6, dx, 0) : lattice(0.6, 1.0, dx, 100000);
        ex.beginStep(ps);
        const auto& halo = ex.halo();
        ASSERT_EQ(halo.size(), ps.size());
        std::size_t owned = 0, copies = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            const Scalar x = ps.position[i].x();
            if (halo[i]) {
                ++copies;
                EXPECT_TRUE(rank == 0 ? (x >= 0.5 && x < 0.5 + width) : (x < 0.5 && x >= 0.5 - width))
                    << "halo copy at x = " << x;
            } else {
                ++owned;
                EXPECT_TRUE(rank == 0 ? x < 0.5 : x >= 0.5) << "owned particle at x = " << x;
            }
        }
        EXPECT_EQ(owned, 150u); // 50 columns of 3 on each side
        EXPECT_EQ(copies, 30u); // 10 columns of 3 within the halo width
        EXPECT_EQ(ex.haloSize(), 30u);
        EXPECT_EQ(rank == 0 ? ex.migratedOut() : ex.migratedIn(), 30u);
        // Reverse the arrays (as a sort would permute them), then give every owned particle
        // a velocity that names it: the refresh must bring each copy its owner's.
        std::vector<std::uint32_t> order(ps.size());
        std::iota(order.rbegin(), order.rend(), 0u);
        ps.permute(order);
        ex.permuted(order);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (!ex.halo()[i]) {
                ps.velocity[i] = Vector2(1e-3 * static_cast<double>(ps.id[i]), 0);
                ps.position[i].y() += 1e-4;
            }
        }
        ex.refreshHalo(ps);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ex.halo()[i]) {
                EXPECT_EQ(ps.velocity[i].x(), 1e-3 * static_cast<double>(ps.id[i]))
                    << "copy of particle " << ps.id[i];
            }
        }
        ex.dropHalo(ps);
        EXPECT_EQ(ps.size(), 150u);
        EXPECT_TRUE(ex.halo().empty());
        double n = static_cast<double>(ps.size());
        ex.sumAll(&n, 1);
        EXPECT_EQ(n, 300.0);
    };
    std::thread t0(run, 0), t1(run, 1);
    t0.join();
    t1.join();
}
