#pragma once
/// \file StillChannel.hpp
/// \brief The still-water channel of the step benchmarks (StepBench, stepDriver).
///
/// A flat channel from ChannelGeometry::generateChannel: bed of 4 ghost layers, inflow and
/// outflow buffers of 4 layers, both states (H, 0), so the water stays at rest while every
/// part of a real step runs (walls, buffers impose/advect/transfer, two force evaluations,
/// integration). Aspect ratio 10 : 1 (channel-like), dx = 1 mm, renormalised Gaussian at
/// h = 4/3 dx, c0 = 10 sqrt(g H). The fluid count is within a few per cent of the requested N.

#include "generation/ChannelGeometry.hpp"
#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"

#include <cmath>
#include <cstdint>
#include <memory>

namespace wcsph::bench {

struct StillChannel {
    ParticleSet set;
    solvers::SchemeParams params;
    boundaries::OpenBoundaryParams openParams;
};

inline StillChannel makeStillChannel(std::int64_t nFluid, double dx = 0.001) {
    const int rows = std::max(4, static_cast<int>(std::lround(std::sqrt(nFluid / 10.0))));
    const int cols = static_cast<int>((nFluid + rows - 1) / rows);
    generation::ChannelSpec spec;
    spec.dx = dx;
    spec.length = cols * dx;
    spec.jumpPosition = 0.5 * spec.length;
    spec.upstream = {rows * dx, 0.0};
    spec.downstream = spec.upstream;
    spec.fluid.rho0 = 1000;
    spec.fluid.g = 9.81;
    spec.fluid.c0 = 10 * std::sqrt(9.81 * spec.upstream.depth);

    StillChannel c;
    c.set = generation::generateChannel(spec);
    const generation::Box box = generation::channelDomain(spec, 2 * spec.upstream.depth);
    solvers::SchemeParams& p = c.params;
    p.kernel = kernels::KernelType::renormalisedGaussian;
    p.dx = dx;
    p.h = 4.0 / 3.0 * dx;
    p.eos.rho0 = spec.fluid.rho0;
    p.eos.c0 = spec.fluid.c0;
    p.g = Vector2(0, -spec.fluid.g);
    p.lo = box.min;
    p.hi = box.max;
    p.minDeltaT = 1e-6 * p.cfl * p.h / p.eos.c0;

    boundaries::OpenBoundaryParams& o = c.openParams;
    const double L = cols * dx;
    o.inflow = {true, -spec.inflowLayers * dx, 0.0, spec.upstream.depth, 0.0, spec.inflowLayers};
    o.outflow = {true, L, L + spec.outflowLayers * dx, spec.downstream.depth, 0.0,
                 spec.outflowLayers};
    o.dx = dx;
    o.rho0 = spec.fluid.rho0;
    o.c0 = spec.fluid.c0;
    o.g = spec.fluid.g;
    return c;
}

} // namespace wcsph::bench
