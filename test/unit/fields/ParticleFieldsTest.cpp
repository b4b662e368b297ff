#include "io/fields/ParticleFields.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace wcsph;
using namespace wcsph::io;

namespace {

class FieldFiles : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("wcsph-fields-" + std::to_string(getpid()) + "-" +
                testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static std::string slurp(const fs::path& f) {
        std::ifstream is(f, std::ios::binary);
        std::ostringstream ss;
        ss << is.rdbuf();
        return ss.str();
    }
    static void spit(const fs::path& f, const std::string& s) {
        std::ofstream os(f, std::ios::binary | std::ios::trunc);
        os << s;
    }

    /// The InputError message of 'fn', or "" when it does not throw one.
    template <class F>
    static std::string errorOf(F fn) {
        try {
            fn();
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }

    static ParticleSet randomSet(std::size_t n, unsigned seed = 1) {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        ParticleSet ps;
        for (std::size_t i = 0; i < n; ++i) {
            ps.add(Vector2(u(rng), u(rng)) * 3.7, Vector2(u(rng), u(rng)), 1000 + u(rng),
                   1e4 * u(rng), 1e-4 * (1.5 + u(rng)), static_cast<ParticleKind>(i % 4),
                   static_cast<Label>(10 * i + 7), Vector2(u(rng), 1e-300 * u(rng)));
        }
        return ps;
    }

    fs::path dir_;
};

FieldWriteOptions ascii(int precision = 6) {
    FieldWriteOptions o;
    o.format = WriteFormat::ascii;
    o.precision = precision;
    o.location = "0.1/particles";
    return o;
}

FieldWriteOptions binary() {
    FieldWriteOptions o;
    o.format = WriteFormat::binary;
    o.location = "0.1/particles";
    return o;
}

std::string asciiScalarFile(const std::string& cls, const std::string& body) {
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class " + cls +
           ";\n    object rho;\n}\n" + body;
}

} // namespace

TEST_F(FieldFiles, AsciiLayoutIsOpenFoamLike) {
    writeScalarField(dir_ / "rho", {1000, 1000.5, 1e-7}, ascii());
    writeVectorField(dir_ / "U", {Vector2(1, 2), Vector2(-0.5, 0)}, ascii());
    writeLabelField(dir_ / "id", {3, 1234567890123LL}, ascii());
    const std::string rho = slurp(dir_ / "rho");
    EXPECT_NE(rho.find("FoamFile\n{\n"), std::string::npos);
    EXPECT_NE(rho.find("    format      ascii;\n"), std::string::npos);
    EXPECT_NE(rho.find("    class       scalarField;\n"), std::string::npos);
    EXPECT_NE(rho.find("    location    \"0.1/particles\";\n"), std::string::npos);
    EXPECT_NE(rho.find("    object      rho;\n"), std::string::npos);
    EXPECT_EQ(rho.find("arch"), std::string::npos);
    EXPECT_NE(rho.find("\n3\n(\n1000\n1000.5\n1e-07\n)\n"), std::string::npos) << rho;
    const std::string u = slurp(dir_ / "U");
    EXPECT_NE(u.find("class       vectorField;"), std::string::npos);
    EXPECT_NE(u.find("\n2\n(\n(1 2 0)\n(-0.5 0 0)\n)\n"), std::string::npos) << u;
    const std::string id = slurp(dir_ / "id");
    EXPECT_NE(id.find("class       labelField;"), std::string::npos);
    EXPECT_NE(id.find("\n2\n(\n3\n1234567890123\n)\n"), std::string::npos) << id;
}

TEST_F(FieldFiles, BinaryHeaderHasArch) {
    writeScalarField(dir_ / "p", {1.0, 2.0}, binary());
    const std::string s = slurp(dir_ / "p");
    EXPECT_NE(s.find("    format      binary;\n"), std::string::npos);
    EXPECT_NE(s.find("    arch        \"LSB;label=64;scalar=64\";\n"), std::string::npos);
    const auto at = s.find("\n2\n(");
    ASSERT_NE(at, std::string::npos);
    double v[2];
    std::memcpy(v, s.data() + at + 4, sizeof(v));
    EXPECT_EQ(v[0], 1.0);
    EXPECT_EQ(v[1], 2.0);
    EXPECT_EQ(s[at + 4 + sizeof(v)], ')');
}

TEST_F(FieldFiles, BinaryRoundTripIsBitwise) {
    const ParticleSet ps = randomSet(1000);
    writeParticles(dir_ / "particles", ps, binary());
    const ParticleSet back = readParticles(dir_ / "particles");
    ASSERT_EQ(back.size(), ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        ASSERT_EQ(std::memcmp(&back.position[i], &ps.position[i], sizeof(Vector2)), 0) << i;
        ASSERT_EQ(std::memcmp(&back.velocity[i], &ps.velocity[i], sizeof(Vector2)), 0) << i;
        ASSERT_EQ(std::memcmp(&back.mirror[i], &ps.mirror[i], sizeof(Vector2)), 0) << i;
        ASSERT_EQ(std::memcmp(&back.rho[i], &ps.rho[i], sizeof(double)), 0) << i;
        ASSERT_EQ(std::memcmp(&back.p[i], &ps.p[i], sizeof(double)), 0) << i;
        ASSERT_EQ(std::memcmp(&back.mass[i], &ps.mass[i], sizeof(double)), 0) << i;
        ASSERT_EQ(back.kind[i], ps.kind[i]);
        ASSERT_EQ(back.id[i], ps.id[i]);
    }
}

TEST_F(FieldFiles, AsciiRoundTripToPrecision) {
    const ParticleSet ps = randomSet(200, 7);
    for (int precision : {6, 10, 17}) {
        writeParticles(dir_ / "particles", ps, ascii(precision));
        const ParticleSet back = readParticles(dir_ / "particles");
        ASSERT_EQ(back.size(), ps.size());
        const double tol = std::pow(10.0, 1 - precision);
        const auto close = [&](double a, double b) {
            return std::abs(a - b) <= tol * std::abs(b);
        };
        for (std::size_t i = 0; i < ps.size(); ++i) {
            ASSERT_TRUE(close(back.position[i].x(), ps.position[i].x())) << precision;
            ASSERT_TRUE(close(back.velocity[i].y(), ps.velocity[i].y())) << precision;
            ASSERT_TRUE(close(back.rho[i], ps.rho[i])) << precision;
            ASSERT_TRUE(close(back.p[i], ps.p[i])) << precision;
            ASSERT_TRUE(close(back.mass[i], ps.mass[i])) << precision;
            ASSERT_TRUE(close(back.mirror[i].y(), ps.mirror[i].y())) << precision;
            ASSERT_EQ(back.kind[i], ps.kind[i]);
            ASSERT_EQ(back.id[i], ps.id[i]);
            if (precision == 17) {
                ASSERT_EQ(back.p[i], ps.p[i]); // 17 digits: exact
            }
        }
    }
}

TEST_F(FieldFiles, EmptyFieldsRoundTrip) {
    for (const auto& opt : {ascii(), binary()}) {
        writeParticles(dir_ / "particles", ParticleSet{}, opt);
        EXPECT_EQ(readParticles(dir_ / "particles").size(), 0u);
    }
}

TEST_F(FieldFiles, AcceptsTwoComponentVectorsCommentsAndUniformLists) {
    spit(dir_ / "U", "/* banner */ FoamFile { format ascii; class vectorField; }\n"
                     "// a comment\n3 ( (1 2) (3 4 0) /* mid */ (5 6) )\n// end\n");
    const auto u = readVectorField(dir_ / "U");
    ASSERT_EQ(u.size(), 3u);
    EXPECT_EQ(u[2], Vector2(5, 6));
    spit(dir_ / "rho", asciiScalarFile("scalarField", "4{1000}\n"));
    EXPECT_EQ(readScalarField(dir_ / "rho"), std::vector<double>(4, 1000.0));
}

TEST_F(FieldFiles, MissingFile) {
    const std::string e = errorOf([&] { readScalarField(dir_ / "nothere"); });
    EXPECT_NE(e.find("nothere: cannot open file"), std::string::npos) << e;
}

TEST_F(FieldFiles, MissingHeader) {
    spit(dir_ / "rho", "3\n(\n1\n2\n3\n)\n");
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("rho:1: missing FoamFile header"), std::string::npos) << e;
}

TEST_F(FieldFiles, BrokenHeader) {
    spit(dir_ / "rho", "FoamFile\n{\n    format ascii;\n    class scalarField\n}\n3(1 2 3)\n");
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "rho"); }).find("rho:4: class:"),
              std::string::npos);
    spit(dir_ / "rho", "FoamFile\n{\n    class scalarField;\n}\n3(1 2 3)\n");
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "rho"); }).find("format: missing"),
              std::string::npos);
    spit(dir_ / "rho", "FoamFile\n{\n    format text;\n    class scalarField;\n}\n3(1 2 3)\n");
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "rho"); })
                  .find("rho:3: format: expected ascii or binary, found 'text'"),
              std::string::npos);
}

TEST_F(FieldFiles, WrongClass) {
    writeScalarField(dir_ / "rho", {1, 2}, ascii());
    const std::string e = errorOf([&] { readVectorField(dir_ / "rho"); });
    EXPECT_NE(e.find("class: expected class vectorField, found scalarField"), std::string::npos)
        << e;
    EXPECT_NE(e.find("rho:"), std::string::npos) << e;
}

TEST_F(FieldFiles, TruncatedAscii) {
    std::vector<double> v(100, 1.5);
    writeScalarField(dir_ / "rho", v, ascii());
    std::string s = slurp(dir_ / "rho");
    const auto start = s.find("\n100\n(\n");
    ASSERT_NE(start, std::string::npos);
    // Keep 37 values: cut the file in the middle of the list.
    spit(dir_ / "rho", s.substr(0, start + 7 + 37 * 4));
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("expected 100 values, found 37"), std::string::npos) << e;
    // The list closed early: same message, on the line of the ')'.
    spit(dir_ / "rho", s.substr(0, start + 7 + 37 * 4) + ")\n");
    const std::string e2 = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e2.find("expected 100 values, found 37"), std::string::npos) << e2;
    const int countLine = static_cast<int>(std::count(s.begin(), s.begin() + start, '\n')) + 2;
    EXPECT_NE(e2.find("rho:" + std::to_string(countLine + 2 + 37) + ":"), std::string::npos)
        << e2;
}

TEST_F(FieldFiles, TooManyValues) {
    spit(dir_ / "rho", asciiScalarFile("scalarField", "2\n(\n1\n2\n3\n)\n"));
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("rho:12: expected 2 values, found more"), std::string::npos) << e;
}

TEST_F(FieldFiles, BadCount) {
    spit(dir_ / "rho", asciiScalarFile("scalarField", "\nabc\n(\n1\n)\n"));
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("rho:9: expected the number of values, found 'abc'"), std::string::npos)
        << e;
    spit(dir_ / "rho", asciiScalarFile("scalarField", "-3\n(\n)\n"));
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "rho"); }).find("expected the number"),
              std::string::npos);
}

TEST_F(FieldFiles, NonNumbers) {
    spit(dir_ / "rho", asciiScalarFile("scalarField", "3\n(\n1\n1.0.0\n3\n)\n"));
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("rho:11: value 1: expected a number, found '1.0.0'"), std::string::npos)
        << e;
    spit(dir_ / "id", asciiScalarFile("labelField", "2\n(\n1\n2.5\n)\n"));
    const std::string e2 = errorOf([&] { readLabelField(dir_ / "id"); });
    EXPECT_NE(e2.find("value 1: expected an integer, found '2.5'"), std::string::npos) << e2;
    spit(dir_ / "U", asciiScalarFile("vectorField", "1\n(\n(1 x 0)\n)\n"));
    EXPECT_NE(errorOf([&] { readVectorField(dir_ / "U"); }).find("expected a number, found 'x'"),
              std::string::npos);
    spit(dir_ / "U", asciiScalarFile("vectorField", "1\n(\n(1 2 3 4)\n)\n"));
    EXPECT_NE(errorOf([&] { readVectorField(dir_ / "U"); }).find("2 or 3 components"),
              std::string::npos);
}

TEST_F(FieldFiles, NanAndInfAscii) {
    std::vector<double> v(20, 2.0);
    v[12] = std::nan("");
    writeScalarField(dir_ / "p", v, ascii());
    const std::string e = errorOf([&] { readScalarField(dir_ / "p"); });
    EXPECT_NE(e.find("value 12 is nan"), std::string::npos) << e;
    EXPECT_NE(e.find("p:"), std::string::npos) << e;
    v[12] = 2.0;
    v[3] = -INFINITY;
    writeScalarField(dir_ / "p", v, ascii());
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "p"); }).find("value 3 is inf"),
              std::string::npos);
}

TEST_F(FieldFiles, NanBinary) {
    std::vector<Vector2> v(20, Vector2(1, 1));
    v[12].y() = std::nan("");
    writeVectorField(dir_ / "U", v, binary());
    const std::string e = errorOf([&] { readVectorField(dir_ / "U"); });
    EXPECT_NE(e.find("value 12 is nan"), std::string::npos) << e;
}

TEST_F(FieldFiles, TruncatedBinary) {
    writeScalarField(dir_ / "p", std::vector<double>(100, 3.0), binary());
    const std::string s = slurp(dir_ / "p");
    const auto start = s.find("\n100\n(") + 6;
    spit(dir_ / "p", s.substr(0, start + 37 * 8));
    const std::string e = errorOf([&] { readScalarField(dir_ / "p"); });
    EXPECT_NE(e.find("truncated binary data: expected 800 bytes"), std::string::npos) << e;
    EXPECT_NE(e.find("ends 296 bytes after"), std::string::npos) << e;
}

TEST_F(FieldFiles, BinarySizeMismatch) {
    // 100 values announced, 80 written (a list closed early or a hand-edited count).
    writeScalarField(dir_ / "p", std::vector<double>(80, 3.0), binary());
    std::string s = slurp(dir_ / "p");
    const auto at = s.find("\n80\n(");
    s.replace(at, 4, "\n100\n");
    spit(dir_ / "p", s);
    const std::string e = errorOf([&] { readScalarField(dir_ / "p"); });
    EXPECT_NE(e.find("binary data size mismatch: expected 800 bytes"), std::string::npos) << e;
    EXPECT_NE(e.find("found 640 bytes"), std::string::npos) << e;
    // A huge count must not overflow into a false match.
    s.replace(at, 5, "\n2305843009213693952\n");
    spit(dir_ / "p", s);
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "p"); }).find("binary data"),
              std::string::npos);
}

TEST_F(FieldFiles, BinaryArchMismatch) {
    writeLabelField(dir_ / "id", {1, 2}, binary());
    std::string s = slurp(dir_ / "id");
    s.replace(s.find("label=64"), 8, "label=32");
    spit(dir_ / "id", s);
    EXPECT_NE(errorOf([&] { readLabelField(dir_ / "id"); }).find("arch: unsupported"),
              std::string::npos);
}

TEST_F(FieldFiles, TrailingGarbage) {
    writeScalarField(dir_ / "rho", {1, 2, 3}, ascii());
    spit(dir_ / "rho", slurp(dir_ / "rho") + "junk 4\n");
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("unexpected 'junk' after the list"), std::string::npos) << e;
    writeScalarField(dir_ / "p", {1, 2, 3}, binary());
    spit(dir_ / "p", slurp(dir_ / "p") + "junk\n");
    EXPECT_NE(errorOf([&] { readScalarField(dir_ / "p"); })
                  .find("unexpected 'junk' after the list"),
              std::string::npos);
}

TEST_F(FieldFiles, FieldsOfDifferentLengths) {
    const ParticleSet ps = randomSet(10);
    writeParticles(dir_ / "particles", ps, ascii());
    std::vector<double> rho(ps.rho.begin(), ps.rho.begin() + 9);
    writeScalarField(dir_ / "particles" / "rho", rho, ascii());
    const std::string e = errorOf([&] { readParticles(dir_ / "particles"); });
    EXPECT_NE(e.find("particles/rho:"), std::string::npos) << e;
    EXPECT_NE(e.find("9 values, expected 10"), std::string::npos) << e;
}

TEST_F(FieldFiles, DuplicateIds) {
    ParticleSet ps = randomSet(10);
    ps.id[7] = ps.id[2];
    writeParticles(dir_ / "particles", ps, ascii());
    const std::string e = errorOf([&] { readParticles(dir_ / "particles"); });
    EXPECT_NE(e.find("particles/id:"), std::string::npos) << e;
    EXPECT_NE(e.find("duplicate id 27 (values 2 and 7)"), std::string::npos) << e;
}

TEST_F(FieldFiles, BadKind) {
    const ParticleSet ps = randomSet(10);
    writeParticles(dir_ / "particles", ps, ascii());
    std::vector<Label> kinds(10, 0);
    kinds[4] = 7;
    writeLabelField(dir_ / "particles" / "kind", kinds, ascii());
    const std::string e = errorOf([&] { readParticles(dir_ / "particles"); });
    EXPECT_NE(e.find("particles/kind:"), std::string::npos) << e;
    EXPECT_NE(e.find("value 4 is 7"), std::string::npos) << e;
}

TEST_F(FieldFiles, MirrorIsOptionalOthersAreNot) {
    const ParticleSet ps = randomSet(5);
    writeParticles(dir_ / "particles", ps, binary());
    fs::remove(dir_ / "particles" / "mirror");
    const ParticleSet back = readParticles(dir_ / "particles");
    EXPECT_EQ(back.mirror, std::vector<Vector2>(5, Vector2::Zero()));
    fs::remove(dir_ / "particles" / "mass");
    EXPECT_NE(errorOf([&] { readParticles(dir_ / "particles"); }).find("mass: cannot open file"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { readParticles(dir_ / "nothing"); }).find("no particle directory"),
              std::string::npos);
}

TEST_F(FieldFiles, DamagedFilesGiveInputErrorsOnly) {
    // Every prefix of a valid file, and files with one byte changed, must either read or
    // throw InputError: no crash, no other exception, no huge allocation.
    std::vector<Vector2> v = {Vector2(1, 2), Vector2(3, 4), Vector2(5, 6)};
    std::mt19937 rng(3);
    for (const auto& opt : {ascii(), binary()}) {
        writeVectorField(dir_ / "U", v, opt);
        const std::string good = slurp(dir_ / "U");
        for (std::size_t n = 0; n < good.size(); n += 3) {
            spit(dir_ / "U", good.substr(0, n));
            try {
                readVectorField(dir_ / "U");
            } catch (const InputError&) {
            }
        }
        for (int k = 0; k < 300; ++k) {
            std::string bad = good;
            bad[rng() % bad.size()] = static_cast<char>(rng() % 256);
            spit(dir_ / "U", bad);
            try {
                readVectorField(dir_ / "U");
            } catch (const InputError&) {
            }
        }
    }
}

// ---------------------------------------------------------------- issue 13

TEST_F(FieldFiles, NonRegularFieldFileIsRefused) {
    ASSERT_EQ(::mkfifo((dir_ / "rho").c_str(), 0600), 0);
    EXPECT_EQ(errorOf([&] { readScalarField(dir_ / "rho"); }),
              (dir_ / "rho").string() + ": not a regular file (a named pipe)");
    EXPECT_EQ(errorOf([&] { readScalarField("/dev/zero"); }),
              "/dev/zero: not a regular file (a character device)");
}

TEST_F(FieldFiles, UniformListCountIsBoundedBeforeAllocating) {
    spit(dir_ / "rho", asciiScalarFile("scalarField", "4294967296{1000}\n"));
    const std::string e = errorOf([&] { readScalarField(dir_ / "rho"); });
    EXPECT_NE(e.find("rho:8: count 4294967296 of the uniform list 4294967296{...} is more than "
                     "the limit of values in a field file (50000000)"),
              std::string::npos) << e;
    spit(dir_ / "rho", asciiScalarFile("scalarField", "3{1000}\n"));
    EXPECT_EQ(readScalarField(dir_ / "rho"), std::vector<double>(3, 1000.0));
}

TEST_F(FieldFiles, OddBytesInAsciiValuesAreNamed) {
    spit(dir_ / "rho", asciiScalarFile("scalarField", "1\n(\n\xC2\xA0" "1011\n)\n"));
    EXPECT_EQ(errorOf([&] { readScalarField(dir_ / "rho"); }),
              (dir_ / "rho").string() + ":10: value 0: U+00A0 no-break space before '1011'");
    spit(dir_ / "rho", asciiScalarFile("scalarField", "1\n(\n\x01\x02\xff\xfe\n)\n"));
    EXPECT_EQ(errorOf([&] { readScalarField(dir_ / "rho"); }),
              (dir_ / "rho").string() + ":10: value 0: control character 0x01 (not a text file?)");
}

TEST_F(FieldFiles, NonZeroZComponentIsRefused) {
    ParticleSet ps = randomSet(5);
    writeParticles(dir_, ps, ascii());
    spit(dir_ / "U", asciiScalarFile("vectorField", "5\n(\n(0 0 0)\n(0 0 0)\n(0 0 0.5)\n(0 0 0)\n(0 0 0)\n)\n")
                         .replace(0, 0, ""));
    const std::string e = errorOf([&] { readParticles(dir_); });
    EXPECT_NE(e.find("U:12: particle 2 (id 27, inlet): z component 0.5 is not 0 (the solver is 2D)"),
              std::string::npos) << e;
    EXPECT_NE(errorOf([&] { readVectorField(dir_ / "U"); }).find("value 2: z component 0.5 is not 0"),
              std::string::npos);
}
