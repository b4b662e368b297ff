#pragma once
/// \file WriteOptions.hpp
/// \brief How field files are written: format, precision and the FoamFile location.
///
/// Below both io/case (Time reads writeFormat and writePrecision from the controlDict) and
/// io/fields (the writers take the options), so that neither has to include the other.

#include <string>

namespace wcsph::io {

enum class WriteFormat { ascii, binary };

/// The controlDict word of a format: "ascii" or "binary".
inline const char* writeFormatName(WriteFormat format) {
    return format == WriteFormat::binary ? "binary" : "ascii";
}

/// The format named by a controlDict word; false (and 'format' unchanged) for any other word.
inline bool writeFormatFromName(const std::string& name, WriteFormat& format) {
    if (name == "ascii" || name == "binary") {
        format = name == "binary" ? WriteFormat::binary : WriteFormat::ascii;
        return true;
    }
    return false;
}

/// Options of one field write (see io/fields/ParticleFields.hpp).
struct FieldWriteOptions {
    WriteFormat format = WriteFormat::ascii;
    int precision = 6;    ///< significant digits in ascii
    std::string location; ///< FoamFile 'location' entry, e.g. "0.1/particles"
};

} // namespace wcsph::io
