/// \file ParticleSetTest.cpp
/// \brief ParticleSet (src/particles/ParticleSet.hpp): add, permute, removeIf, count, nextId
/// and the consistency check that I/O relies on.

#include "particles/ParticleSet.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using wcsph::Label;
using wcsph::ParticleKind;
using wcsph::ParticleSet;
using wcsph::Vector2;

/// Particle k carries values derived from k in every field, so any field left behind by a
/// reordering shows up as a mismatch against its position.
ParticleSet numberedSet(int n) {
    ParticleSet s;
    for (int k = 0; k < n; ++k) {
        const auto kind = static_cast<ParticleKind>(k % 4);
        s.add(Vector2(k, -k), Vector2(10.0 * k, 1.0), 1000.0 + k, 2.0 * k, 0.1 * k, kind,
              100 + k, Vector2(0.5 * k, 7.0));
    }
    return s;
}

/// Every field of particle i holds the values numberedSet gave particle k.
void expectParticle(const ParticleSet& s, std::size_t i, int k) {
    SCOPED_TRACE("index " + std::to_string(i) + " should hold particle " + std::to_string(k));
    EXPECT_EQ(s.position[i], Vector2(k, -k));
    EXPECT_EQ(s.velocity[i], Vector2(10.0 * k, 1.0));
    EXPECT_EQ(s.rho[i], 1000.0 + k);
    EXPECT_EQ(s.p[i], 2.0 * k);
    EXPECT_EQ(s.mass[i], 0.1 * k);
    EXPECT_EQ(s.kind[i], static_cast<ParticleKind>(k % 4));
    EXPECT_EQ(s.id[i], 100 + k);
    EXPECT_EQ(s.mirror[i], Vector2(0.5 * k, 7.0));
}

TEST(ParticleSet, AddAppendsToEveryFieldAndReturnsTheIndex) {
    ParticleSet s;
    EXPECT_TRUE(s.empty());
    EXPECT_EQ(s.add(Vector2(1, 2), Vector2(3, 4), 998, 5, 0.01, ParticleKind::wall, 7,
                    Vector2(1, -2)),
              0u);
    EXPECT_EQ(s.add(Vector2(0, 0), Vector2(0, 0), 1000, 0, 0.01, ParticleKind::fluid, 8), 1u);
    EXPECT_EQ(s.size(), 2u);
    EXPECT_FALSE(s.empty());
    EXPECT_EQ(s.position[0], Vector2(1, 2));
    EXPECT_EQ(s.velocity[0], Vector2(3, 4));
    EXPECT_EQ(s.rho[0], 998);
    EXPECT_EQ(s.p[0], 5);
    EXPECT_EQ(s.mass[0], 0.01);
    EXPECT_EQ(s.kind[0], ParticleKind::wall);
    EXPECT_EQ(s.id[0], 7);
    EXPECT_EQ(s.mirror[0], Vector2(1, -2));
    // The mirror defaults to (0, 0) for particles that are not walls.
    EXPECT_EQ(s.mirror[1], Vector2(0, 0));
    EXPECT_NO_THROW(s.checkConsistent("test"));
}

TEST(ParticleSet, ResizeAndClearKeepFieldsInStep) {
    ParticleSet s = numberedSet(5);
    s.resize(8);
    EXPECT_EQ(s.size(), 8u);
    EXPECT_NO_THROW(s.checkConsistent("test"));
    expectParticle(s, 4, 4);
    EXPECT_EQ(s.kind[7], ParticleKind::fluid);
    EXPECT_EQ(s.id[7], 0);
    s.clear();
    EXPECT_TRUE(s.empty());
    EXPECT_NO_THROW(s.checkConsistent("test"));
}

TEST(ParticleSet, PermuteMovesEveryField) {
    ParticleSet s = numberedSet(6);
    // New index i holds old index order[i].
    const std::vector<std::uint32_t> order = {3, 0, 5, 1, 4, 2};
    s.permute(order);
    ASSERT_EQ(s.size(), 6u);
    for (std::size_t i = 0; i < order.size(); ++i) {
        expectParticle(s, i, static_cast<int>(order[i]));
    }
    // Permuting twice composes; the scratch reuse must not leak old contents.
    s.permute(order);
    for (std::size_t i = 0; i < order.size(); ++i) {
        expectParticle(s, i, static_cast<int>(order[order[i]]));
    }
}

TEST(ParticleSet, PermuteByIdentityChangesNothing) {
    ParticleSet s = numberedSet(4);
    s.permute({0, 1, 2, 3});
    for (int k = 0; k < 4; ++k) {
        expectParticle(s, static_cast<std::size_t>(k), k);
    }
}

TEST(ParticleSet, RemoveIfKeepsTheOthersInOrder) {
    ParticleSet s = numberedSet(7);
    s.removeIf({1, 0, 0, 1, 0, 1, 0});
    ASSERT_EQ(s.size(), 4u);
    EXPECT_NO_THROW(s.checkConsistent("test"));
    const int kept[] = {1, 2, 4, 6};
    for (std::size_t i = 0; i < 4; ++i) {
        expectParticle(s, i, kept[i]);
    }
}

TEST(ParticleSet, RemoveIfNoneOrAll) {
    ParticleSet s = numberedSet(3);
    s.removeIf({0, 0, 0});
    EXPECT_EQ(s.size(), 3u);
    expectParticle(s, 2, 2);
    s.removeIf({1, 1, 1});
    EXPECT_TRUE(s.empty());
    EXPECT_NO_THROW(s.checkConsistent("test"));
}

TEST(ParticleSet, CountByKind) {
    const ParticleSet s = numberedSet(10); // kinds cycle fluid, wall, inlet, outlet
    EXPECT_EQ(s.count(ParticleKind::fluid), 3u);
    EXPECT_EQ(s.count(ParticleKind::wall), 3u);
    EXPECT_EQ(s.count(ParticleKind::inlet), 2u);
    EXPECT_EQ(s.count(ParticleKind::outlet), 2u);
}

TEST(ParticleSet, KindNames) {
    EXPECT_STREQ(wcsph::kindName(ParticleKind::fluid), "fluid");
    EXPECT_STREQ(wcsph::kindName(ParticleKind::wall), "wall");
    EXPECT_STREQ(wcsph::kindName(ParticleKind::inlet), "inlet");
    EXPECT_STREQ(wcsph::kindName(ParticleKind::outlet), "outlet");
}

TEST(ParticleSet, NextIdIsLargestPlusOne) {
    ParticleSet s;
    EXPECT_EQ(s.nextId(), 0);
    s.add(Vector2(0, 0), Vector2(0, 0), 1000, 0, 1, ParticleKind::fluid, 5);
    s.add(Vector2(0, 0), Vector2(0, 0), 1000, 0, 1, ParticleKind::fluid, 41);
    s.add(Vector2(0, 0), Vector2(0, 0), 1000, 0, 1, ParticleKind::fluid, 2);
    EXPECT_EQ(s.nextId(), 42);
    // After removing the largest id, the next id may reuse it: nextId() looks at the set
    // only, so a buffer that must never reuse ids keeps its own counter.
    s.removeIf({0, 1, 0});
    EXPECT_EQ(s.nextId(), 6);
    // Ids beyond 32 bits (labelField is int64).
    const Label big = Label(1) << 40;
    s.add(Vector2(0, 0), Vector2(0, 0), 1000, 0, 1, ParticleKind::fluid, big);
    EXPECT_EQ(s.nextId(), big + 1);
}

TEST(ParticleSet, BytesCoverAllFields) {
    ParticleSet s;
    s.reserve(100);
    // position, U, mirror (16 B each) + rho, p, mass (8 B) + kind (1 B) + id (8 B) = 81 B.
    EXPECT_GE(s.bytes(), 100u * 81u);
    EXPECT_LT(s.bytes(), 200u * 81u);
    EXPECT_EQ(s.size(), 0u);
}

/// checkConsistent names the place and the field whose length differs.
void expectInconsistent(ParticleSet s, const std::string& field) {
    try {
        s.checkConsistent("0/particles");
        ADD_FAILURE() << "no error for a short '" << field << "'";
    } catch (const wcsph::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("0/particles"), std::string::npos) << what;
        EXPECT_NE(what.find("'" + field + "'"), std::string::npos) << what;
        EXPECT_NE(what.find("2 values"), std::string::npos) << what;
        EXPECT_NE(what.find("has 3"), std::string::npos) << what;
    }
}

TEST(ParticleSet, CheckConsistentNamesTheField) {
    const ParticleSet s = numberedSet(3);
    {
        ParticleSet t = s;
        t.velocity.pop_back();
        expectInconsistent(t, "U");
    }
    {
        ParticleSet t = s;
        t.rho.pop_back();
        expectInconsistent(t, "rho");
    }
    {
        ParticleSet t = s;
        t.p.pop_back();
        expectInconsistent(t, "p");
    }
    {
        ParticleSet t = s;
        t.mass.pop_back();
        expectInconsistent(t, "mass");
    }
    {
        ParticleSet t = s;
        t.kind.pop_back();
        expectInconsistent(t, "kind");
    }
    {
        ParticleSet t = s;
        t.id.pop_back();
        expectInconsistent(t, "id");
    }
    {
        ParticleSet t = s;
        t.mirror.pop_back();
        expectInconsistent(t, "mirror");
    }
}

} // namespace

// PairArrays::packPositions (the shifting pass's pack): positions and volumes as a full pack
// gives them, the other fields left as the last pack left them; a particle count that
// differs from the last pack's packs everything.
TEST(PairArrays, PackPositionsRefreshesPositionsAndVolumesOnly) {
    using wcsph::PairArrays;
    for (const bool single : {false, true}) {
        SCOPED_TRACE(single ? "single" : "double");
        ParticleSet s = numberedSet(13);
        PairArrays a;
        a.single = single;
        a.rhoRef = 1000;
        a.pack(s);
        const PairArrays before = a;
        for (std::size_t i = 0; i < s.size(); ++i) {
            s.position[i] += Vector2(0.25, -0.5);
            s.rho[i] += 3.0;
            s.velocity[i] = Vector2(-1.0, 2.0);
            s.p[i] = 123.0;
        }
        a.packPositions(s);
        PairArrays full;
        full.single = single;
        full.rhoRef = 1000;
        full.pack(s);
        ASSERT_EQ(a.size(), s.size());
        for (std::size_t i = 0; i < s.size(); ++i) {
            EXPECT_EQ(a.x[i], full.x[i]);
            EXPECT_EQ(a.y[i], full.y[i]);
            EXPECT_EQ(a.vol[i], full.vol[i]);
            EXPECT_EQ(a.ux[i], before.ux[i]); // not refreshed
            EXPECT_EQ(a.p[i], before.p[i]);
            EXPECT_NE(a.p[i], full.p[i]);
            if (single) {
                EXPECT_EQ(a.fvol[i], full.fvol[i]);
                EXPECT_EQ(a.fp[i], before.fp[i]);
            }
        }
        s.add(Vector2(50, 1), Vector2(0, 0), 1000, 0, 0.1, ParticleKind::fluid, 999,
              Vector2(0, 0));
        a.packPositions(s);
        ASSERT_EQ(a.size(), s.size());
        EXPECT_EQ(a.p[s.size() - 1], 0.0);
        EXPECT_EQ(a.p[0], 123.0); // a full pack
    }
}
