#pragma once
/// \file FieldFile.hpp
/// \brief What the field readers and writers share (internal to io/fields).

#include "core/Types.hpp"

#include <filesystem>
#include <string>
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

/// The most values a field file may declare in the uniform form N{value} (the particle
/// limit of jumpGenerate), and the largest field file read (a field of that many vectors in
/// ascii at full precision is about 3 GB).
inline constexpr std::size_t maxFieldValues = 50000000;
inline constexpr std::size_t maxFieldFileSize = std::size_t(4) << 30;

/// Read a field file of class 'cls' (see FieldReader.cpp). Throws InputError. A uniform
/// list N{value} with N above maxCount is refused before anything is allocated; the
/// message names the limit as 'countLimitWhat'.
ParsedField parseField(const std::filesystem::path& file, FieldClass cls,
                       bool wantLines = false, std::size_t maxCount = maxFieldValues,
                       const std::string& countLimitWhat = "the limit of values in a field file");

} // namespace wcsph::io::detail
