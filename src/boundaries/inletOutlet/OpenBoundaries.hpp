#pragma once
/// \file OpenBoundaries.hpp
/// \brief Inflow and outflow buffer zones of Federico et al. (2012).
///
/// Inflow buffer, x in [xStart, xEnd) upstream of the fluid: 'layers' columns of inlet
/// particles on the lattice below the imposed depth h1. They move rigidly with the imposed
/// velocity U1 and carry the hydrostatic pressure and density of depth h1,
/// p = rho0 g (h1 - y), rho = rho0 + p/c0^2. When one crosses xEnd it becomes a fluid particle
/// (keeping U1, rho, p) and a new inlet particle is created 'layers' dx upstream at the same y,
/// so the lattice of the buffer stays complete and the discharge h1 U1 enters smoothly.
///
/// Outflow buffer, x in [xStart, xEnd) downstream: a fluid particle that crosses xStart
/// becomes an outlet particle; outlet particles move with the imposed velocity (U2, 0) and
/// carry the hydrostatic pressure of the local level eta (the highest outlet particle of the
/// first buffer column + dx/2), and are removed when they pass xEnd.
///
/// Creation and removal keep the arrays compact, ids unique (new ids from a counter that is
/// part of the restart state) and the run deterministic (new particles are appended in the
/// order of the particles they replace).

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace wcsph::boundaries {

struct BufferZone {
    bool active = false;
    Scalar xStart = 0; ///< upstream end of the buffer [m]
    Scalar xEnd = 0;   ///< downstream end [m]
    Scalar depth = 0;  ///< imposed depth (inflow) or initial level (outflow) [m]
    Scalar velocity = 0; ///< imposed horizontal velocity [m/s]
    int layers = 4;
};

struct OpenBoundaryParams {
    BufferZone inflow;
    BufferZone outflow;
    Scalar dx = 0;
    Scalar rho0 = 1000;
    Scalar c0 = 10;
    Scalar g = 9.81; ///< |g|, gravity along -y
    Scalar bedY = 0; ///< bed level [m]
};

/// Counters of the particle traffic, for the bookkeeping check and the discharge report.
struct BufferCounters {
    Label entered = 0;   ///< inlet particles turned fluid
    Label created = 0;   ///< inlet particles created
    Label toOutlet = 0;  ///< fluid particles turned outlet
    Label removed = 0;   ///< outlet particles deleted
    Scalar massIn = 0;   ///< mass turned fluid at the inflow [kg/m]
    Scalar massOut = 0;  ///< mass removed at the outflow [kg/m]
    Label backflow = 0;  ///< fluid particles that went back upstream into the inflow buffer
};

class OpenBoundaries {
public:
    OpenBoundaries() = default;
    explicit OpenBoundaries(const OpenBoundaryParams& params);

    bool active() const { return p_.inflow.active || p_.outflow.active; }
    const OpenBoundaryParams& params() const { return p_; }

    /// Impose velocity, density and pressure on buffer particles (before each evaluation).
    void impose(ParticleSet& ps) const;
    /// Move buffer particles by dt with their imposed velocity.
    void advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const;
    /// After the corrector: inlet -> fluid + refill, fluid -> outlet, delete past the end,
    /// fluid that flowed back into the inflow buffer is removed and counted.
    void transfer(ParticleSet& ps);

    const BufferCounters& counters() const { return counters_; }
    BufferCounters& counters() { return counters_; }
    Label nextId() const { return nextId_; }
    void setNextId(Label id) { nextId_ = id; }

private:
    OpenBoundaryParams p_;
    BufferCounters counters_;
    Label nextId_ = 0;
    std::vector<std::uint8_t> remove_;
};

} // namespace wcsph::boundaries
