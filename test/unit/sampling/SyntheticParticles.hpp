#pragma once
/// \file SyntheticParticles.hpp
/// \brief Lattice particle sets with a known surface, shared by the sampling tests.

#include "particles/ParticleSet.hpp"

#include <cmath>
#include <functional>

namespace wcsph::test {

/// Particles at ((i + 0.5) dx, (j + 0.5) dx) for x in [x0, x1) and (j + 0.5) dx < depth(x),
/// velocity (u(x), 0), density rho0 with volume dx^2, hydrostatic p = rho0 g (depth - y).
/// nWall rows of wall particles below the bed (y < 0) over the same columns.
inline ParticleSet latticeColumn(Scalar x0, Scalar x1, Scalar dx,
                                 const std::function<Scalar(Scalar)>& depth,
                                 const std::function<Scalar(Scalar)>& u, int nWall = 4,
                                 Scalar rho0 = 1000, Scalar g = 9.81) {
    ParticleSet ps;
    Label id = 0;
    const int nx = static_cast<int>(std::lround((x1 - x0) / dx));
    for (int i = 0; i < nx; ++i) {
        const Scalar x = x0 + (i + 0.5) * dx;
        const Scalar d = depth(x);
        for (int k = 0; k < nWall; ++k) {
            const Scalar y = -(k + 0.5) * dx;
            ps.add({x, y}, {0, 0}, rho0, 0, rho0 * dx * dx, ParticleKind::wall, id++, {x, -y});
        }
        for (int j = 0; (j + 0.5) * dx < d - 1e-12; ++j) {
            const Scalar y = (j + 0.5) * dx;
            ps.add({x, y}, {u(x), 0}, rho0, rho0 * g * (d - y), rho0 * dx * dx,
                   ParticleKind::fluid, id++);
        }
    }
    return ps;
}

inline ParticleSet latticeColumn(Scalar x0, Scalar x1, Scalar dx, Scalar depth, Scalar u = 0,
                                 int nWall = 4) {
    return latticeColumn(
        x0, x1, dx, [depth](Scalar) { return depth; }, [u](Scalar) { return u; }, nWall);
}

} // namespace wcsph::test
