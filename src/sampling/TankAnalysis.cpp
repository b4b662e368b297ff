#include "sampling/TankAnalysis.hpp"

#include "sampling/DepthProfile.hpp"
#include "sampling/FlowMeasures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wcsph::sampling {

std::vector<Scalar> tankProbes(const TankParams& params) {
    const Scalar margin = std::max<Scalar>(params.margin, 0);
    const Scalar spacing = params.spacing > 0 ? params.spacing : params.dx;
    if (params.length - 2 * margin < 0) {
        return {0.5 * params.length};
    }
    return probePositions(margin, params.length - margin, spacing);
}

TankMeasures measureTank(const ParticleSet& ps, const TankParams& params) {
    TankMeasures m;
    m.rmsVelocity = rmsVelocity(ps);
    const Floor& floor = params.surface.floor;
    const bool basin = !floor.bed.empty() || !floor.solids.empty();
    if (basin) {
        // Each fluid particle within a spacing of the floor extrapolates its pressure to the
        // floor, p + rho0 g (y - floor(x)), against the still water's rho0 g (H - floor(x))
        // (H the level); the mean ratio is scaled by rho0 g H, the flat tank's reference.
        const Scalar pRef = params.rho0 * params.g * params.depth;
        Scalar sum = 0, sumSlope = 0;
        std::size_t n = 0, nSlope = 0;
        for (std::size_t j = 0; j < ps.size(); ++j) {
            if (ps.kind[j] != ParticleKind::fluid) {
                continue;
            }
            const Vector2& r = ps.position[j];
            const Scalar f = floor.at(r.x());
            if (!(r.y() - f < params.dx) || !(params.depth - f > params.dx)) {
                continue;
            }
            const Scalar ratio =
                (ps.p[j] + params.rho0 * params.g * (r.y() - f)) /
                (params.rho0 * params.g * (params.depth - f));
            sum += ratio;
            ++n;
            const Scalar dfdx = (floor.at(r.x() + 0.5 * params.dx) - floor.at(r.x() - 0.5 * params.dx)) /
                                params.dx;
            if (std::abs(dfdx) > 1e-3 && std::abs(dfdx) < 1e3) {
                sumSlope += ratio;
                ++nSlope;
            }
        }
        const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
        m.bedPressure = n ? pRef * sum / static_cast<Scalar>(n) : nan;
        m.slopePressure = nSlope ? pRef * sumSlope / static_cast<Scalar>(nSlope) : nan;
    } else {
        m.bedPressure = bedPressure(ps, params.rho0, params.g, params.dx, floor.bedY,
                                    -std::numeric_limits<Scalar>::infinity(),
                                    std::numeric_limits<Scalar>::infinity());
    }
    SurfaceParams sp = params.surface;
    sp.dx = params.dx;
    sp.wallLeft = 0;
    sp.wallRight = params.length;
    const std::vector<Scalar> xs = tankProbes(params);
    const std::vector<Scalar> h = surfaceDepths(ps, xs, sp);
    Scalar sum = 0;
    for (std::size_t k = 0; k < h.size(); ++k) {
        // With a floor, H is the water level: the depth there is H - floor(x).
        const Scalar d = h[k] + (basin ? floor.at(xs[k]) : 0.0);
        m.maxSurfaceError = std::max(m.maxSurfaceError, std::abs(d - params.depth));
        sum += d;
    }
    m.meanDepth = h.empty() ? std::numeric_limits<Scalar>::quiet_NaN()
                            : sum / static_cast<Scalar>(h.size());
    return m;
}

} // namespace wcsph::sampling
