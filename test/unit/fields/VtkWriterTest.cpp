#include "io/fields/VtkWriter.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace wcsph;
using namespace wcsph::io;

namespace {

std::string slurp(const fs::path& f) {
    std::ifstream is(f, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

struct Array {
    std::string type;
    int components = 0;
    std::uint64_t offset = 0;
};

/// The DataArray elements of a .vtp (by Name, "Points" for the points) and the appended
/// block that starts after '_'.
struct Vtp {
    std::map<std::string, Array> arrays;
    std::string appended;
    std::string xml;
    long points = -1;
    long verts = -1;

    template <class T>
    std::vector<T> read(const std::string& name) const {
        const Array& a = arrays.at(name);
        std::uint64_t bytes = 0;
        EXPECT_LE(a.offset + 8, appended.size()) << name;
        std::memcpy(&bytes, appended.data() + a.offset, 8);
        EXPECT_EQ(bytes % sizeof(T), 0u) << name;
        EXPECT_LE(a.offset + 8 + bytes, appended.size()) << name;
        std::vector<T> v(bytes / sizeof(T));
        if (bytes > 0) { // an empty array has no data(): memcpy(nullptr, ...) is UB (UBSan)
            std::memcpy(v.data(), appended.data() + a.offset + 8, bytes);
        }
        return v;
    }
};

Vtp parseVtp(const fs::path& file) {
    const std::string s = slurp(file);
    Vtp v;
    const auto app = s.find("<AppendedData encoding=\"raw\">");
    EXPECT_NE(app, std::string::npos);
    const auto underscore = s.find('_', app);
    v.xml = s.substr(0, app);
    // The appended block ends with the closing tags after the last array.
    const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
    EXPECT_EQ(s.substr(s.size() - tail.size()), tail);
    v.appended = s.substr(underscore + 1, s.size() - tail.size() - underscore - 1);

    const std::regex arrayRe(
        "<DataArray type=\"(\\w+)\" Name=\"(\\w+)\" NumberOfComponents=\"(\\d+)\" "
        "format=\"appended\" offset=\"(\\d+)\"/>");
    for (auto it = std::sregex_iterator(v.xml.begin(), v.xml.end(), arrayRe);
         it != std::sregex_iterator(); ++it) {
        Array a{(*it)[1], std::stoi((*it)[3]), std::stoull((*it)[4])};
        v.arrays[(*it)[2]] = a;
    }
    std::smatch m;
    if (std::regex_search(v.xml, m, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfVerts=\"(\\d+)\""))) {
        v.points = std::stol(m[1]);
        v.verts = std::stol(m[2]);
    }
    return v;
}

class Vtk : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("wcsph-vtk-" + std::to_string(getpid()) + "-" +
                testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

ParticleSet smallSet(std::size_t n) {
    ParticleSet ps;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = 0.01 * static_cast<double>(i);
        ps.add(Vector2(x, 2 * x + 0.5), Vector2(-x, x * x), 1000 + x, 9.81 * x, 1e-4 * (1 + x),
               static_cast<ParticleKind>(i % 4), static_cast<Label>(1000 + 3 * i));
    }
    return ps;
}

} // namespace

TEST_F(Vtk, VtpOffsetsAndDataReadBack) {
    const ParticleSet ps = smallSet(37);
    writeVtp(dir_ / "a.vtp", ps, 0.25);
    const Vtp v = parseVtp(dir_ / "a.vtp");
    EXPECT_EQ(v.points, 37);
    EXPECT_EQ(v.verts, 37);
    EXPECT_NE(v.xml.find("header_type=\"UInt64\""), std::string::npos);
    EXPECT_NE(v.xml.find("byte_order=\"LittleEndian\""), std::string::npos);
    EXPECT_NE(v.xml.find("Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">0.25<"),
              std::string::npos);
    for (const char* name : {"U", "rho", "p", "mass", "kind", "id", "Points", "connectivity",
                             "offsets"}) {
        ASSERT_TRUE(v.arrays.count(name)) << name;
    }

    // Offsets are consecutive: each block is an 8-byte size plus its data, no gaps.
    std::vector<Array> byOffset;
    for (const auto& [name, a] : v.arrays) {
        byOffset.push_back(a);
    }
    std::sort(byOffset.begin(), byOffset.end(),
              [](const Array& a, const Array& b) { return a.offset < b.offset; });
    std::uint64_t expected = 0;
    for (const Array& a : byOffset) {
        EXPECT_EQ(a.offset, expected);
        std::uint64_t bytes = 0;
        std::memcpy(&bytes, v.appended.data() + a.offset, 8);
        expected += 8 + bytes;
    }
    EXPECT_EQ(expected, v.appended.size());

    EXPECT_EQ(v.arrays.at("U").type, "Float64");
    EXPECT_EQ(v.arrays.at("U").components, 3);
    EXPECT_EQ(v.arrays.at("Points").components, 3);
    EXPECT_EQ(v.arrays.at("kind").type, "Int32");
    EXPECT_EQ(v.arrays.at("id").type, "Int64");

    const auto points = v.read<double>("Points");
    const auto u = v.read<double>("U");
    const auto rho = v.read<double>("rho");
    const auto p = v.read<double>("p");
    const auto mass = v.read<double>("mass");
    const auto kind = v.read<std::int32_t>("kind");
    const auto id = v.read<std::int64_t>("id");
    const auto conn = v.read<std::int64_t>("connectivity");
    const auto offs = v.read<std::int64_t>("offsets");
    ASSERT_EQ(points.size(), 3 * ps.size());
    ASSERT_EQ(u.size(), 3 * ps.size());
    ASSERT_EQ(id.size(), ps.size());
    ASSERT_EQ(conn.size(), ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        EXPECT_EQ(points[3 * i], ps.position[i].x());
        EXPECT_EQ(points[3 * i + 1], ps.position[i].y());
        EXPECT_EQ(points[3 * i + 2], 0.0);
        EXPECT_EQ(u[3 * i], ps.velocity[i].x());
        EXPECT_EQ(u[3 * i + 1], ps.velocity[i].y());
        EXPECT_EQ(rho[i], ps.rho[i]);
        EXPECT_EQ(p[i], ps.p[i]);
        EXPECT_EQ(mass[i], ps.mass[i]);
        EXPECT_EQ(kind[i], static_cast<int>(ps.kind[i]));
        EXPECT_EQ(id[i], ps.id[i]);
        EXPECT_EQ(conn[i], static_cast<std::int64_t>(i));
        EXPECT_EQ(offs[i], static_cast<std::int64_t>(i + 1));
    }
}

TEST_F(Vtk, EmptySetIsValid) {
    writeVtp(dir_ / "e.vtp", ParticleSet{}, 0);
    const Vtp v = parseVtp(dir_ / "e.vtp");
    EXPECT_EQ(v.points, 0);
    EXPECT_TRUE(v.read<double>("Points").empty());
}

TEST_F(Vtk, PvdIsRewrittenAndExtendedAfterRestart) {
    const fs::path pvd = dir_ / "VTK" / "particles.pvd";
    {
        PvdCollection c(pvd);
        c.add(0, vtpFileName(0));
        c.add(0.05, vtpFileName(13));
        c.write();
    }
    const std::string first = slurp(pvd);
    EXPECT_NE(first.find("<VTKFile type=\"Collection\""), std::string::npos);
    EXPECT_NE(first.find("<DataSet timestep=\"0.05\" group=\"\" part=\"0\" "
                         "file=\"particles_000013.vtp\"/>"),
              std::string::npos)
        << first;
    {
        // A restart re-reads the collection, rewrites one time and adds another.
        PvdCollection c(pvd);
        ASSERT_EQ(c.dataSets().size(), 2u);
        c.add(0.05, vtpFileName(13));
        c.add(0.1, vtpFileName(27));
        c.write();
    }
    PvdCollection c(pvd);
    ASSERT_EQ(c.dataSets().size(), 3u);
    EXPECT_EQ(c.dataSets()[0].time, 0);
    EXPECT_EQ(c.dataSets()[1].time, 0.05); // exact through the text
    EXPECT_EQ(c.dataSets()[2].file, "particles_000027.vtp");
    const std::string text = slurp(pvd);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 8) << text;
    EXPECT_EQ(text.find("<?xml", 1), std::string::npos); // one document, never appended
}

TEST_F(Vtk, PvdSortsByTime) {
    PvdCollection c(dir_ / "x.pvd");
    c.add(0.2, "b.vtp");
    c.add(0.1, "a.vtp");
    c.add(0.3, "c.vtp");
    ASSERT_EQ(c.dataSets().size(), 3u);
    EXPECT_EQ(c.dataSets()[0].file, "a.vtp");
    EXPECT_EQ(c.dataSets()[2].file, "c.vtp");
}

TEST_F(Vtk, BadPvdIsAnInputError) {
    std::ofstream(dir_ / "bad.pvd") << "<VTKFile type=\"Collection\"><Collection>\n"
                                       "<DataSet timestep=\"abc\" file=\"x.vtp\"/>\n";
    try {
        PvdCollection c(dir_ / "bad.pvd");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.pvd:2: timestep: expected a number"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(Vtk, WriteVtkTimeLayout) {
    const ParticleSet ps = smallSet(5);
    const fs::path vtp = writeVtkTime(dir_, ps, 0.5, 42);
    EXPECT_EQ(vtp, dir_ / "VTK" / "particles_000042.vtp");
    EXPECT_TRUE(fs::exists(vtp));
    PvdCollection c(dir_ / "VTK" / "particles.pvd");
    ASSERT_EQ(c.dataSets().size(), 1u);
    EXPECT_EQ(c.dataSets()[0].file, "particles_000042.vtp");
    // No temporaries left behind.
    for (const auto& e : fs::directory_iterator(dir_ / "VTK")) {
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    }
}
