#include "sph/integration/TimeStepCriteria.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wcsph::sph {

Scalar TimeStepCriteria::deltaT(const ForceExtremes& f, Scalar time, StepInfo& info) const {
    const Scalar c = std::max(c0, 10 * f.maxSpeed);
    info.dtForce = f.maxAcc > 0 ? std::sqrt(h / f.maxAcc) : std::numeric_limits<Scalar>::max();
    info.dtCv = h / (c + f.maxVisc);
    info.maxSpeed = f.maxSpeed;
    Scalar dt = cfl * std::min(info.dtForce, info.dtCv);
    // Keep the half-step displacement inside the cell skin (the bins are reused).
    if (f.maxSpeed > 0) {
        dt = std::min(dt, skin * h / f.maxSpeed);
    }
    if (!(dt > minDeltaT) || !std::isfinite(dt)) {
        std::ostringstream s;
        s << "time step collapsed at t = " << time << ": deltaT = " << dt << " (force limit "
          << info.dtForce << ", acoustic-viscous limit " << info.dtCv << ", max speed "
          << f.maxSpeed << " m/s)";
        throw DivergenceError(s.str());
    }
    return dt;
}

} // namespace wcsph::sph
