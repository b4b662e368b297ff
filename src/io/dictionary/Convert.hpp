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

template <class T>
std::string convert(const std::vector<Token>& tokens, T& out);

} // namespace wcsph::io::detail
