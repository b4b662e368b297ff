/// \file DictionaryWrite.cpp
/// \brief Building dictionaries (set, setDict) and writing them in OpenFOAM's layout.

#include "io/dictionary/DictionaryImpl.hpp"

#include <algorithm>

namespace wcsph::io {

using detail::Tree;

namespace {

std::string keyText(const std::string& key) {
    return detail::isPlainWord(key) ? key : detail::quoteString(key);
}

/// A keyword the tree can hold: not empty, no control character (see detail::childPath).
void checkKey(const std::string& file, const std::string& key) {
    if (key.empty()) {
        throw InputError(file, 0, "", "empty keyword");
    }
    for (char c : key) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            throw InputError(file, 0, "", "control character in keyword '" + key + "'");
        }
    }
}

} // namespace

void detail::writeTree(const Tree& tree, int indent, bool top, std::string& out) {
    const std::string pad(static_cast<std::size_t>(std::max(indent, 0)) * 4, ' ');
    // A blank line between a sub-dictionary and the next entry written (not after the last
    // one, even when a FoamFile header that is not written follows: found by the fuzzer,
    // test/fuzz/regressions/dictionary/headerLast).
    bool afterDict = false;
    for (const auto& [key, node] : tree) {
        if (top && key == "FoamFile") {
            continue;
        }
        if (afterDict) {
            out += "\n";
        }
        const std::string k = keyText(key);
        afterDict = node.data().isDict;
        if (node.data().isDict) {
            out += pad + k + "\n" + pad + "{\n";
            writeTree(node, indent + 1, false, out);
            out += pad + "}\n";
            continue;
        }
        const std::vector<detail::Token>& tokens = node.data().tokens;
        out += pad + k;
        if (!tokens.empty()) {
            // OpenFOAM's layout: values start in column 16 (or one space after a long key).
            out += std::string(k.size() < 15 ? 16 - k.size() : 1, ' ');
            out += detail::joinTokens(tokens, 0, tokens.size());
        }
        out += ";\n";
    }
}

void Dictionary::set(const std::string& key, const std::string& value) {
    checkKey(impl_->file, key);
    Tree node;
    node.data().tokens = detail::parseValueText(value, impl_->file, key);
    node.data().file = impl_->file;
    impl_->subCache.erase(key);
    detail::putChild(impl_->tree, key, std::move(node));
}

void Dictionary::setDict(const std::string& key, const Dictionary& dict) {
    checkKey(impl_->file, key);
    Tree node = dict.impl_->tree;
    node.data().isDict = true;
    node.data().tokens.clear();
    node.data().line = 0;
    node.data().file = impl_->file;
    impl_->subCache.erase(key);
    detail::putChild(impl_->tree, key, std::move(node));
}

std::string Dictionary::toString(int indent) const {
    std::string out;
    detail::writeTree(impl_->tree, indent, impl_->scope.empty(), out);
    return out;
}

} // namespace wcsph::io
