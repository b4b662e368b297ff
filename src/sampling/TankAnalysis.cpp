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
    m.bedPressure = bedPressure(ps, params.rho0, params.g, params.dx, params.surface.bedY,
                                -std::numeric_limits<Scalar>::infinity(),
                                std::numeric_limits<Scalar>::infinity());
    SurfaceParams sp = params.surface;
    sp.dx = params.dx;
    sp.wallLeft = 0;
    sp.wallRight = params.length;
    const std::vector<Scalar> xs = tankProbes(params);
    const std::vector<Scalar> h = surfaceDepths(ps, xs, sp);
    Scalar sum = 0;
    for (Scalar d : h) {
        m.maxSurfaceError = std::max(m.maxSurfaceError, std::abs(d - params.depth));
        sum += d;
    }
    m.meanDepth = h.empty() ? std::numeric_limits<Scalar>::quiet_NaN()
                            : sum / static_cast<Scalar>(h.size());
    return m;
}

} // namespace wcsph::sampling
