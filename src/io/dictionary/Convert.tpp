#pragma once
/// \file Convert.tpp
/// \brief The typed conversions that are templates (internal): included by Dictionary.cpp,
/// whose explicit instantiations of get<T> are the one list of supported types.

#include "io/dictionary/Convert.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <type_traits>

namespace wcsph::io::detail {

template <class T>
constexpr const char* scalarWhat() {
    if constexpr (std::is_same_v<T, bool>) {
        return "a switch (on/off, yes/no, true/false, y/n, t/f, none)";
    } else if constexpr (std::is_floating_point_v<T>) {
        return "a number";
    } else if constexpr (std::is_unsigned_v<T>) {
        return "a non-negative integer";
    } else {
        return "an integer";
    }
}

/// Convert one token; returns the error message or "".
template <class T>
std::string scalarFromToken(const Token& t, T& out) {
    const std::string what = std::string("expected ") + scalarWhat<T>() + ", found ";
    if (t.type != TokenType::Word) {
        return what + t.quoted();
    }
    if constexpr (std::is_same_v<T, bool>) {
        static const char* const yes[] = {"on", "yes", "true", "y", "t"};
        static const char* const no[] = {"off", "no", "false", "n", "f", "none"};
        for (const char* w : yes) {
            if (t.text == w) {
                out = true;
                return "";
            }
        }
        for (const char* w : no) {
            if (t.text == w) {
                out = false;
                return "";
            }
        }
        return what + t.quoted();
    } else if constexpr (std::is_floating_point_v<T>) {
        const std::string s = strip(t.text);
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec == std::errc::invalid_argument || ptr != s.data() + s.size() ||
            (ec == std::errc() && !std::isfinite(v))) {
            return what + t.quoted();
        }
        if (ec == std::errc::result_out_of_range) {
            // Underflow to a denormal or zero is harmless; overflow is an error.
            v = std::strtod(s.c_str(), nullptr);
            if (!std::isfinite(v)) {
                return "number out of range: " + t.quoted();
            }
        }
        if (std::abs(v) > static_cast<double>(std::numeric_limits<T>::max())) {
            return "number out of range: " + t.quoted();
        }
        out = static_cast<T>(v);
        return "";
    } else {
        const std::string s = strip(t.text);
        long long v = 0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec == std::errc::invalid_argument || ptr != s.data() + s.size()) {
            return what + t.quoted();
        }
        if (ec == std::errc::result_out_of_range) {
            return "integer out of range: " + t.quoted();
        }
        if constexpr (std::is_unsigned_v<T>) {
            if (v < 0) {
                return what + t.quoted();
            }
            if (static_cast<unsigned long long>(v) > std::numeric_limits<T>::max()) {
                return "integer out of range: " + t.quoted();
            }
        } else {
            if (v < static_cast<long long>(std::numeric_limits<T>::min()) ||
                v > static_cast<long long>(std::numeric_limits<T>::max())) {
                return "integer out of range: " + t.quoted();
            }
        }
        out = static_cast<T>(v);
        return "";
    }
}

template <class E>
std::string elementFromItem(const std::vector<Token>& tokens, const Item& item, E& out) {
    if constexpr (std::is_same_v<E, Vector2>) {
        return vectorFromItem(tokens, item, out);
    } else {
        if (item.end - item.begin != 1) {
            if constexpr (std::is_same_v<E, std::string>) {
                return "expected a word or a quoted string, found " + found(tokens, item);
            } else {
                return std::string("expected ") + scalarWhat<E>() + ", found " +
                       found(tokens, item);
            }
        }
        if constexpr (std::is_same_v<E, std::string>) {
            return stringFromToken(tokens[item.begin], out);
        } else {
            return scalarFromToken(tokens[item.begin], out);
        }
    }
}

template <class T>
struct IsVector : std::false_type {};
template <class E>
struct IsVector<std::vector<E>> : std::true_type {};

template <class T>
std::string convert(const std::vector<Token>& tokens, T& out) {
    const std::vector<Item> items = splitItems(tokens, 0, tokens.size());
    if constexpr (IsVector<T>::value) {
        using E = typename T::value_type;
        if (items.size() != 1 || !items[0].isList) {
            return "expected a list ( ... ) or N( ... ), found " + foundAll(tokens);
        }
        std::vector<Item> elems;
        if (std::string e = listElements(tokens, items[0], elems); !e.empty()) {
            return e;
        }
        T result;
        result.reserve(elems.size());
        for (std::size_t k = 0; k < elems.size(); ++k) {
            E value{};
            if (std::string e = elementFromItem(tokens, elems[k], value); !e.empty()) {
                return e + " (element " + std::to_string(k + 1) + " of the list)";
            }
            result.push_back(value);
        }
        out = std::move(result);
        return "";
    } else if constexpr (std::is_same_v<T, Vector2>) {
        if (items.size() != 1) {
            return "expected a 2D vector (x y) or (x y 0), found " + foundAll(tokens);
        }
        return vectorFromItem(tokens, items[0], out);
    } else {
        // One token, or a dimensioned value ([0 2 -1 0 0 0 0] 1e-06, or the older
        // "nu [0 2 -1 0 0 0 0] 1e-06"): the number is the last item.
        const Item* pick = nullptr;
        if (items.size() == 1 && items[0].end - items[0].begin == 1) {
            pick = &items[0];
        } else if (items.size() >= 2 && items.size() <= 3 &&
                   items.back().end - items.back().begin == 1 && items[items.size() - 2].isDims &&
                   (items.size() == 2 || items[0].end - items[0].begin == 1)) {
            pick = &items.back();
        }
        if constexpr (std::is_same_v<T, std::string>) {
            if (!pick || items.size() != 1) {
                return "expected a word or a quoted string, found " + foundAll(tokens);
            }
            return stringFromToken(tokens[pick->begin], out);
        } else {
            if (!pick) {
                return std::string("expected ") + scalarWhat<T>() + ", found " + foundAll(tokens);
            }
            return scalarFromToken(tokens[pick->begin], out);
        }
    }
}

} // namespace wcsph::io::detail
