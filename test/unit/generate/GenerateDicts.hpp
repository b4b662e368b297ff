#pragma once
/// \file GenerateDicts.hpp
/// \brief What the jumpGenerate dictionary tests share: parse a jumpGenerateDict text (with
/// physicalProperties), the message of the InputError it throws, and a text edit.

#include "JumpGenerateCase.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace wcsph::test {

inline const char* physical = "rho0 1000;\ng (0 -9.81 0);\nnu 1e-06;\n";

inline jumpGenerate::GenerateInput parse(const std::string& gen,
                                         const std::string& phys = physical) {
    return jumpGenerate::parseInput(io::Dictionary::parse(gen, "system/jumpGenerateDict"),
                                    io::Dictionary::parse(phys, "constant/physicalProperties"),
                                    nullptr, nullptr);
}

/// The message of the InputError thrown by parsing 'gen' (empty when none).
inline std::string errorOf(const std::string& gen, const std::string& phys = physical) {
    try {
        parse(gen, phys);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// 'from' replaced by 'to' in s (an expectation fails when 'from' is not there).
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return s.replace(pos, from.size(), to);
}

} // namespace wcsph::test
