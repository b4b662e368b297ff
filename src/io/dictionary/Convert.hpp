#pragma once
/// \file Convert.hpp
/// \brief Typed conversion of an entry's tokens (internal). Each function returns an empty
/// string on success, else the message of the error ("expected a number, found 'abc'").

#include "core/Types.hpp"
#include "io/dictionary/Token.hpp"

#include <string>
#include <vector>

namespace wcsph::io::detail {

/// A range [begin, end) of tokens: one token, or a bracketed group with an optional size prefix.
struct Item {
    std::size_t begin = 0;
    std::size_t end = 0;
    bool isList = false; ///< ( ... ), possibly with a size prefix N
    bool isDims = false; ///< [ ... ]
    long long sizePrefix = -1;
    std::size_t open = 0; ///< index of '(' when isList
};

/// Split tokens[begin, end) into items (top level only).
std::vector<Item> splitItems(const std::vector<Token>& tokens, std::size_t begin,
                             std::size_t end);

/// Convert an entry's tokens to T (the templates are in Convert.tpp).
template <class T>
std::string convert(const std::vector<Token>& tokens, T& out);

/// The tokens of an item, or of all tokens, in quotes for a message ("nothing" if none).
std::string found(const std::vector<Token>& tokens, const Item& item);
std::string foundAll(const std::vector<Token>& tokens);
/// Without a leading '+', which from_chars does not take (OpenFOAM files write 1e+06, +0.5).
std::string strip(const std::string& s);
std::string stringFromToken(const Token& t, std::string& out);
/// Elements of the list item (checks the size prefix).
std::string listElements(const std::vector<Token>& tokens, const Item& item,
                         std::vector<Item>& elems);
std::string vectorFromItem(const std::vector<Token>& tokens, const Item& item, Vector2& out);

} // namespace wcsph::io::detail
