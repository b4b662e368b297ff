#include "io/dictionary/DictionaryChecks.hpp"

#include <algorithm>
#include <sstream>

namespace wcsph::io {

std::string showNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::size_t getChoiceIndex(const Dictionary& d, const std::string& key,
                           const std::vector<std::string>& words) {
    const std::string w = d.getChoice(key, words);
    return static_cast<std::size_t>(std::find(words.begin(), words.end(), w) - words.begin());
}

} // namespace wcsph::io
