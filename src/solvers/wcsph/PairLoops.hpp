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

/// The force the fluid exerts on the ghosts of one wall patch, per metre of width [N/m]:
/// minus the pair forces of the momentum equation that those ghosts exert on the fluid.
struct PatchForce {
    Vector2 pressure = Vector2::Zero();
    Vector2 viscous = Vector2::Zero(); ///< the artificial-viscosity part
};

class PairLoops {
public:
    virtual ~PairLoops() = default;
    /// Rates of every particle from the packed state 'a' (binned in 'cells').
    virtual ForceMax forces(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                            sph::ParticleRates& rates) const = 0;
    /// p, rho and u of the wall particles 'walls' of 'ps' from the packed state 'a'; with
    /// wall separation, dry[w] (walls.size() flags) says whether wall w's node is dry.
    virtual void walls(ParticleSet& ps, const PairArrays& a, const CellList& cells,
                       const std::vector<std::uint32_t>& walls,
                       std::uint8_t* dry = nullptr) const = 0;
    /// Wall separation: takes the negative pressure of each fluid particle out of its wall
    /// pairs (p_i -> 0 there), adding p_i / rho_i SUM_wall grad_i W_ij V_j to its rates.
    /// 'own' marks the particles whose rates are computed (fluid; halo copies are walls in
    /// it), 'kind' the true kinds (the walls of the sum).
    virtual void removeWallTension(const PairArrays& a, const CellList& cells,
                                   const ParticleKind* own, const ParticleKind* kind,
                                   sph::ParticleRates& rates) const = 0;
    /// The shift of every fluid particle (zero for the others) from the packed state 'a'
    /// after the corrector; maxSpeed sets Ma in D = C Ma (2h)^2. With correctDensity,
    /// 'divergence' gets div(shift) at every particle (0 but for fluid), else it is emptied.
    virtual void shifts(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                        Scalar maxSpeed, std::vector<Vector2>& shift,
                        std::vector<Scalar>& divergence) const = 0;
    /// out[p] += the force on patch p from the fluid particles (kind fluid) near the wall
    /// particles walls[w] with patchOfWall[w] = p >= 0 (-1: not asked for), from the packed
    /// state 'a' of the last force evaluation:
    ///   F_k = SUM_j V_j V_k [(p_j + p_k) - alpha h c0 rho0 pi_jk] grad_j W_jk
    /// (the reaction of the momentum equation's pair terms; doc/forces.md). In double.
    virtual void wallForces(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                            const std::vector<std::uint32_t>& walls,
                            const std::vector<int>& patchOfWall,
                            std::vector<PatchForce>& out) const = 0;
    /// SummationDensity.hpp: rhoSum and edge of every particle (fluid; the others get rho
    /// and 1) from the packed state 'a'.
    virtual void summationDensity(const PairArrays& a, const CellList& cells,
                                  const ParticleKind* kind, std::vector<Scalar>& rhoSum,
                                  std::vector<Scalar>& edge) const = 0;
    /// The kernel's support radius [m] and its square (with the kernel's widening).
    virtual Scalar support() const = 0;
    virtual Scalar support2() const = 0;
};

std::unique_ptr<PairLoops> makePairLoops(const SchemeParams& params);

} // namespace wcsph::solvers
