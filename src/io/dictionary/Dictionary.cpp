/// \file Dictionary.cpp
/// \brief Reading a dictionary and the typed access to its entries.

#include "io/dictionary/Dictionary.hpp"

#include "io/dictionary/Convert.tpp"
#include "io/dictionary/DictionaryImpl.hpp"

#include <algorithm>
#include <iterator>

namespace wcsph::io {

using detail::Entry;
using detail::findChild;
using detail::Tree;

namespace {

std::string notFound(const DictionaryImpl& impl) {
    return impl.scope.empty() ? "keyword not found in top-level dictionary"
                              : "keyword not found in dictionary '" + impl.scope + "'";
}

/// The FoamFile header is kept at the top level but is not one of the user's entries.
bool isHeader(const DictionaryImpl& impl, const std::string& key) {
    return impl.scope.empty() && key == "FoamFile";
}

std::string joinWords(const std::vector<std::string>& words) {
    std::string s;
    for (const std::string& w : words) {
        s += (s.empty() ? "" : " ") + w;
    }
    return s;
}

} // namespace

Dictionary::Dictionary(std::string fileName) : impl_(std::make_shared<DictionaryImpl>()) {
    impl_->file = std::move(fileName);
    impl_->tree.data().isDict = true;
    impl_->tree.data().file = impl_->file;
}

Dictionary::Dictionary(const Dictionary& o) : impl_(std::make_shared<DictionaryImpl>(*o.impl_)) {}

Dictionary& Dictionary::operator=(const Dictionary& o) {
    if (this != &o) {
        impl_ = std::make_shared<DictionaryImpl>(*o.impl_);
    }
    return *this;
}

Dictionary::Dictionary(Dictionary&&) noexcept = default;
Dictionary& Dictionary::operator=(Dictionary&&) noexcept = default;
Dictionary::~Dictionary() = default;

Dictionary Dictionary::read(const std::filesystem::path& file) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw InputError(file.string(), 0, "", "is a directory, expected a dictionary file");
    }
    std::string text;
    if (!detail::readFileText(file.string(), text, file.string(), 0, "")) {
        throw InputError(file.string(), 0, "", "cannot open file");
    }
    return parse(text, file.string());
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName) {
    Dictionary d(fileName);
    detail::parseInto(d.impl_->tree, text, fileName);
    return d;
}

const std::string& Dictionary::fileName() const { return impl_->file; }
const std::string& Dictionary::scope() const { return impl_->scope; }

bool Dictionary::found(const std::string& key) const {
    return findChild(impl_->tree, key) != nullptr;
}

bool Dictionary::isDict(const std::string& key) const {
    const Tree* n = findChild(impl_->tree, key);
    return n && n->data().isDict;
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    for (const auto& child : impl_->tree) {
        if (!isHeader(*impl_, child.first)) {
            out.push_back(child.first);
        }
    }
    return out;
}

int Dictionary::line(const std::string& key) const {
    const Tree* n = findChild(impl_->tree, key);
    return n ? n->data().line : impl_->line;
}

std::string Dictionary::raw(const std::string& key) const {
    const Tree* n = findChild(impl_->tree, key);
    if (!n) {
        throw error(key, notFound(*impl_));
    }
    if (n->data().isDict) {
        std::string s;
        detail::writeTree(*n, 0, false, s);
        return "{ " + s + "}";
    }
    return detail::joinTokens(n->data().tokens, 0, n->data().tokens.size());
}

InputError Dictionary::error(const std::string& key, const std::string& message) const {
    if (const Tree* n = findChild(impl_->tree, key)) {
        return InputError(n->data().file, n->data().line, key, message);
    }
    return InputError(impl_->file, impl_->line, key, message);
}

template <class T>
T Dictionary::get(const std::string& key) const {
    const Tree* n = findChild(impl_->tree, key);
    if (!n) {
        throw error(key, notFound(*impl_));
    }
    if (n->data().isDict) {
        throw error(key, "expected a value, found a sub-dictionary");
    }
    T value{};
    if (std::string e = detail::convert(n->data().tokens, value); !e.empty()) {
        throw error(key, e);
    }
    return value;
}

template <class T>
T Dictionary::getOrDefault(const std::string& key, const T& deflt) const {
    return found(key) ? get<T>(key) : deflt;
}

std::string Dictionary::getOrDefault(const std::string& key, const char* deflt) const {
    return found(key) ? get<std::string>(key) : std::string(deflt);
}

const Dictionary& Dictionary::subDict(const std::string& key) const {
    const Tree* n = findChild(impl_->tree, key);
    if (!n) {
        throw error(key, notFound(*impl_));
    }
    if (!n->data().isDict) {
        throw error(key, "expected a sub-dictionary { ... }, found '" + raw(key) + "'");
    }
    auto& slot = impl_->subCache[key];
    if (!slot) {
        auto sub = std::make_unique<Dictionary>(n->data().file);
        sub->impl_->scope = impl_->scope.empty() ? key : impl_->scope + "." + key;
        sub->impl_->line = n->data().line;
        sub->impl_->tree = *n;
        slot = std::move(sub);
    }
    return *slot;
}

Dictionary Dictionary::subDictOrEmpty(const std::string& key) const {
    if (found(key)) {
        return subDict(key);
    }
    Dictionary d(impl_->file);
    d.impl_->scope = impl_->scope.empty() ? key : impl_->scope + "." + key;
    d.impl_->line = impl_->line;
    return d;
}

void Dictionary::checkKeys(const std::vector<std::string>& allowed) const {
    for (const auto& child : impl_->tree) {
        const std::string& key = child.first;
        if (isHeader(*impl_, key) ||
            std::find(allowed.begin(), allowed.end(), key) != allowed.end()) {
            continue;
        }
        const std::string guess = closestMatch(key, allowed);
        throw error(key, guess.empty() ? "unknown keyword; valid keywords: " + joinWords(allowed)
                                       : "unknown keyword (did you mean '" + guess + "'?)");
    }
}

std::string Dictionary::getChoice(const std::string& key,
                                  const std::vector<std::string>& valid) const {
    const std::string value = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), value) != valid.end()) {
        return value;
    }
    const std::string guess = closestMatch(value, valid);
    throw error(key, "unknown value '" + value + "'; valid values: " + joinWords(valid) +
                         (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
}

std::string Dictionary::getChoiceOrDefault(const std::string& key,
                                           const std::vector<std::string>& valid,
                                           const std::string& deflt) const {
    return found(key) ? getChoice(key, valid) : deflt;
}

#define WCSPH_DICTIONARY_GET(T)                                                          \
    template T Dictionary::get<T>(const std::string&) const;                              \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&) const;
WCSPH_DICTIONARY_GET(double)
WCSPH_DICTIONARY_GET(float)
WCSPH_DICTIONARY_GET(int)
WCSPH_DICTIONARY_GET(long)
WCSPH_DICTIONARY_GET(long long)
WCSPH_DICTIONARY_GET(unsigned)
WCSPH_DICTIONARY_GET(unsigned long)
WCSPH_DICTIONARY_GET(bool)
WCSPH_DICTIONARY_GET(std::string)
WCSPH_DICTIONARY_GET(Vector2)
WCSPH_DICTIONARY_GET(std::vector<double>)
WCSPH_DICTIONARY_GET(std::vector<int>)
WCSPH_DICTIONARY_GET(std::vector<Label>)
WCSPH_DICTIONARY_GET(std::vector<std::string>)
WCSPH_DICTIONARY_GET(std::vector<Vector2>)
#undef WCSPH_DICTIONARY_GET

} // namespace wcsph::io
