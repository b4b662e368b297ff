#pragma once
/// \file Parser.hpp
/// \brief The recursive-descent parser of OpenFOAM dictionary syntax (internal).
///
/// Parser.cpp reads entries, values and lists; Macros.cpp expands $macros and merges
/// `$sub;`; Directives.cpp handles #include, #remove and the other '#' lines.

#include "io/dictionary/DictionaryImpl.hpp"
#include "io/dictionary/Lexer.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcsph::io::detail {

/// The dictionaries open around the entry being read, outermost first (macro look-up).
using Scopes = std::vector<const Tree*>;

/// State shared by the parser of a file and the parsers of the files it includes.
struct Context {
    std::size_t tokens = 0;
    std::vector<std::filesystem::path> includeStack;
    std::filesystem::path caseDir;
};

/// The context of reading 'fileName': its case folder (for <case>, <system>, <constant>)
/// and the start of the include stack.
Context makeContext(const std::string& fileName);

class Parser {
public:
    /// includeDepth: nesting depth of the scope an included file is read into (-1: not included).
    Parser(Context& ctx, Lexer& lex, int includeDepth)
        : ctx_(ctx), lex_(lex), file_(lex.fileName()), includeDepth_(includeDepth) {}

    /// Entries up to the end of input (closeLine == 0) or up to the '}' opened on closeLine.
    /// After that '}' nothing more is read from the lexer.
    void parseEntries(Tree& dict, Scopes& scopes, int depth, int closeLine,
                      const std::string& openKey);

private:
    [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
        throw InputError(file_, line, key, message);
    }

    // Parser.cpp: keywords, values, lists, dimensions.
    void checkDuplicate(const Tree& dict, const Token& key) const;
    void readSubDict(Tree& dict, Scopes& scopes, int depth, const Token& key);
    std::vector<Token> readValue(const Token& key, int depth);
    void readList(std::vector<Token>& out, const std::string& key, int depth);
    void readDimensions(std::vector<Token>& out, const std::string& key);
    /// Copies of deep sub-dictionaries must not nest deeper than the parser reads.
    void checkDepth(int depth, int line, const std::string& key) const;
    /// Count n more tokens against maxExpandedTokens.
    void charge(std::size_t n, int line, const std::string& key);

    // Macros.cpp: $name in values, `key $sub;` copies and `$sub;` merges.
    std::vector<Token> expand(const std::vector<Token>& raw, const Scopes& scopes,
                              const std::string& key);
    bool copyDict(Tree& dict, const Scopes& scopes, int depth, const Token& key,
                  const std::vector<Token>& raw);
    void mergeDict(Tree& dict, const Scopes& scopes, int depth);

    // Directives.cpp: #include and friends, #remove, #inputMode.
    void directive(Tree& dict, Scopes& scopes, int depth);
    void include(Tree& dict, Scopes& scopes, int depth, const Token& dir);
    std::filesystem::path includePath(const Token& dir, const std::string& name) const;
    /// 'path' lies in the case folder (after resolving '..' and links).
    bool insideCase(const std::filesystem::path& path) const;
    /// Refuse an include outside the case and the project's etc/ folders, naming it as
    /// written (see Directives.cpp).
    void checkConfined(const Token& dir, const std::string& name,
                       const std::filesystem::path& path) const;
    void remove(Tree& dict, const Token& dir);

    Context& ctx_;
    Lexer& lex_;
    std::string file_;
    int includeDepth_;
};

/// The etc/ folders #includeEtc searches, in order: $WCSPH_PROJECT_DIR/etc,
/// $WM_PROJECT_DIR/etc, then the etc/ of the project the executable belongs to.
std::vector<std::filesystem::path> projectEtcDirs();

/// Levels of dictionary nesting below 'tree' (0 for a primitive entry).
int treeDepth(const Tree& tree);
/// Tokens held by 'tree' and its entries (each node counts one), for maxExpandedTokens.
std::size_t countTokens(const Tree& tree);

} // namespace wcsph::io::detail
