#pragma once
/// \file Types.hpp
/// \brief Basic numeric types shared by every library of wcsphFoam.

#include <Eigen/Core>
#include <cstdint>

namespace wcsph {

/// Floating-point type of the particle fields. Positions are always double.
using Scalar = double;
/// Integer type of particle ids and OpenFOAM labels (labelField files hold int64).
using Label = std::int64_t;
/// 2D vector; 16 bytes, no alignment requirement beyond double in C++17.
using Vector2 = Eigen::Matrix<double, 2, 1>;

} // namespace wcsph
