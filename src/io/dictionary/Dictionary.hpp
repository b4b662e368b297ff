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
    /// Missing key: "file:line: key: keyword not found in dictionary 'scope'".
    template <class T> T get(const std::string& key) const;
    template <class T> T getOrDefault(const std::string& key, const T& deflt) const;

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
/// location: e.g. "\"0.1/particles\""; object: file name.
std::string foamFileHeader(const std::string& format, const std::string& cls,
                           const std::string& location, const std::string& object);

/// Damerau-Levenshtein-ish edit distance, used for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);
/// The closest candidate to 'word', or empty if none is reasonably close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

} // namespace wcsph::io
