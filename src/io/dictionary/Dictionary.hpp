#pragma once
/// \file Dictionary.hpp
/// \brief OpenFOAM-syntax dictionaries with a typed API that remembers file and line.
///
/// API contract (used by every application; keep it stable):
///   auto d = Dictionary::read("case/system/controlDict");      // throws InputError
///   double t = d.get<double>("endTime");
///   int p    = d.getOrDefault<int>("writePrecision", 6);
///   std::string w = d.get<std::string>("writeControl");          // a word or a "string"
///   bool b   = d.get<bool>("runTimeModifiable");                  // on/off yes/no true/false
///   Vector2 U = d.get<Vector2>("U1");                             // (0.36 0) or (0.36 0 0)
///   auto xs  = d.get<std::vector<double>>("sections");            // (0.1 0.2) or 2(0.1 0.2)
///   const Dictionary& s = d.subDict("inlet");
///   d.checkKeys({"endTime", ...});          // unknown key -> error with "did you mean ..."
///   d.checkChoice("writeControl", {"adjustableRunTime","runTime","timeStep"});
///   throw d.error("endTime", "must be greater than startTime");   // file:line: endTime: ...
/// Errors are wcsph::InputError "file:line: keyword: message", e.g.
///   system/controlDict:12: endTime: expected a number, found 'abc'
///
/// Syntax (OpenFOAM's, with two deliberate differences marked [strict]):
///   - `keyword value;`, `keyword { ... }`, `//` and `/* */` comments, banner comments; the
///     FoamFile header is kept (subDict("FoamFile")) but not listed by keys()/checkKeys().
///   - Keywords are words or "quoted strings" (quoted regex keys are stored as plain keys and
///     never matched as patterns). Words starting with a letter may hold balanced
///     parentheses (div(phi,U)).
///   - Values: words and numbers, "strings" (escapes \" and \\; a string ends on its line),
///     lists ( ... ) with an optional size N( ... ), nested lists ((0.1 0) (0.5 0)), list
///     elements in { }, dimensions [0 2 -1 0 0 0 0], verbatim #{ ... #} blocks.
///   - Macros, expanded while reading from the entries read so far: $name (searched from the
///     current scope outwards), $sub.name, $sub/name, ${sub/name}, $..name (parent scope,
///     one more '.' per level up), $:name or $/name (top level); `key $sub;` copies a
///     sub-dictionary; `$sub;` merges its entries into the current scope, and later entries
///     may override merged ones.
///   - Directives: #include "file" (relative to the including file; $VAR, <case>,
///     <system>, <constant> expanded; missing or recursive includes are errors),
///     #sinclude / #includeIfPresent (silent when missing), #includeEtc / #sincludeEtc
///     (searched in $WCSPH_PROJECT_DIR/etc, then $WM_PROJECT_DIR/etc), #includeFunc lines
///     ignored, #inputMode ignored, #remove key or #remove (k1 k2). Others (#calc, #eval,
///     #codeStream ...) are errors.
///   - Value rule [strict]: a value is a sequence of items, each a token, a list (with its
///     size prefix) or a [dimension set]. Every item must start on the line where the
///     previous item, or the keyword, ends; only a list or its size prefix may start on a
///     later line (as OpenFOAM writes long lists). So `a 1\nb 2;` is the error
///     "a: missing ';' after value (found 'b' on line 2)" where OpenFOAM would silently
///     read a = "1 b 2". Several items on one line (`Gauss linear`, `uniform 0`) are kept;
///     the typed getters accept one token, one list, or a dimensioned value
///     ([dims] number, or name [dims] number: get<double> takes the number).
///   - Duplicate keywords [strict] are errors ("duplicate keyword 'endTime' (first defined
///     on line 2)") where OpenFOAM keeps the last one; only entries that came from a `$sub;`
///     merge may be overridden.
///   - A ';' right after a closing '}' is tolerated; other stray ';', ')' or '}' are errors.
///   - Control characters (other than tab, CR, form feed) are errors outside comments and
///     #{ #} blocks, in files and in text given to parse() alike.
///   - Limits: nesting of { } and ( ) deeper than 256 levels, #include deeper than 32 files
///     more than 1e6 tokens after macro expansion and files over 64 MiB are errors (protects
///     against stack exhaustion, exponential macro growth and reading a device by mistake).
/// Typed access: numbers are plain decimal/scientific (a leading '+' allowed, NaN/Inf
/// rejected); integers reject fractions; switches are on/off yes/no true/false y/n t/f none
/// (lower case, as OpenFOAM); Vector2 is (x y) or (x y 0) (a non-zero z is an error).
/// Sub-dictionaries returned by subDict() are owned by the parent and stay valid until the
/// parent is modified by set()/setDict() with the same key, or destroyed. They are built on
/// first use, so concurrent subDict() calls on one object from several threads are not safe.
/// Copies are deep (a copy never shares entries with its source).

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wcsph::io {

class DictionaryImpl;

class Dictionary {
public:
    /// An empty dictionary attached to a (possibly virtual) file name.
    explicit Dictionary(std::string fileName = "<none>");
    Dictionary(const Dictionary&);
    Dictionary& operator=(const Dictionary&);
    Dictionary(Dictionary&&) noexcept;
    Dictionary& operator=(Dictionary&&) noexcept;
    ~Dictionary();

    /// Parse a file (FoamFile header, comments, #include, $macros expanded).
    static Dictionary read(const std::filesystem::path& file);
    /// Parse text; fileName is used in error messages and to resolve #include.
    static Dictionary parse(const std::string& text, const std::string& fileName);

    /// Parse only the FoamFile header at the start of 'text', for files whose body is not a
    /// dictionary (field files): the same lexer and parser, stopped at the header's closing
    /// '}' (nothing after it is read). Returns the header's entries (scope "FoamFile");
    /// 'bodyOffset' is set to the offset just after the '}'. Throws InputError, e.g.
    /// "0/particles/rho:10: missing FoamFile header (found '186')".
    static Dictionary parseHeader(const std::string& text, const std::string& fileName,
                                  std::size_t& bodyOffset);

    /// File the dictionary (or sub-dictionary) was read from, as given to read().
    const std::string& fileName() const;
    /// Scope of a sub-dictionary, e.g. "inlet" or "walls.bottom"; empty at top level.
    const std::string& scope() const;

    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    /// Keys in file order (the FoamFile header is not included).
    std::vector<std::string> keys() const;
    /// Line of the entry, or of the dictionary start when the key is absent.
    int line(const std::string& key) const;
    /// The raw tokens of an entry joined by single spaces (e.g. "(0.36 0)").
    std::string raw(const std::string& key) const;

    /// Typed access. Supported T: double, float, int, long, long long (Label), unsigned,
    /// std::size_t, bool, std::string, Vector2, std::vector<double>, std::vector<int>,
    /// std::vector<Label>, std::vector<std::string>, std::vector<Vector2>.
    /// Missing key: "file:line: key: keyword not found in dictionary 'scope'" (the line of the
    /// sub-dictionary); at the top level "file: key: keyword not found in top-level dictionary".
    template <class T> T get(const std::string& key) const;
    template <class T> T getOrDefault(const std::string& key, const T& deflt) const;
    /// getOrDefault("writeFormat", "ascii") without spelling out std::string.
    std::string getOrDefault(const std::string& key, const char* deflt) const;

    const Dictionary& subDict(const std::string& key) const;
    /// Sub-dictionary if present, else an empty one (same file name and scope).
    Dictionary subDictOrEmpty(const std::string& key) const;

    /// Reject keys not in 'allowed', suggesting the closest allowed one.
    void checkKeys(const std::vector<std::string>& allowed) const;
    /// get<std::string>(key), checked against the valid words (listed in the error).
    std::string getChoice(const std::string& key, const std::vector<std::string>& valid) const;
    std::string getChoiceOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                   const std::string& deflt) const;

    /// An InputError located at the entry 'key' (or at the dictionary if absent).
    InputError error(const std::string& key, const std::string& message) const;

    // ---- building and writing (for the dictionaries the tools write) ----
    /// Set (or replace) a primitive entry from its text form, e.g. set("endTime", "0.5").
    void set(const std::string& key, const std::string& value);
    /// Set (or replace) a sub-dictionary.
    void setDict(const std::string& key, const Dictionary& dict);
    /// OpenFOAM text of the entries (no FoamFile header), indented by 'indent' levels.
    std::string toString(int indent = 0) const;

private:
    std::shared_ptr<DictionaryImpl> impl_;
    friend class DictionaryImpl;
};

/// Text of a FoamFile header block plus banner, for files the tools write.
/// format: "ascii" or "binary"; cls: e.g. "dictionary", "vectorField";
/// location: e.g. "\"0.1/particles\""; object: file name; arch: e.g. "LSB;label=64;scalar=64"
/// (written after format when not empty, as OpenFOAM does for binary files).
std::string foamFileHeader(const std::string& format, const std::string& cls,
                           const std::string& location, const std::string& object,
                           const std::string& arch = "");

/// Damerau-Levenshtein-ish edit distance, used for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);
/// The closest candidate to 'word', or empty if none is reasonably close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

} // namespace wcsph::io
