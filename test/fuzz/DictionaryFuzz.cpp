/// \file DictionaryFuzz.cpp
/// \brief libFuzzer target for the dictionary parser. Any input may be rejected with
/// wcsph::Error; anything else escaping, a crash, a hang or a leak is a bug. An accepted
/// input must also survive the writer: toString() parses back to the same text.

#include "io/dictionary/Dictionary.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

using wcsph::io::Dictionary;

namespace {

/// Walk every entry through the typed API, as the applications would.
void exercise(const Dictionary& d, int depth) {
    for (const std::string& key : d.keys()) {
        if (d.isDict(key)) {
            if (depth < 16) {
                exercise(d.subDict(key), depth + 1);
            }
            continue;
        }
        (void)d.raw(key);
        (void)d.line(key);
        try {
            (void)d.get<double>(key);
        } catch (const wcsph::Error&) {
        }
        try {
            (void)d.get<std::vector<wcsph::Vector2>>(key);
        } catch (const wcsph::Error&) {
        }
        try {
            (void)d.get<std::vector<std::string>>(key);
        } catch (const wcsph::Error&) {
        }
        try {
            (void)d.getChoice(key, {"renormalisedGaussian", "wendlandC2"});
        } catch (const wcsph::Error&) {
        }
    }
    try {
        d.checkKeys({"endTime", "startTime", "writeControl"});
    } catch (const wcsph::Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const Dictionary d = Dictionary::parse(text, "fuzz/system/fuzzDict");
        exercise(d, 0);
        const std::string written = d.toString();
        const Dictionary again = Dictionary::parse(written, "fuzz/written");
        if (again.toString() != written) {
            std::abort(); // the writer produced text that does not read back the same
        }
    } catch (const wcsph::Error&) {
        // rejected input: fine, as long as it was rejected with a message
    }
    return 0;
}
