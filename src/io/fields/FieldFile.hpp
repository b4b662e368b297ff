#pragma once
/// \file FieldFile.hpp
/// \brief What the field readers and writers share (internal to io/fields).

#include "core/Types.hpp"

#include <filesystem>
#include <vector>

namespace wcsph::io::detail {

enum class FieldClass { scalar, vector, label };

/// The FoamFile class of a field file: "scalarField", "vectorField" or "labelField".
inline const char* className(FieldClass c) {
    switch (c) {
    case FieldClass::scalar: return "scalarField";
    case FieldClass::vector: return "vectorField";
    case FieldClass::label: return "labelField";
    }
    return "?";
}

/// The binary layout written and accepted: little-endian, 64-bit labels and scalars.
inline constexpr const char* kArch = "LSB;label=64;scalar=64";

/// What a field file holds after parsing: doubles (3 per vector) or labels.
struct ParsedField {
    std::vector<double> real;
    std::vector<Label> label;
    std::size_t count = 0;
    int countLine = 0;
    bool binary = false;
    std::vector<int> valueLines; ///< ascii, when asked for: the line of each value
};

/// Read a field file of class 'cls' (see FieldReader.cpp). Throws InputError.
ParsedField parseField(const std::filesystem::path& file, FieldClass cls,
                       bool wantLines = false);

} // namespace wcsph::io::detail
