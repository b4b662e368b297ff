/// \file HeaderAndTreeTest.cpp
/// \brief The FoamFile header read on its own (Dictionary::parseHeader, for field files),
/// keys kept whole in the property tree, control characters, and paths in messages kept
/// as the user gave them.

#include "io/dictionary/Dictionary.hpp"

#include <gtest/gtest.h>

#include <string>

using wcsph::InputError;
using wcsph::io::Dictionary;
using wcsph::io::foamFileHeader;

namespace {

template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "<no error>";
}

} // namespace

TEST(DictionaryHeader, StopsAfterTheClosingBrace) {
    // The body is not a dictionary (here: bytes the lexer would reject); it is never read.
    const std::string head = foamFileHeader("binary", "scalarField", "0/particles", "rho",
                                            "LSB;label=64;scalar=64");
    const std::string text = head + "2\n(\x01\x02\"\x7f)\n";
    std::size_t offset = 0;
    const Dictionary h = Dictionary::parseHeader(text, "0/particles/rho", offset);
    EXPECT_EQ(h.scope(), "FoamFile");
    EXPECT_EQ(h.get<std::string>("format"), "binary");
    EXPECT_EQ(h.get<std::string>("class"), "scalarField");
    EXPECT_EQ(h.get<std::string>("arch"), "LSB;label=64;scalar=64");
    EXPECT_EQ(h.get<std::string>("location"), "0/particles");
    const std::size_t brace = head.find("}\n");
    ASSERT_NE(brace, std::string::npos);
    EXPECT_EQ(offset, brace + 1);
    // Errors name the header's entries with their lines.
    EXPECT_NE(std::string(h.error("class", "bad").what()).find("0/particles/rho:"),
              std::string::npos);
}

TEST(DictionaryHeader, ArchIsWrittenAfterFormat) {
    const std::string h = foamFileHeader("binary", "labelField", "0/particles", "id",
                                         "LSB;label=64;scalar=64");
    EXPECT_NE(h.find("    format      binary;\n    arch        \"LSB;label=64;scalar=64\";\n"),
              std::string::npos)
        << h;
    EXPECT_EQ(foamFileHeader("ascii", "dictionary", "system", "x").find("arch"),
              std::string::npos);
}

TEST(DictionaryHeader, Errors) {
    std::size_t offset = 0;
    EXPECT_NE(errorOf([&] { Dictionary::parseHeader("// banner\n\n186\n(\n", "rho", offset); })
                  .find("rho:3: missing FoamFile header (found '186')"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { Dictionary::parseHeader("FoamFile 2;", "rho", offset); })
                  .find("rho:1: FoamFile: expected '{' after FoamFile"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  Dictionary::parseHeader("FoamFile\n{\n  class scalarField\n}\n", "rho", offset);
              }).find("rho:3: class: missing ';'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { Dictionary::parseHeader("FoamFile\n{\n  format ascii;\n", "rho",
                                                    offset); })
                  .find("unterminated '{' opened for 'FoamFile'"),
              std::string::npos);
}

TEST(DictionaryTree, KeysAreNeverSplitIntoPaths) {
    const Dictionary d = Dictionary::parse("\"walls.bottom\" 1;\na.b 2;\nc { d.e 3; }\n", "f");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"walls.bottom", "a.b", "c"}));
    EXPECT_EQ(d.get<int>("walls.bottom"), 1);
    EXPECT_EQ(d.get<int>("a.b"), 2);
    EXPECT_FALSE(d.found("a"));
    EXPECT_EQ(d.subDict("c").get<int>("d.e"), 3);
    Dictionary w("w");
    w.set("x.y", "4");
    w.set("x.y", "5"); // replaced in place, not added
    EXPECT_EQ(w.keys(), std::vector<std::string>{"x.y"});
    EXPECT_EQ(w.get<int>("x.y"), 5);
    EXPECT_NE(errorOf([&] { w.set(std::string("a\0b", 3), "1"); }).find("control character"),
              std::string::npos);
}

TEST(DictionaryTree, OverrideAndMergeKeepPlaces) {
    // `$a;` merges a's entries; one of them is named 'a' and replaces a itself.
    const Dictionary d = Dictionary::parse("a { a 1; b 2; }\n$a;\n", "f");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
    // An inherited entry overridden keeps its position.
    const Dictionary e = Dictionary::parse("base { x 1; y 2; }\nsub { $base; x 3; z 4; }\n", "f");
    EXPECT_EQ(e.subDict("sub").keys(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(e.subDict("sub").get<int>("x"), 3);
    // #remove takes keys with dots whole.
    const Dictionary r = Dictionary::parse("a.b 1;\na 2;\n#remove a.b\n", "f");
    EXPECT_EQ(r.keys(), std::vector<std::string>{"a"});
}

TEST(DictionaryLexer, ControlCharactersAreErrorsOutsideComments) {
    EXPECT_NE(errorOf([] { Dictionary::parse("a 1;\nb x\x01y;\n", "f"); })
                  .find("f:2: b: control character 0x01"),
              std::string::npos);
    EXPECT_NE(errorOf([] { Dictionary::parse(std::string("k\0ey 1;", 7), "f"); })
                  .find("f:1: control character 0x00"),
              std::string::npos);
    EXPECT_NE(errorOf([] { Dictionary::parse("s \"a\x1b[0m\";\n", "f"); })
                  .find("control character 0x1b"),
              std::string::npos);
    // Comments may hold anything; tabs, CR and form feeds are whitespace.
    const Dictionary d = Dictionary::parse("// \x01\x02\n/* \x7f */a\t1;\r\n\fb 2;\n", "f");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
}

TEST(DictionaryPaths, MessagesKeepThePathAsGiven) {
    // A case-relative file name stays case-relative in every message, includes too.
    const std::string e = errorOf(
        [] { Dictionary::parse("#include \"../constant/missing\"\n", "system/controlDict"); });
    EXPECT_NE(e.find("system/controlDict:1: #include: cannot open file 'constant/missing'"),
              std::string::npos)
        << e;
    EXPECT_EQ(e.find("/work"), std::string::npos) << e;
    const std::string e2 = errorOf([] { Dictionary::read("system/noSuchDict"); });
    EXPECT_EQ(e2.find("system/noSuchDict: cannot open file"), 0u) << e2;
}
