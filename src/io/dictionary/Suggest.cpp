/// \file Suggest.cpp
/// \brief "Did you mean" suggestions: edit distance and the closest candidate.

#include "io/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

namespace wcsph::io {

namespace {

std::string lower(const std::string& s) {
    std::string out = s;
    for (char& c : out) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

/// Smallest edit distance between 'word' and any substring of 'text' (semi-global
/// alignment): finds "gausian" inside "renormalisedgaussian".
std::size_t substringDistance(const std::string& word, const std::string& text) {
    const std::size_t n = word.size();
    const std::size_t m = text.size();
    std::vector<std::size_t> prev(m + 1, 0), cur(m + 1, 0);
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t sub = prev[j - 1] + (word[i - 1] == text[j - 1] ? 0 : 1);
            cur[j] = std::min({sub, prev[j] + 1, cur[j - 1] + 1});
        }
        std::swap(prev, cur);
    }
    return *std::min_element(prev.begin(), prev.end());
}

} // namespace

std::size_t editDistance(const std::string& a, const std::string& b) {
    // Optimal string alignment: insertions, deletions, substitutions and transpositions of
    // neighbours ("endTmie" is one edit from "endTime").
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i) {
        d[i][0] = i;
    }
    for (std::size_t j = 0; j <= m; ++j) {
        d[0][j] = j;
    }
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    if (word.empty() || word.size() > 256) {
        return "";
    }
    const std::string w = lower(word);
    // Close as a whole word (case-insensitive): at most 3 edits, and at most half the word,
    // so that a two-letter typo does not "match" every other two-letter key.
    const std::size_t limit = std::max<std::size_t>(1, std::min<std::size_t>(3, w.size() / 2));
    std::string best;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    for (const std::string& c : candidates) {
        const std::size_t d = editDistance(w, lower(c));
        if (d <= limit && d < bestDistance) {
            best = c;
            bestDistance = d;
        }
    }
    if (!best.empty()) {
        return best;
    }
    // Close to a part of a longer name ("gausian" -> "renormalisedGaussian").
    if (w.size() < 4) {
        return "";
    }
    const std::size_t partLimit = std::max<std::size_t>(1, w.size() / 4);
    for (const std::string& c : candidates) {
        if (c.size() <= w.size() || c.size() > 256) {
            continue;
        }
        const std::size_t d = substringDistance(w, lower(c));
        if (d <= partLimit && d < bestDistance) {
            best = c;
            bestDistance = d;
        }
    }
    return best;
}

} // namespace wcsph::io
