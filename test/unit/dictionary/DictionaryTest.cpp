/// \file DictionaryTest.cpp
/// \brief OpenFOAM-syntax dictionaries: every valid form, the error messages (text and line)
/// of malformed input, typed access, and writing (round trip, foamDictionary when installed).

#include "io/dictionary/Dictionary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

using wcsph::InputError;
using wcsph::Label;
using wcsph::Vector2;
using wcsph::io::closestMatch;
using wcsph::io::Dictionary;
using wcsph::io::editDistance;
using wcsph::io::foamFileHeader;

namespace fs = std::filesystem;

namespace {

const fs::path dataDir = fs::path(WCSPH_SOURCE_DIR) / "test/unit/dictionary/data";

Dictionary parse(const std::string& text, const std::string& file = "f") {
    return Dictionary::parse(text, file);
}

/// The message of the InputError that parsing 'text' raises, or "<no error>".
std::string parseError(const std::string& text, const std::string& file = "f") {
    try {
        Dictionary::parse(text, file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "<no error>";
}

/// The message of the InputError raised by f(), or "<no error>".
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

// ---------------------------------------------------------------- valid forms

TEST(DictionaryParse, RealOpenFoamControlDict) {
    const Dictionary d = Dictionary::read(dataDir / "controlDict");
    EXPECT_EQ(d.get<std::string>("application"), "interFoam");
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 1.0);
    EXPECT_DOUBLE_EQ(d.get<double>("writeInterval"), 0.05);
    EXPECT_EQ(d.get<int>("writePrecision"), 6);
    EXPECT_TRUE(d.get<bool>("runTimeModifiable"));
    EXPECT_FALSE(d.get<bool>("writeCompression"));
    EXPECT_EQ(d.get<std::vector<std::string>>("libs"),
              std::vector<std::string>{"libfieldFunctionObjects.so"});
    EXPECT_EQ(d.line("endTime"), 26);

    // The header is parsed but not one of the entries.
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "controlDict");
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("location"), "system");
    const auto keys = d.keys();
    EXPECT_EQ(keys.front(), "application");
    EXPECT_EQ(std::count(keys.begin(), keys.end(), "FoamFile"), 0);

    // functions {}: #includeFunc lines are ignored, function objects are sub-dictionaries.
    const Dictionary& f = d.subDict("functions");
    EXPECT_EQ(f.keys(), (std::vector<std::string>{"probes", "fieldAverage1"}));
    EXPECT_EQ(f.scope(), "functions");
    EXPECT_EQ(f.subDict("probes").scope(), "functions.probes");
    const auto probes = f.subDict("probes").get<std::vector<Vector2>>("probeLocations");
    ASSERT_EQ(probes.size(), 2u);
    EXPECT_DOUBLE_EQ(probes[1].x(), 0.2);
    EXPECT_DOUBLE_EQ(probes[1].y(), 0.0146);
    EXPECT_EQ(f.subDict("fieldAverage1").raw("fields"),
              "(U { mean on; prime2Mean off; base time; })");
}

TEST(DictionaryParse, EntriesSubDictsAndLines) {
    const Dictionary d = parse("a 1;\n"
                               "sub\n"
                               "{\n"
                               "    b   2.5;\n"
                               "    inner { c word; }\n"
                               "}\n"
                               "last \"x\";\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "sub", "last"}));
    EXPECT_TRUE(d.isDict("sub"));
    EXPECT_FALSE(d.isDict("a"));
    EXPECT_TRUE(d.found("a"));
    EXPECT_FALSE(d.found("b"));
    EXPECT_EQ(d.line("a"), 1);
    EXPECT_EQ(d.line("sub"), 2);
    EXPECT_EQ(d.line("last"), 7);
    EXPECT_EQ(d.line("absent"), 0);
    const Dictionary& sub = d.subDict("sub");
    EXPECT_DOUBLE_EQ(sub.get<double>("b"), 2.5);
    EXPECT_EQ(sub.line("b"), 4);
    EXPECT_EQ(sub.line("absent"), 2);
    EXPECT_EQ(sub.subDict("inner").get<std::string>("c"), "word");
    EXPECT_EQ(sub.subDict("inner").scope(), "sub.inner");
    EXPECT_EQ(sub.fileName(), "f");
}

TEST(DictionaryParse, ListsAndVectors) {
    const Dictionary d = parse("U1 (0.589 0);\n"
                               "g (0 -9.81 0);\n"
                               "xs (0.1 0.2 0.3);\n"
                               "sized 2(0.1 0.2);\n"
                               "spaced 3 (1 2 3);\n"
                               "empty ();\n"
                               "emptySized 0();\n"
                               "pts ((0.1 0) (0.5 0));\n"
                               "sizedPts 2((0.1 0) (0.5 1));\n"
                               "labels (1 -2 3000000000);\n"
                               "names 3(a \"b c\" d);\n"
                               "long\n"
                               "3\n"
                               "(\n"
                               "    1\n"
                               "    2\n"
                               "    3\n"
                               ")\n"
                               ";\n");
    const Vector2 u = d.get<Vector2>("U1");
    EXPECT_DOUBLE_EQ(u.x(), 0.589);
    EXPECT_DOUBLE_EQ(u.y(), 0.0);
    EXPECT_DOUBLE_EQ(d.get<Vector2>("g").y(), -9.81);
    EXPECT_EQ(d.get<std::vector<double>>("xs"), (std::vector<double>{0.1, 0.2, 0.3}));
    EXPECT_EQ(d.get<std::vector<double>>("sized"), (std::vector<double>{0.1, 0.2}));
    EXPECT_EQ(d.get<std::vector<int>>("spaced"), (std::vector<int>{1, 2, 3}));
    EXPECT_TRUE(d.get<std::vector<double>>("empty").empty());
    EXPECT_TRUE(d.get<std::vector<int>>("emptySized").empty());
    const auto pts = d.get<std::vector<Vector2>>("pts");
    ASSERT_EQ(pts.size(), 2u);
    EXPECT_DOUBLE_EQ(pts[1].x(), 0.5);
    EXPECT_DOUBLE_EQ(d.get<std::vector<Vector2>>("sizedPts")[1].y(), 1.0);
    EXPECT_EQ(d.get<std::vector<Label>>("labels"), (std::vector<Label>{1, -2, 3000000000}));
    EXPECT_EQ(d.get<std::vector<std::string>>("names"),
              (std::vector<std::string>{"a", "b c", "d"}));
    EXPECT_EQ(d.get<std::vector<int>>("long"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.raw("U1"), "(0.589 0)");
    EXPECT_EQ(d.raw("pts"), "((0.1 0) (0.5 0))");
}

TEST(DictionaryParse, StringsAndComments) {
    const Dictionary d = parse("// line comment\n"
                               "s \"with \\\"quotes\\\" and \\\\ backslash\"; // trailing\n"
                               "/* block\n"
                               "   comment */ t \"a;b{c}\";\n"
                               "w plain/word.with-chars;\n"
                               "u \"\";\n");
    EXPECT_EQ(d.get<std::string>("s"), "with \"quotes\" and \\ backslash");
    EXPECT_EQ(d.get<std::string>("t"), "a;b{c}");
    EXPECT_EQ(d.line("t"), 4);
    EXPECT_EQ(d.get<std::string>("w"), "plain/word.with-chars");
    EXPECT_EQ(d.get<std::string>("u"), "");
}

TEST(DictionaryParse, ScalarForms) {
    const Dictionary d = parse("a 1e-06;\n"
                               "b +2.5;\n"
                               "c -3;\n"
                               "nu [0 2 -1 0 0 0 0] 1e-06;\n"
                               "mu mu [1 -1 -1 0 0 0 0] 1e-03;\n"
                               "big 12345678901;\n"
                               "n 7;\n");
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<double>("b"), 2.5);
    EXPECT_FLOAT_EQ(d.get<float>("b"), 2.5f);
    EXPECT_EQ(d.get<int>("c"), -3);
    EXPECT_EQ(d.get<long>("c"), -3L);
    EXPECT_DOUBLE_EQ(d.get<double>("nu"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<double>("mu"), 1e-3);
    EXPECT_EQ(d.get<long long>("big"), 12345678901LL);
    EXPECT_EQ(d.get<Label>("big"), 12345678901LL);
    EXPECT_EQ(d.get<unsigned>("n"), 7u);
    EXPECT_EQ(d.get<std::size_t>("n"), 7u);
    EXPECT_EQ(d.raw("nu"), "[0 2 -1 0 0 0 0] 1e-06");
}

TEST(DictionaryParse, Switches) {
    const char* yes[] = {"on", "yes", "true", "y", "t"};
    const char* no[] = {"off", "no", "false", "n", "f", "none"};
    for (const char* w : yes) {
        EXPECT_TRUE(parse(std::string("s ") + w + ";").get<bool>("s")) << w;
    }
    for (const char* w : no) {
        EXPECT_FALSE(parse(std::string("s ") + w + ";").get<bool>("s")) << w;
    }
}

TEST(DictionaryParse, Macros) {
    const Dictionary d = parse("h1 0.01;\n"
                               "U1 0.589;\n"
                               "q ($h1 $U1);\n"
                               "sub { rho 1000; inner { k 3; } up $..U1; far $U1; }\n"
                               "a $sub.rho;\n"
                               "b $sub/rho;\n"
                               "c ${sub/inner/k};\n"
                               "e $:sub.inner.k;\n"
                               "copy $sub;\n"
                               "merged { $sub; extra 1; rho 999; }\n");
    EXPECT_EQ(d.get<std::vector<double>>("q"), (std::vector<double>{0.01, 0.589}));
    EXPECT_DOUBLE_EQ(d.subDict("sub").get<double>("up"), 0.589);
    EXPECT_DOUBLE_EQ(d.subDict("sub").get<double>("far"), 0.589);
    EXPECT_EQ(d.get<int>("a"), 1000);
    EXPECT_EQ(d.get<int>("b"), 1000);
    EXPECT_EQ(d.get<int>("c"), 3);
    EXPECT_EQ(d.get<int>("e"), 3);
    ASSERT_TRUE(d.isDict("copy"));
    EXPECT_EQ(d.subDict("copy").get<int>("rho"), 1000);
    EXPECT_EQ(d.subDict("copy").subDict("inner").get<int>("k"), 3);
    const Dictionary& m = d.subDict("merged");
    // Merged entries may be overridden by later ones; the override keeps the merged place.
    EXPECT_EQ(m.keys(), (std::vector<std::string>{"rho", "inner", "up", "far", "extra"}));
    EXPECT_EQ(m.get<int>("rho"), 999);
    EXPECT_EQ(m.get<int>("extra"), 1);
}

TEST(DictionaryParse, ParentScopeMacroAndTopLevelMerge) {
    const Dictionary d = parse("x 1;\n"
                               "a { x 2; b { y $..x; z $...x; w $x; } }\n"
                               "defaults { p 5; }\n"
                               "$defaults;\n");
    const Dictionary& b = d.subDict("a").subDict("b");
    EXPECT_EQ(b.get<int>("y"), 2);
    EXPECT_EQ(b.get<int>("z"), 1);
    EXPECT_EQ(b.get<int>("w"), 2);
    EXPECT_EQ(d.get<int>("p"), 5);
}

TEST(DictionaryParse, Directives) {
    const Dictionary d = parse("#inputMode merge\n"
                               "a 1;\n"
                               "b 2;\n"
                               "c 3;\n"
                               "#remove b\n"
                               "#remove (c nothing)\n"
                               "\"(U|p).*\" { type zero; }\n"
                               "code #{ int x = 1; #};\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "(U|p).*", "code"}));
    EXPECT_EQ(d.subDict("(U|p).*").get<std::string>("type"), "zero");
    EXPECT_EQ(d.raw("code"), "#{ int x = 1; #}");
}

TEST(DictionaryParse, IncludeFiles) {
    ::setenv("WCSPH_PROJECT_DIR", (dataDir / "etcRoot").c_str(), 1);
    const Dictionary d = Dictionary::read(dataDir / "include/main");
    ::unsetenv("WCSPH_PROJECT_DIR");
    EXPECT_DOUBLE_EQ(d.get<double>("h1"), 0.01);
    EXPECT_EQ(d.get<std::vector<double>>("q"), (std::vector<double>{0.01, 0.589}));
    EXPECT_EQ(d.get<int>("etcValue"), 42);
    EXPECT_EQ(d.get<int>("fromSub"), 1);
    EXPECT_FALSE(d.found("FoamFile")); // the included file's header is not an entry
    // Entries remember the file they came from.
    EXPECT_EQ(d.error("fromSub", "x").file(), (dataDir / "include/sub/more.inc").string());
    EXPECT_EQ(d.line("fromSub"), 9);
    EXPECT_EQ(d.line("U1"), 7);
}

TEST(DictionaryParse, SemicolonAfterBraceTolerated) {
    const Dictionary d = parse("a { b 1; };\nc 2;\n");
    EXPECT_EQ(d.subDict("a").get<int>("b"), 1);
    EXPECT_EQ(d.get<int>("c"), 2);
}

TEST(DictionaryParse, MultipleItemsOnOneLineAreKept) {
    const Dictionary d = parse("div Gauss linear;\nf uniform (0 0 0);\nempty;\n");
    EXPECT_EQ(d.raw("div"), "Gauss linear");
    EXPECT_EQ(d.raw("f"), "uniform (0 0 0)");
    EXPECT_EQ(d.raw("empty"), "");
}

// ---------------------------------------------------------------- typed API

TEST(DictionaryApi, DefaultsAndChoices) {
    const Dictionary d = parse("kernel wendlandC2;\nsub { x 1; }\n", "system/sphSchemes");
    EXPECT_EQ(d.getOrDefault<int>("writePrecision", 6), 6);
    EXPECT_EQ(d.getOrDefault("writeFormat", "ascii"), "ascii");
    EXPECT_DOUBLE_EQ(d.getOrDefault("cfl", 0.25), 0.25);
    EXPECT_EQ(d.getChoice("kernel", {"renormalisedGaussian", "wendlandC2"}), "wendlandC2");
    EXPECT_EQ(d.getChoiceOrDefault("integrator", {"symplectic"}, "symplectic"), "symplectic");
    const Dictionary e = d.subDictOrEmpty("absent");
    EXPECT_TRUE(e.keys().empty());
    EXPECT_EQ(e.fileName(), "system/sphSchemes");
    EXPECT_EQ(d.subDictOrEmpty("sub").get<int>("x"), 1);
    EXPECT_NO_THROW(d.checkKeys({"kernel", "sub"}));
}

TEST(DictionaryApi, ErrorIsLocatedAtTheEntry) {
    const Dictionary d = parse("startTime 0;\nendTime -1;\n", "system/controlDict");
    const InputError e = d.error("endTime", "must be greater than startTime");
    EXPECT_STREQ(e.what(), "system/controlDict:2: endTime: must be greater than startTime");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "endTime");
    EXPECT_STREQ(d.error("absent", "is needed").what(), "system/controlDict: absent: is needed");
}

TEST(DictionaryApi, CopiesAreIndependent) {
    Dictionary a = parse("x 1; s { y 2; }");
    Dictionary b = a;
    b.set("x", "5");
    EXPECT_EQ(a.get<int>("x"), 1);
    EXPECT_EQ(b.get<int>("x"), 5);
    EXPECT_EQ(b.subDict("s").get<int>("y"), 2);
    Dictionary c = std::move(b);
    EXPECT_EQ(c.get<int>("x"), 5);
}

TEST(DictionaryApi, Suggestions) {
    EXPECT_EQ(editDistance("endTime", "endTime"), 0u);
    EXPECT_EQ(editDistance("endTim", "endTime"), 1u);
    EXPECT_EQ(editDistance("endTmie", "endTime"), 1u); // transposition
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(closestMatch("endTim", {"startTime", "endTime", "deltaT"}), "endTime");
    EXPECT_EQ(closestMatch("ENDTIME", {"startTime", "endTime"}), "endTime");
    EXPECT_EQ(closestMatch("gausian", {"renormalisedGaussian", "wendlandC2"}),
              "renormalisedGaussian");
    EXPECT_EQ(closestMatch("dx", {"h1", "U1"}), ""); // two letters away is not "close"
    EXPECT_EQ(closestMatch("completelyDifferent", {"endTime"}), "");
}

// ---------------------------------------------------------------- malformed input

TEST(DictionaryErrors, MissingSemicolonBetweenEntries) {
    EXPECT_EQ(parseError("application wcsphFoam;\n"
                         "\n"
                         "startFrom startTime;\n"
                         "\n"
                         "startTime 0;\n"
                         "\n"
                         "endTime 0.5\n"
                         "writeControl adjustableRunTime;\n",
                         "system/controlDict"),
              "system/controlDict:7: endTime: missing ';' after value (found 'writeControl' on "
              "line 8)");
    EXPECT_EQ(parseError("a 1\nb 2;"), "f:1: a: missing ';' after value (found 'b' on line 2)");
    EXPECT_EQ(parseError("a\nb 2;"), "f:1: a: missing value or ';' (found 'b' on line 2)");
    EXPECT_EQ(parseError("s { a 1 }"), "f:1: a: missing ';' after value (found '}' on line 1)");
}

TEST(DictionaryErrors, MissingSemicolonAtEndOfFile) {
    EXPECT_EQ(parseError("a 1;\nb 2"), "f:2: b: missing ';' after value (end of file reached)");
    EXPECT_EQ(parseError("a 1;\nb"), "f:2: b: missing value or ';' (end of file reached)");
}

TEST(DictionaryErrors, UnterminatedBrace) {
    EXPECT_EQ(parseError("a 1;\n\n\n\nsub\n{\n    b 2;\n", "system/controlDict"),
              "system/controlDict:6: unterminated '{' opened for 'sub' (end of file reached)");
    EXPECT_EQ(parseError("sub {\n    b 2;\n"),
              "f:1: unterminated '{' opened for 'sub' (end of file reached)");
}

TEST(DictionaryErrors, ExtraClosingBrace) {
    EXPECT_EQ(parseError("a 1;\n}\n"), "f:2: unexpected '}' (no '{' to close)");
}

TEST(DictionaryErrors, StrayPunctuation) {
    EXPECT_EQ(parseError("a 1;\n)\n"), "f:2: unexpected ')' (expected a keyword)");
    EXPECT_EQ(parseError("a 1;\n;\n"), "f:2: unexpected ';' (no keyword before it)");
    EXPECT_EQ(parseError("a 1);\n"), "f:1: a: unexpected ')' in the value");
    EXPECT_EQ(parseError("a (1 2}\n"),
              "f:1: a: unexpected '}' (the '(' opened on line 1 is still open)");
}

TEST(DictionaryErrors, UnterminatedString) {
    EXPECT_EQ(parseError("a 1;\nb \"abc;\nc 2;\n"),
              "f:2: b: unterminated string: no closing '\"' on the line where it starts");
}

TEST(DictionaryErrors, UnterminatedBlockComment) {
    EXPECT_EQ(parseError("a 1;\n/* comment\nb 2;\n"),
              "f:2: unterminated comment '/*' (end of file reached)");
}

TEST(DictionaryErrors, UnterminatedList) {
    EXPECT_EQ(parseError("a 1;\nxs (1 2\n 3\n"),
              "f:2: xs: unterminated '(' (end of file reached)");
    EXPECT_EQ(parseError("xs (1 2;\nb 1;\n"),
              "f:1: xs: missing ')' for the '(' opened on line 1 (found ';')");
    EXPECT_EQ(parseError("nu [0 2 -1;\n"),
              "f:1: nu: unterminated '[' of dimensions (found ';' on line 1)");
}

TEST(DictionaryErrors, EmptyKeyword) {
    EXPECT_EQ(parseError("a 1;\n\"\" 2;\n"), "f:2: empty keyword");
}

TEST(DictionaryErrors, DuplicateKeyword) {
    EXPECT_EQ(parseError("application x;\nendTime 1;\nendTime 2;\n", "file"),
              "file:3: duplicate keyword 'endTime' (first defined on line 2)");
    EXPECT_EQ(parseError("s { a 1; }\ns { b 1; }\n"),
              "f:2: duplicate keyword 's' (first defined on line 1)");
}

TEST(DictionaryErrors, UndefinedMacro) {
    EXPECT_EQ(parseError("a 1;\nb 2;\nc 3;\nh2 $h1;\n", "file"),
              "file:4: h2: macro '$h1' is not defined");
    EXPECT_EQ(parseError("a 1;\n$nothing;\n"), "f:2: macro '$nothing' is not defined");
    EXPECT_EQ(parseError("a 1;\n$a;\n"),
              "f:2: '$a;' merges a sub-dictionary, but 'a' is a primitive entry");
    EXPECT_EQ(parseError("s { x 1; }\nl ($s 1);\n"),
              "f:2: l: macro '$s' names a sub-dictionary: use it alone ('l $s;') or as '$s;'");
}

TEST(DictionaryErrors, Includes) {
    const std::string a = (dataDir / "recursive/a").string();
    const std::string b = (dataDir / "recursive/b").string();
    EXPECT_EQ(errorOf([&] { Dictionary::read(a); }),
              b + ":3: #include: recursive include of '" + a + "'");
    const std::string m = (dataDir / "missingInclude").string();
    EXPECT_EQ(errorOf([&] { Dictionary::read(m); }),
              m + ":3: #include: cannot open file '" + (dataDir / "notThere.inc").string() + "'");
    EXPECT_EQ(errorOf([&] { Dictionary::read(dataDir / "noSuchFile"); }),
              (dataDir / "noSuchFile").string() + ": cannot open file");
    ::unsetenv("WCSPH_PROJECT_DIR");
    ::unsetenv("WM_PROJECT_DIR");
    EXPECT_EQ(parseError("#includeEtc \"caseDicts/none\"\n"),
              "f:1: #includeEtc: cannot find 'caseDicts/none' in $WCSPH_PROJECT_DIR/etc or "
              "$WM_PROJECT_DIR/etc");
    EXPECT_EQ(parseError("a 1;\n#sincludeEtc \"caseDicts/none\"\n"), "<no error>");
}

TEST(DictionaryErrors, UnsupportedDirective) {
    EXPECT_EQ(parseError("a #calc \"1+1\";\n"), "f:1: a: directive '#calc' is not allowed in a value");
    EXPECT_EQ(parseError("#eval x\n"),
              "f:1: directive '#eval' is not supported (supported: #include #sinclude "
              "#includeEtc #includeFunc #inputMode #remove)");
}

TEST(DictionaryErrors, UnbalancedWord) {
    EXPECT_EQ(parseError("U1(0.36 0);\n"), "f:1: unbalanced '(' in word 'U1(0.36'");
}

TEST(DictionaryErrors, NestingTooDeep) {
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += "a {";
    }
    EXPECT_EQ(parseError(text), "f:1: a: nesting deeper than 256 levels");
    EXPECT_EQ(parseError("x " + std::string(300, '(') + std::string(300, ')') + ";"),
              "f:1: x: nesting deeper than 256 levels");
}

TEST(DictionaryErrors, CopiesMayNotNestTooDeep) {
    // Each copy of a 200-level dictionary inside another 200 levels would nest 400 deep:
    // the copy must be refused like the text it stands for.
    std::string deep;
    for (int i = 0; i < 200; ++i) {
        deep += "a {";
    }
    deep += std::string(200, '}');
    std::string text = "d { " + deep + " }\n";
    for (int i = 0; i < 200; ++i) {
        text += "b {";
    }
    EXPECT_EQ(parseError(text + " c $d; " + std::string(200, '}')),
              "f:2: c: nesting deeper than 256 levels");
    EXPECT_EQ(parseError(text + " $d; " + std::string(200, '}')),
              "f:2: nesting deeper than 256 levels");
}

TEST(DictionaryErrors, ExponentialMacroGrowthIsStopped) {
    std::string text = "a0 (1 1 1 1 1 1 1 1 1 1);\n";
    for (int i = 1; i < 8; ++i) {
        // a<i> holds ten copies of a<i-1>: 10^(i+1) numbers.
        text += 'a';
        text += std::to_string(i);
        text += " (";
        for (int k = 0; k < 10; ++k) {
            text += " $a";
            text += std::to_string(i - 1);
        }
        text += ");\n";
    }
    EXPECT_NE(parseError(text).find("input too large after macro expansion"), std::string::npos);
}

TEST(DictionaryErrors, TypeConversions) {
    const Dictionary d = parse("\n\n\n\n\n\n\n\n\n\n\nendTime abc;\n"
                               "U (1 2 3 4);\n"
                               "g (0 0 -9.81);\n"
                               "flag maybe;\n"
                               "n 1.5;\n"
                               "m -1;\n"
                               "xs 3(1 2);\n"
                               "ys (1 x 3);\n"
                               "w (a b);\n"
                               "big 99999999999;\n"
                               "huge 1e999;\n"
                               "nan nan;\n"
                               "sub { x 1; }\n"
                               "two 1 2;\n",
                               "system/controlDict");
    auto e = [&](auto f) { return errorOf(f); };
    EXPECT_EQ(e([&] { d.get<double>("endTime"); }),
              "system/controlDict:12: endTime: expected a number, found 'abc'");
    EXPECT_EQ(e([&] { d.get<Vector2>("U"); }),
              "system/controlDict:13: U: expected a 2D vector (x y) or (x y 0), found "
              "'(1 2 3 4)' (4 components)");
    EXPECT_EQ(e([&] { d.get<Vector2>("g"); }),
              "system/controlDict:14: g: expected a 2D vector (x y) or (x y 0), found "
              "'(0 0 -9.81)': the z component must be 0 in 2D");
    EXPECT_EQ(e([&] { d.get<bool>("flag"); }),
              "system/controlDict:15: flag: expected a switch (on/off, yes/no, true/false, y/n, "
              "t/f, none), found 'maybe'");
    EXPECT_EQ(e([&] { d.get<int>("n"); }),
              "system/controlDict:16: n: expected an integer, found '1.5'");
    EXPECT_EQ(e([&] { d.get<unsigned>("m"); }),
              "system/controlDict:17: m: expected a non-negative integer, found '-1'");
    EXPECT_EQ(e([&] { d.get<std::vector<double>>("xs"); }),
              "system/controlDict:18: xs: list size 3 does not match its 2 elements in "
              "'3 (1 2)'");
    EXPECT_EQ(e([&] { d.get<std::vector<double>>("ys"); }),
              "system/controlDict:19: ys: expected a number, found 'x' (element 2 of the list)");
    EXPECT_EQ(e([&] { d.get<std::string>("w"); }),
              "system/controlDict:20: w: expected a word or a quoted string, found '(a b)'");
    EXPECT_EQ(e([&] { d.get<int>("big"); }),
              "system/controlDict:21: big: integer out of range: '99999999999'");
    EXPECT_EQ(e([&] { d.get<double>("huge"); }),
              "system/controlDict:22: huge: number out of range: '1e999'");
    EXPECT_EQ(e([&] { d.get<double>("nan"); }),
              "system/controlDict:23: nan: expected a number, found 'nan'");
    EXPECT_EQ(e([&] { d.get<double>("sub"); }),
              "system/controlDict:24: sub: expected a value, found a sub-dictionary");
    EXPECT_EQ(e([&] { d.subDict("endTime"); }),
              "system/controlDict:12: endTime: expected a sub-dictionary { ... }, found 'abc'");
    EXPECT_EQ(e([&] { d.get<double>("two"); }),
              "system/controlDict:25: two: expected a number, found '1 2'");
    EXPECT_EQ(e([&] { d.get<std::vector<double>>("endTime"); }),
              "system/controlDict:12: endTime: expected a list ( ... ) or N( ... ), found 'abc'");
}

TEST(DictionaryErrors, MissingKeyword) {
    const Dictionary d = parse("a 1;\n\nsub\n{\n    x 1;\n}\n", "system/controlDict");
    EXPECT_EQ(errorOf([&] { d.get<double>("endTime"); }),
              "system/controlDict: endTime: keyword not found in top-level dictionary");
    EXPECT_EQ(errorOf([&] { d.subDict("sub").get<double>("y"); }),
              "system/controlDict:3: y: keyword not found in dictionary 'sub'");
    EXPECT_EQ(errorOf([&] { d.subDict("inlet"); }),
              "system/controlDict: inlet: keyword not found in top-level dictionary");
}

TEST(DictionaryErrors, UnknownKeywordAndChoice) {
    const Dictionary d = parse("\n\n\n\n\n\n\nstartTime 0;\nendTim 1;\n", "system/controlDict");
    EXPECT_EQ(errorOf([&] { d.checkKeys({"startTime", "endTime", "deltaT"}); }),
              "system/controlDict:9: endTim: unknown keyword (did you mean 'endTime'?)");
    EXPECT_EQ(errorOf([&] { d.checkKeys({"startTime", "deltaT"}); }),
              "system/controlDict:9: endTim: unknown keyword; valid keywords: startTime deltaT");
    const Dictionary s = parse("\n\nkernel gausian;\n", "system/sphSchemes");
    EXPECT_EQ(errorOf([&] { s.getChoice("kernel", {"renormalisedGaussian", "wendlandC2"}); }),
              "system/sphSchemes:3: kernel: unknown value 'gausian'; valid values: "
              "renormalisedGaussian wendlandC2 (did you mean 'renormalisedGaussian'?)");
    EXPECT_EQ(errorOf([&] { s.getChoice("kernel", {"cubic"}); }),
              "system/sphSchemes:3: kernel: unknown value 'gausian'; valid values: cubic");
}

TEST(DictionaryErrors, BadSetValue) {
    Dictionary d("out");
    EXPECT_EQ(errorOf([&] { d.set("a", "1; b 2"); }),
              "out: a: invalid value '1; b 2': ';' is not allowed in a value");
    EXPECT_EQ(errorOf([&] { d.set("a", "(1 2"); }),
              "out: a: invalid value '(1 2': unbalanced brackets");
    EXPECT_EQ(errorOf([&] { d.set("a", "$x"); }),
              "out: a: invalid value '$x': macros and directives are not allowed here");
}

// ---------------------------------------------------------------- writing

TEST(DictionaryWrite, RoundTrip) {
    Dictionary inner("x");
    inner.set("type", "fixedValue");
    inner.set("value", "(0.36 0)");
    Dictionary d("system/controlDict");
    d.set("endTime", "0.5");
    d.set("writeControl", "adjustableRunTime");
    d.set("title", "\"a \\\"quoted\\\" title\"");
    d.set("sections", "3(0.1 0.2 0.3)");
    d.set("probes", "((0.1 0) (0.5 0))");
    d.set("nu", "[0 2 -1 0 0 0 0] 1e-06");
    d.set("flag", "on");
    d.set("odd key", "1");
    d.setDict("inlet", inner);
    d.set("endTime", "0.75"); // replaced in place
    const std::string text = foamFileHeader("ascii", "dictionary", "system", "controlDict") +
                             d.toString();
    const Dictionary r = Dictionary::parse(text, "roundTrip");
    EXPECT_EQ(r.keys(), d.keys());
    EXPECT_EQ(r.keys().front(), "endTime");
    EXPECT_DOUBLE_EQ(r.get<double>("endTime"), 0.75);
    EXPECT_EQ(r.get<std::string>("writeControl"), "adjustableRunTime");
    EXPECT_EQ(r.get<std::string>("title"), "a \"quoted\" title");
    EXPECT_EQ(r.get<std::vector<double>>("sections"), (std::vector<double>{0.1, 0.2, 0.3}));
    EXPECT_DOUBLE_EQ(r.get<std::vector<Vector2>>("probes")[1].x(), 0.5);
    EXPECT_DOUBLE_EQ(r.get<double>("nu"), 1e-6);
    EXPECT_TRUE(r.get<bool>("flag"));
    EXPECT_EQ(r.get<int>("odd key"), 1);
    EXPECT_EQ(r.subDict("inlet").get<std::string>("type"), "fixedValue");
    EXPECT_DOUBLE_EQ(r.subDict("inlet").get<Vector2>("value").x(), 0.36);
    EXPECT_EQ(r.subDict("FoamFile").get<std::string>("class"), "dictionary");
    EXPECT_EQ(r.subDict("FoamFile").get<std::string>("location"), "system");
    EXPECT_EQ(r.toString(), d.toString());

    // A parsed dictionary written and read again gives the same values.
    const Dictionary c = Dictionary::read(dataDir / "controlDict");
    const Dictionary c2 = Dictionary::parse(c.toString(), "again");
    EXPECT_EQ(c2.keys(), c.keys());
    for (const std::string& k : c.keys()) {
        EXPECT_EQ(c2.raw(k), c.raw(k)) << k;
    }
    EXPECT_EQ(d.toString(1).substr(0, 4), "    ");
}

TEST(DictionaryWrite, ReadableByFoamDictionary) {
    if (!fs::exists("/usr/bin/foamDictionary")) {
        GTEST_SKIP() << "OpenFOAM's foamDictionary is not installed";
    }
    Dictionary inner("x");
    inner.set("depth", "0.01");
    Dictionary d("system/testDict");
    d.set("endTime", "0.5");
    d.set("title", "\"a \\\"quoted\\\" title\"");
    d.set("probes", "2((0.1 0) (0.5 0))");
    d.set("nu", "[0 2 -1 0 0 0 0] 1e-06");
    d.setDict("inlet", inner);
    const fs::path dir = fs::temp_directory_path() / ("wcsphDictTest" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "testDict";
    {
        std::ofstream out(file);
        out << foamFileHeader("ascii", "dictionary", "system", "testDict") << d.toString();
    }
    const std::string run = "WM_PROJECT_DIR=/usr/share/openfoam foamDictionary -expand " +
                            file.string() + " > " + (dir / "out").string() + " 2>&1";
    const int rc = std::system(run.c_str());
    std::ifstream in(dir / "out");
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(rc, 0) << log;
    // foamDictionary's expanded output is again OpenFOAM syntax: read it back.
    const Dictionary back = Dictionary::parse(log, "foamDictionary output");
    EXPECT_DOUBLE_EQ(back.get<double>("endTime"), 0.5);
    EXPECT_EQ(back.get<std::string>("title"), "a \"quoted\" title");
    EXPECT_DOUBLE_EQ(back.subDict("inlet").get<double>("depth"), 0.01);
    EXPECT_DOUBLE_EQ(back.get<std::vector<Vector2>>("probes")[1].x(), 0.5);
    fs::remove_all(dir);
}

// ---------------------------------------------------------------- issue 13: files, bytes, includes

TEST(DictionaryIssue13, NonRegularFilesAreRefusedWithoutBlocking) {
    const fs::path dir = fs::temp_directory_path() / ("wcsph-dict13-" + std::to_string(getpid()));
    fs::create_directories(dir / "system");
    const fs::path fifo = dir / "system" / "controlDict";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(errorOf([&] { Dictionary::read(fifo); }),
              fifo.string() + ": not a regular file (a named pipe)");
    EXPECT_EQ(errorOf([] { Dictionary::read("/dev/zero"); }),
              "/dev/zero: not a regular file (a character device)");
    fs::remove_all(dir);
}

TEST(DictionaryIssue13, OddBytesAreNamedNotPrinted) {
    EXPECT_EQ(parseError("\xEF\xBB\xBF" "a 1;\n"),
              "f:1: byte-order mark (U+FEFF) at the start of the file: save it as UTF-8 "
              "without BOM (or plain ASCII)");
    const std::string nbsp = parseError("dx\xC2\xA0" "0.01;\n");
    EXPECT_EQ(nbsp.rfind("f:1: U+00A0 no-break space after 'dx'", 0), 0u) << nbsp;
    const std::string before = parseError("dx \xC2\xA0" "0.01;\n");
    EXPECT_NE(before.find("U+00A0 no-break space before '0.01'"), std::string::npos) << before;
    const std::string bad = parseError("a b\xFF;\n");
    EXPECT_NE(bad.find("byte 0xff (not UTF-8 text) after 'b'"), std::string::npos) << bad;
    EXPECT_EQ(bad.find('\xFF'), std::string::npos);
    // UTF-8 in strings and comments is text.
    EXPECT_EQ(parseError("// caf\xC3\xA9\ntitle \"caf\xC3\xA9\";\n"), "<no error>");
}

TEST(DictionaryIssue13, IncludesAreConfinedToTheCase) {
    const fs::path root = fs::temp_directory_path() / ("wcsph-inc13-" + std::to_string(getpid()));
    fs::create_directories(root / "case" / "system");
    fs::create_directories(root / "outside");
    std::ofstream(root / "outside" / "secret") << "SECRET-LINE\n";
    std::ofstream(root / "case" / "system" / "inc") << "b 2;\n";
    const std::string file = (root / "case" / "system" / "controlDict").string();
    EXPECT_EQ(Dictionary::parse("#include \"inc\"\na 1;\n", file).get<int>("b"), 2);
    for (const std::string& inc : {std::string("../../outside/secret"),
                                   (root / "outside" / "secret").string(),
                                   std::string("/etc/passwd")}) {
        const std::string e = errorOf([&] { Dictionary::parse("#include \"" + inc + "\"\n", file); });
        EXPECT_NE(e.find(":1: #include \"" + inc + "\": outside the case"), std::string::npos) << e;
        EXPECT_EQ(e.find("SECRET-LINE"), std::string::npos);
    }
    ::setenv("WCSPH_TEST_SECRET", "ENV-SECRET", 1);
    const std::string env = errorOf([&] { Dictionary::parse("#include \"$WCSPH_TEST_SECRET\"\n", file); });
    EXPECT_NE(env.find("#include \"$WCSPH_TEST_SECRET\": environment variables are not expanded"),
              std::string::npos) << env;
    EXPECT_EQ(env.find("ENV-SECRET"), std::string::npos);
    // Opted in: the file is read, and an error inside it names file and line only.
    ::setenv("WCSPH_ALLOW_OUTSIDE_INCLUDES", "1", 1);
    const std::string in = errorOf([&] { Dictionary::parse("#include \"../../outside/secret\"\n", file); });
    EXPECT_NE(in.find("secret:1: error in a file outside the case"), std::string::npos) << in;
    EXPECT_EQ(in.find("SECRET-LINE"), std::string::npos) << in;
    ::unsetenv("WCSPH_ALLOW_OUTSIDE_INCLUDES");
    ::unsetenv("WCSPH_TEST_SECRET");
    fs::remove_all(root);
}
