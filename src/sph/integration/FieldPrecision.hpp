#pragma once
/// \file FieldPrecision.hpp
/// \brief sphSchemes 'fieldPrecision': with 'single', velocity, rho and p are rounded to
/// float each time the scheme, the walls or the buffers have written them, so the state
/// evolves as if those fields were stored in single precision (positions stay double; the
/// arithmetic stays double). With 'double' every call is a no-op: bitwise the plain scheme.

#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <vector>

namespace wcsph::sph {

class FieldPrecision {
public:
    explicit FieldPrecision(bool single = false) : single_(single) {}

    bool single() const { return single_; }
    /// Round the fields of every particle (one pass, outside the pair loops).
    void store(ParticleSet& ps) const;
    /// The same for the listed particles only (the walls, after their update).
    void store(ParticleSet& ps, const std::vector<std::uint32_t>& which) const;

private:
    bool single_;
};

} // namespace wcsph::sph
