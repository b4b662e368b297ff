#include "io/dictionary/Convert.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <type_traits>

namespace wcsph::io::detail {

namespace {

bool isOpener(const Token& t) { return t.isPunct('(') || t.isPunct('{') || t.isPunct('['); }
bool isCloser(const Token& t) { return t.isPunct(')') || t.isPunct('}') || t.isPunct(']'); }

bool isUnsignedInteger(const Token& t) {
    if (t.type != TokenType::Word || t.text.empty() || t.text.size() > 18) {
        return false;
    }
    for (char c : t.text) {
        if (c < '0' || c > '9') {
            return false;
        }
    }
    return true;
}

/// Index one past the bracket group opened at 'open'.
std::size_t closeOf(const std::vector<Token>& tokens, std::size_t open, std::size_t end) {
    int depth = 0;
    for (std::size_t i = open; i < end; ++i) {
        if (isOpener(tokens[i])) {
            ++depth;
        } else if (isCloser(tokens[i]) && --depth == 0) {
            return i + 1;
        }
    }
    return end;
}

/// 'text' in quotes. Built by appending: GCC 12 warns falsely (-Wrestrict, PR105329) on
/// "literal" + std::string temporaries at -O3.
std::string inQuotes(const std::string& text) {
    std::string s(1, '\'');
    s += text;
    s += '\'';
    return s;
}

std::string found(const std::vector<Token>& tokens, const Item& item) {
    return inQuotes(joinTokens(tokens, item.begin, item.end));
}

std::string foundAll(const std::vector<Token>& tokens) {
    if (tokens.empty()) {
        return "nothing";
    }
    return inQuotes(joinTokens(tokens, 0, tokens.size()));
}

std::string strip(const std::string& s) {
    // from_chars takes no leading '+', which OpenFOAM files do use (1e+06, +0.5).
    return !s.empty() && s[0] == '+' ? s.substr(1) : s;
}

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

std::string stringFromToken(const Token& t, std::string& out) {
    if (t.type != TokenType::Word && t.type != TokenType::String) {
        return "expected a word or a quoted string, found " + t.quoted();
    }
    out = t.text;
    return "";
}

/// Elements of the list item (checks the size prefix).
std::string listElements(const std::vector<Token>& tokens, const Item& item,
                         std::vector<Item>& elems) {
    elems = splitItems(tokens, item.open + 1, item.end - 1);
    if (item.sizePrefix >= 0 && static_cast<std::size_t>(item.sizePrefix) != elems.size()) {
        return "list size " + std::to_string(item.sizePrefix) + " does not match its " +
               std::to_string(elems.size()) + " elements in " + found(tokens, item);
    }
    return "";
}

std::string vectorFromItem(const std::vector<Token>& tokens, const Item& item, Vector2& out) {
    const std::string what = "expected a 2D vector (x y) or (x y 0), found " + found(tokens, item);
    if (!item.isList) {
        return what;
    }
    std::vector<Item> elems;
    if (std::string e = listElements(tokens, item, elems); !e.empty()) {
        return e;
    }
    if (elems.size() != 2 && elems.size() != 3) {
        return what + " (" + std::to_string(elems.size()) + " components)";
    }
    double c[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < elems.size(); ++k) {
        if (elems[k].end - elems[k].begin != 1 ||
            !scalarFromToken(tokens[elems[k].begin], c[k]).empty()) {
            return what + " (component " + std::to_string(k + 1) + " is not a number)";
        }
    }
    if (c[2] != 0.0) {
        // Silently dropping z would turn (0 0 -9.81) into zero gravity.
        return what + ": the z component must be 0 in 2D";
    }
    out = Vector2(c[0], c[1]);
    return "";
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

} // namespace

std::vector<Item> splitItems(const std::vector<Token>& tokens, std::size_t begin,
                             std::size_t end) {
    std::vector<Item> items;
    std::size_t i = begin;
    while (i < end) {
        Item item;
        item.begin = i;
        if (isUnsignedInteger(tokens[i]) && i + 1 < end && tokens[i + 1].isPunct('(')) {
            item.isList = true;
            item.sizePrefix = std::stoll(tokens[i].text);
            item.open = i + 1;
            item.end = closeOf(tokens, i + 1, end);
        } else if (isOpener(tokens[i])) {
            item.isList = tokens[i].isPunct('(');
            item.isDims = tokens[i].isPunct('[');
            item.open = i;
            item.end = closeOf(tokens, i, end);
        } else {
            item.end = i + 1;
        }
        items.push_back(item);
        i = item.end;
    }
    return items;
}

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

#define WCSPH_CONVERT(T) template std::string convert<T>(const std::vector<Token>&, T&);
WCSPH_CONVERT(double)
WCSPH_CONVERT(float)
WCSPH_CONVERT(int)
WCSPH_CONVERT(long)
WCSPH_CONVERT(long long)
WCSPH_CONVERT(unsigned)
WCSPH_CONVERT(unsigned long)
WCSPH_CONVERT(bool)
WCSPH_CONVERT(std::string)
WCSPH_CONVERT(Vector2)
WCSPH_CONVERT(std::vector<double>)
WCSPH_CONVERT(std::vector<int>)
WCSPH_CONVERT(std::vector<Label>)
WCSPH_CONVERT(std::vector<std::string>)
WCSPH_CONVERT(std::vector<Vector2>)
#undef WCSPH_CONVERT

} // namespace wcsph::io::detail
