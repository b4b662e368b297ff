/// Unit tests of io/dictionary/DictionaryChecks: each check accepts its range, rejects the
/// rest with one message naming file, line, keyword and the value found, and the
/// ...OrDefault forms return the default unchecked when the key is absent.

#include "io/dictionary/DictionaryChecks.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

using namespace wcsph;
using namespace wcsph::io;

namespace {

Dictionary dict(const std::string& text) { return Dictionary::parse(text, "system/testDict"); }

/// The message of the InputError that f throws ("" if none).
template <class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

enum class Slip { free, no };

} // namespace

TEST(DictionaryChecks, ShowValue) {
    EXPECT_EQ(showValue(10.0), "10");
    EXPECT_EQ(showValue(-0.8), "-0.8");
    EXPECT_EQ(showValue(1e6), "1e+06");
    EXPECT_EQ(showValue(0.0420536123), "0.0420536");
    EXPECT_EQ(showValue(7), "7");
}

TEST(DictionaryChecks, Positive) {
    const Dictionary d = dict("a 2;\nb -7;\nc 0;\nn 3;\n");
    EXPECT_DOUBLE_EQ(getPositive<double>(d, "a"), 2);
    EXPECT_EQ(getPositive<int>(d, "n"), 3);
    EXPECT_EQ(errorOf([&] { getPositive<double>(d, "b"); }),
              "system/testDict:2: b: must be positive, found -7");
    EXPECT_EQ(errorOf([&] { getPositive<double>(d, "c"); }),
              "system/testDict:3: c: must be positive, found 0");
    // Missing: the dictionary's own message, not a range one.
    EXPECT_NE(errorOf([&] { getPositive<double>(d, "z"); }).find("keyword not found"),
              std::string::npos);
    EXPECT_DOUBLE_EQ(getPositiveOrDefault(d, "z", 0.5), 0.5);
    EXPECT_THROW(getPositiveOrDefault(d, "b", 0.5), InputError);
}

TEST(DictionaryChecks, GreaterThanAndAtLeast) {
    const Dictionary d = dict("u -0.8;\nlayers 0;\nk 4;\n");
    EXPECT_EQ(errorOf([&] { getGreaterThan(d, "u", 0.0); }),
              "system/testDict:1: u: must be greater than 0, found -0.8");
    EXPECT_DOUBLE_EQ(getGreaterThan(d, "u", -1.0), -0.8);
    EXPECT_EQ(errorOf([&] { getAtLeast(d, "layers", 1); }),
              "system/testDict:2: layers: must be at least 1, found 0");
    EXPECT_EQ(getAtLeast(d, "k", 4), 4);
    EXPECT_EQ(getAtLeastOrDefault(d, "absent", 1, 4), 4);
    EXPECT_DOUBLE_EQ(getGreaterThanOrDefault(d, "absent", 0.0, 10.0), 10);
}

TEST(DictionaryChecks, InRange) {
    const Dictionary d = dict("hByDx 10;\ndelta 0.1;\nlow 0.5;\nhigh 4;\n");
    EXPECT_EQ(errorOf([&] { getInRange(d, "hByDx", 0.5, 4.0); }),
              "system/testDict:1: hByDx: must be between 0.5 and 4, found 10");
    EXPECT_DOUBLE_EQ(getInRange(d, "delta", 0.0, 1.0), 0.1);
    // Both ends are inside.
    EXPECT_DOUBLE_EQ(getInRange(d, "low", 0.5, 4.0), 0.5);
    EXPECT_DOUBLE_EQ(getInRange(d, "high", 0.5, 4.0), 4);
    EXPECT_DOUBLE_EQ(getInRangeOrDefault(d, "absent", 0.5, 4.0, 2.0), 2);
}

TEST(DictionaryChecks, NotFiniteFailsEveryRange) {
    // An overflowing number is refused (by the reader or by the range), never returned.
    Dictionary d("system/testDict");
    d.set("x", "1e400");
    EXPECT_THROW(getPositive<double>(d, "x"), InputError);
    EXPECT_THROW(getInRange(d, "x", 0.0, std::numeric_limits<double>::max()), InputError);
}

TEST(DictionaryChecks, Enum) {
    const Dictionary d = dict("slip no;\nbad partial;\n");
    const Choices<Slip> choices = {{"free", Slip::free}, {"no", Slip::no}};
    EXPECT_EQ(getEnum(d, "slip", choices), Slip::no);
    EXPECT_EQ(getEnumOrDefault(d, "absent", choices, Slip::free), Slip::free);
    EXPECT_EQ(errorOf([&] { getEnum(d, "bad", choices); }),
              "system/testDict:2: bad: unknown value 'partial'; valid values: free no");
}
