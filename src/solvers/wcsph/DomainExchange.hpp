#pragma once
/// \file DomainExchange.hpp
/// \brief What WcsphScheme asks of a domain decomposition (wcsphFoam -parallel), without
/// knowing what carries the messages: src/parallel/SlabExchange implements it over MPI.
///
/// Each processor owns the particles of its slab of the flume and holds, beside them, halo
/// copies of the particles of its neighbours' slabs within the halo width (support and
/// cell skin, several times over: the walls' mirror nodes and the shifting passes read
/// state that itself came from neighbours). A step, as WcsphScheme runs it:
///   stableDeltaT: beginStep (migrate the particles that left the slab; append fresh halo
///                 copies) -> sort (permuted) -> walls and forces of the owned particles ->
///                 the step criteria reduced over all processors
///   step:         predictor -> refreshHalo (the copies get their owners' state at
///                 t^{n+1/2}) -> walls, forces -> corrector -> [refreshHalo, shifting] ->
///                 dropHalo -> the buffers' transfers (on the owned particles only)
/// The halo copies are never integrated into anything that lasts: they are overwritten by
/// refreshHalo and dropped at the end of the step. Every call is collective: all
/// processors make it in the same order.

#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <vector>

namespace wcsph::solvers {

class DomainExchange {
public:
    virtual ~DomainExchange() = default;

    /// The halo is dropped: send the particles that left this slab to the neighbour that
    /// owns them now, take theirs, then append halo copies of the neighbours' particles.
    virtual void beginStep(ParticleSet& ps) = 0;
    /// ps was permuted with 'order' (new index -> old index): follow the halo copies.
    virtual void permuted(const std::vector<std::uint32_t>& order) = 0;
    /// Every halo copy gets its owner's current position, velocity, density and pressure.
    virtual void refreshHalo(ParticleSet& ps) = 0;
    /// Remove the halo copies: ps holds this processor's own particles again.
    virtual void dropHalo(ParticleSet& ps) = 0;
    /// Per particle, in the current order: 1 for a halo copy, 0 for an owned particle
    /// (empty when there is no halo).
    virtual const std::vector<std::uint8_t>& halo() const = 0;

    /// Reductions over all processors.
    virtual void maxAll(double* values, int n) = 0;
    virtual void minAll(double* values, int n) = 0;
    virtual void sumAll(double* values, int n) = 0;
    double maxAll(double v) {
        maxAll(&v, 1);
        return v;
    }
    double minAll(double v) {
        minAll(&v, 1);
        return v;
    }
    bool anyAll(bool b) { return maxAll(b ? 1.0 : 0.0) > 0.5; }

    /// Statistics for the summary: halo copies held now, bytes sent by this processor and
    /// seconds spent in the exchanges and reductions since the start.
    virtual std::size_t haloSize() const = 0;
    virtual double bytesSent() const = 0;
    virtual double seconds() const = 0;
    virtual int processors() const = 0;
    virtual int processor() const = 0;
};

} // namespace wcsph::solvers
