#pragma once
/// \file DictionaryImpl.hpp
/// \brief Storage behind Dictionary (internal): a Boost property_tree whose node data is the
/// entry's tokens together with the file and line it came from.

#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/Token.hpp"

#include <boost/property_tree/ptree.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace wcsph::io {

namespace detail {

/// Data of one tree node. A dictionary node has isDict set and its entries as children; a
/// primitive entry has its value tokens (macros already expanded) and no children.
struct Entry {
    bool isDict = false;
    std::vector<Token> tokens;
    std::string file;
    int line = 0;
    /// Came from a `$dict;` merge: a later explicit entry may override it without a
    /// duplicate-keyword error (the usual "inherit, then override" idiom).
    bool inherited = false;
};

using Tree = boost::property_tree::basic_ptree<std::string, Entry>;

/// The path of a direct child. Keys are never split: a '.' is part of a keyword
/// ("walls.bottom" is no path), and no keyword holds '\0' (the lexer rejects control
/// characters, Dictionary::set rejects them in keys).
inline Tree::path_type childPath(const std::string& key) { return Tree::path_type(key, '\0'); }

/// Child node named key, or nullptr.
inline const Tree* findChild(const Tree& tree, const std::string& key) {
    const auto it = tree.find(key);
    return it == tree.not_found() ? nullptr : &it->second;
}
inline Tree* findChild(Tree& tree, const std::string& key) {
    const auto it = tree.find(key);
    return it == tree.not_found() ? nullptr : &it->second;
}

/// Put 'node' under 'key' (non-empty): an entry of that name is replaced in place (an
/// override keeps its position), else it is appended. put_child places an empty node and
/// the content is swapped in, so a large sub-dictionary is not copied.
inline void putChild(Tree& tree, const std::string& key, Tree&& node) {
    tree.put_child(childPath(key), Tree()).swap(node);
}

/// Parse text into 'root' (whose data must already hold the file name). Expands macros,
/// follows #include. Throws InputError.
void parseInto(Tree& root, const std::string& text, const std::string& fileName);

/// Append the OpenFOAM text of tree's entries to 'out', indented by 'indent' levels ('top':
/// the FoamFile header is left out).
void writeTree(const Tree& tree, int indent, bool top, std::string& out);

/// Parse the text of a single value (for Dictionary::set); throws InputError naming 'key'.
std::vector<Token> parseValueText(const std::string& text, const std::string& fileName,
                                  const std::string& key);

/// Read a whole file; false if it cannot be opened. Throws InputError (named by 'file',
/// 'line', 'key') when it is larger than maxFileSize.
bool readFileText(const std::string& path, std::string& text, const std::string& file,
                  int line, const std::string& key);
inline constexpr std::size_t maxFileSize = 64u << 20;

/// Nesting limits: deeper input is rejected with a clear error (protects the stack).
inline constexpr int maxNestingDepth = 256;
inline constexpr int maxIncludeDepth = 32;
/// Upper bound on tokens produced by macro expansion and merges in one read.
inline constexpr std::size_t maxExpandedTokens = 1000000;

} // namespace detail

class DictionaryImpl {
public:
    std::string file;
    std::string scope;
    int line = 0;
    detail::Tree tree;
    /// Sub-dictionaries handed out by subDict(), built on first use.
    mutable std::map<std::string, std::unique_ptr<Dictionary>> subCache;

    DictionaryImpl() = default;
    DictionaryImpl(const DictionaryImpl& o)
        : file(o.file), scope(o.scope), line(o.line), tree(o.tree) {}
};

} // namespace wcsph::io
