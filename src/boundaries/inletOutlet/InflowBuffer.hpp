#pragma once
/// \file InflowBuffer.hpp
/// \brief The inflow buffer of Federico et al. (2012) (SPHinXsys' EmitterInflowInjection).
///
/// x in [xStart, xEnd) upstream of the fluid: 'layers' columns of inlet particles on the
/// lattice below the imposed depth h1. They move rigidly with the imposed velocity U1 and
/// carry the hydrostatic pressure and density of depth h1, p = rho0 g (h1 - y), rho = rho(p).
/// When one crosses xEnd it becomes a fluid particle (keeping U1, rho, p) and a new inlet
/// particle is created 'layers' dx upstream at the same y, so the lattice of the buffer
/// stays complete and the discharge h1 U1 enters smoothly. New ids come from a counter that
/// is part of the restart state; new particles are appended in the order of the particles
/// they replace (deterministic).
///
/// With a variable height (BufferZone.hpp, VariableHeightInflow) the refill is by column: when
/// the particle of the bottom row of a column turns fluid, a whole new column of rows()
/// particles is created 'layers' dx upstream, rows() set from the measured level by setLevel,
/// and the rows move at flowRate / (rows() dx).

#include "boundaries/inletOutlet/BufferRegion.hpp"

namespace wcsph::boundaries {

class InflowBuffer : public BufferRegion {
public:
    explicit InflowBuffer(const OpenBoundaryParams& p);

    /// Velocity, density and pressure of the inlet particles.
    /// (Not below 0 with a variable height: a column made when the water stood higher keeps
    /// its upper rows until it has passed.)
    void impose(ParticleSet& ps) const {
        imposeHydrostatic(ps, zone_.bedY + zone_.depth, variable_.active);
    }
    /// Inlet particle i past xEnd: it turns fluid and a new inlet particle refills its row.
    /// Returns whether it did.
    bool release(ParticleSet& ps, std::size_t i, BufferCounters& c);
    /// Whether a fluid particle at x has flowed back into the buffer (it must go: the
    /// buffer imposes the inflow state).
    bool holdsBackflow(Scalar x) const { return zone_.active && x < zone_.xEnd; }

    Label nextId() const { return nextId_; }
    void setNextId(Label id) { nextId_ = id; }

    /// Variable height: the rows of the next columns from the water depth downstream [m]
    /// (rounded to whole rows, at least one, below maxDepth), and the velocity that makes
    /// them carry flowRate. Nothing without a variable height.
    void setLevel(Scalar waterDepth);
    bool variableHeight() const { return variable_.active; }
    /// Rows of a new column, its depth rows() dx and velocity (the imposed ones when fixed).
    int rows() const { return rows_; }
    Scalar depth() const { return zone_.depth; }
    Scalar velocity() const { return zone_.velocity; }

private:
    void addColumn(ParticleSet& ps, Scalar x, BufferCounters& c);

    VariableHeightInflow variable_;
    int rows_ = 0;
    Label nextId_ = 0;
};

} // namespace wcsph::boundaries
