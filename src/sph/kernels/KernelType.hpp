#pragma once
/// \file KernelType.hpp
/// \brief The kernel choices of sphSchemes, by name.

#include "sph/kernels/RenormalisedGaussian.hpp"
#include "sph/kernels/WendlandC2.hpp"

#include <string>
#include <vector>

namespace wcsph::kernels {

enum class KernelType { renormalisedGaussian, wendlandC2 };

inline std::vector<std::string> kernelNames() {
    return {RenormalisedGaussian::name, WendlandC2::name};
}

} // namespace wcsph::kernels
