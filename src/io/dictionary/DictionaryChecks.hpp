#pragma once
/// \file DictionaryChecks.hpp
/// \brief Typed reads with the range and choice checks every application needs, over the
/// public API of io::Dictionary. The error is an InputError at the entry (file:line:
/// keyword: message) with the value found, in one wording for every application:
///
///   getPositive<double>(d, "dx")              "must be positive, found -0.01"
///   getGreaterThan(d, "depth", 0.0)           "must be greater than 0, found -0.8"
///   getAtLeast(d, "nWallLayers", 1)           "must be at least 1, found 0"
///   getInRange(d, "hByDx", 0.5, 4.0)          "must be between 0.5 and 4, found 10"
///   getEnum(d, "slip", {{"free", WallSlip::freeSlip}, {"no", WallSlip::noSlip}})
///                                             "unknown value 'partial'; valid values: free no"
///
/// The ...OrDefault forms return the default, unchecked, when the key is absent. Numbers in
/// messages have 6 significant digits (showValue). NaN and infinity fail every range.

#include "io/dictionary/Dictionary.hpp"

#include <cmath>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

namespace wcsph::io {

/// A number as the messages show it: 6 significant digits, no trailing zeros ("10", "-0.8").
std::string showNumber(double v);

template <class T> std::string showValue(T v) {
    if constexpr (std::is_integral_v<T>) {
        return std::to_string(v);
    } else {
        return showNumber(static_cast<double>(v));
    }
}

/// The index of d.getChoice(key, words) in words.
std::size_t getChoiceIndex(const Dictionary& d, const std::string& key,
                           const std::vector<std::string>& words);

namespace detail {
template <class T> bool finite(T v) {
    if constexpr (std::is_floating_point_v<T>) {
        return std::isfinite(v);
    } else {
        return true;
    }
}
} // namespace detail

/// get<T>(key) > 0.
template <class T> T getPositive(const Dictionary& d, const std::string& key) {
    const T v = d.get<T>(key);
    if (!(v > 0) || !detail::finite(v)) {
        throw d.error(key, "must be positive, found " + showValue(v));
    }
    return v;
}

/// get<T>(key) > bound.
template <class T> T getGreaterThan(const Dictionary& d, const std::string& key, T bound) {
    const T v = d.get<T>(key);
    if (!(v > bound) || !detail::finite(v)) {
        throw d.error(key, "must be greater than " + showValue(bound) + ", found " +
                               showValue(v));
    }
    return v;
}

/// get<T>(key) >= least.
template <class T> T getAtLeast(const Dictionary& d, const std::string& key, T least) {
    const T v = d.get<T>(key);
    if (!(v >= least) || !detail::finite(v)) {
        throw d.error(key, "must be at least " + showValue(least) + ", found " + showValue(v));
    }
    return v;
}

/// lo <= get<T>(key) <= hi.
template <class T> T getInRange(const Dictionary& d, const std::string& key, T lo, T hi) {
    const T v = d.get<T>(key);
    if (!(v >= lo && v <= hi) || !detail::finite(v)) {
        throw d.error(key, "must be between " + showValue(lo) + " and " + showValue(hi) +
                               ", found " + showValue(v));
    }
    return v;
}

template <class T>
T getPositiveOrDefault(const Dictionary& d, const std::string& key, T deflt) {
    return d.found(key) ? getPositive<T>(d, key) : deflt;
}

template <class T>
T getGreaterThanOrDefault(const Dictionary& d, const std::string& key, T bound, T deflt) {
    return d.found(key) ? getGreaterThan<T>(d, key, bound) : deflt;
}

template <class T>
T getAtLeastOrDefault(const Dictionary& d, const std::string& key, T least, T deflt) {
    return d.found(key) ? getAtLeast<T>(d, key, least) : deflt;
}

template <class T>
T getInRangeOrDefault(const Dictionary& d, const std::string& key, T lo, T hi, T deflt) {
    return d.found(key) ? getInRange<T>(d, key, lo, hi) : deflt;
}

/// The words of a choice list, mapped to their values (in the order the error lists them).
template <class E> using Choices = std::vector<std::pair<std::string, E>>;

/// A word among 'choices' (getChoice's message lists the valid ones), as its value.
template <class E>
E getEnum(const Dictionary& d, const std::string& key, const Choices<E>& choices) {
    std::vector<std::string> words;
    for (const auto& c : choices) {
        words.push_back(c.first);
    }
    return choices[getChoiceIndex(d, key, words)].second;
}

template <class E>
E getEnumOrDefault(const Dictionary& d, const std::string& key, const Choices<E>& choices,
                   E deflt) {
    return d.found(key) ? getEnum(d, key, choices) : deflt;
}

} // namespace wcsph::io
