#pragma once
/// \file PairLoops.hpp
/// \brief The two pair loops of a step, for the kernel chosen at run time: the ghost-wall
/// update (boundaries/walls/GhostWalls.hpp) and the force evaluation (FluidForces.hpp),
/// each a sph::NeighbourLoop at this machine's instruction set. One virtual call per loop
/// and evaluation; the kernel is a template parameter inside (PairLoops.cpp).

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/wcsph/FluidForces.hpp"
#include "solvers/wcsph/SchemeParams.hpp"
#include "sph/integration/ParticleRates.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace wcsph::solvers {

class PairLoops {
public:
    virtual ~PairLoops() = default;
    /// Rates of every particle from the packed state 'a' (binned in 'cells').
    virtual ForceMax forces(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                            sph::ParticleRates& rates) const = 0;
    /// p, rho and u of the wall particles 'walls' of 'ps' from the packed state 'a'.
    virtual void walls(ParticleSet& ps, const PairArrays& a, const CellList& cells,
                       const std::vector<std::uint32_t>& walls) const = 0;
    /// The shift of every fluid particle (zero for the others) from the packed state 'a'
    /// after the corrector; maxSpeed sets Ma in D = C Ma (2h)^2. With correctDensity,
    /// 'divergence' gets div(shift) at every particle (0 but for fluid), else it is emptied.
    virtual void shifts(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                        Scalar maxSpeed, std::vector<Vector2>& shift,
                        std::vector<Scalar>& divergence) const = 0;
    /// The kernel's support radius [m] and its square (with the kernel's widening).
    virtual Scalar support() const = 0;
    virtual Scalar support2() const = 0;
};

std::unique_ptr<PairLoops> makePairLoops(const SchemeParams& params);

} // namespace wcsph::solvers
