/// \file Convert.cpp
/// \brief Splitting an entry's tokens into items, and the conversions that are no template.

#include "io/dictionary/Convert.tpp"

namespace wcsph::io::detail {

namespace {

bool isOpener(const Token& t) { return t.isPunct('(') || t.isPunct('{') || t.isPunct('['); }
bool isCloser(const Token& t) { return t.isPunct(')') || t.isPunct('}') || t.isPunct(']'); }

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

} // namespace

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

} // namespace wcsph::io::detail
