#include "sampling/FlowMeasures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace wcsph::sampling {

Scalar sectionDischarge(const ParticleSet& ps, Scalar x, Scalar width) {
    const Scalar half = 0.5 * width, k = 2 * std::numbers::pi / width;
    Scalar flux = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        const Scalar s = ps.position[j].x() - x;
        if (ps.kind[j] != ParticleKind::wall && std::abs(s) < half) {
            flux += ps.velocity[j].x() * ps.mass[j] / ps.rho[j] * (1 + std::cos(k * s));
        }
    }
    return flux / width;
}

Scalar rangeDischarge(const ParticleSet& ps, Scalar from, Scalar to) {
    Scalar flux = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        const Scalar xj = ps.position[j].x();
        if (ps.kind[j] != ParticleKind::wall && xj >= from && xj < to) {
            flux += ps.velocity[j].x() * ps.mass[j] / ps.rho[j];
        }
    }
    return flux / (to - from);
}

Scalar bandVolume(const ParticleSet& ps, Scalar from, Scalar to) {
    Scalar v = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        const Scalar xj = ps.position[j].x();
        if (ps.kind[j] != ParticleKind::wall && xj >= from && xj < to) {
            v += ps.mass[j] / ps.rho[j];
        }
    }
    return v;
}

Scalar rmsVelocity(const ParticleSet& ps) {
    Scalar sum = 0;
    std::size_t n = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::fluid) {
            sum += ps.velocity[j].squaredNorm();
            ++n;
        }
    }
    return n > 0 ? std::sqrt(sum / static_cast<Scalar>(n)) : 0;
}

Scalar bedPressure(const ParticleSet& ps, Scalar rho0, Scalar g, Scalar rowWidth, Scalar bedY,
                   Scalar xFrom, Scalar xTo) {
    const auto inside = [&](std::size_t j) {
        const Scalar x = ps.position[j].x();
        return ps.kind[j] == ParticleKind::fluid && x >= xFrom && x <= xTo;
    };
    Scalar yLowest = std::numeric_limits<Scalar>::infinity();
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (inside(j)) {
            yLowest = std::min(yLowest, ps.position[j].y());
        }
    }
    Scalar sum = 0;
    std::size_t n = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (inside(j) && ps.position[j].y() < yLowest + 0.5 * rowWidth) {
            sum += ps.p[j] + rho0 * g * (ps.position[j].y() - bedY);
            ++n;
        }
    }
    return n > 0 ? sum / static_cast<Scalar>(n) : std::numeric_limits<Scalar>::quiet_NaN();
}

std::size_t countBelowBed(const ParticleSet& ps, Scalar bedY) {
    std::size_t n = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::fluid && ps.position[j].y() < bedY) {
            ++n;
        }
    }
    return n;
}

std::size_t countBehindWalls(const ParticleSet& ps, const Floor& floor) {
    std::size_t n = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::fluid && floor.behind(ps.position[j])) {
            ++n;
        }
    }
    return n;
}

ReachSection reachSection(const ParticleSet& ps, Scalar from, Scalar to) {
    ReachSection r;
    if (!(to > from)) {
        return r;
    }
    for (std::size_t j = 0; j < ps.size(); ++j) {
        const Scalar x = ps.position[j].x();
        if (ps.kind[j] == ParticleKind::fluid && x >= from && x < to) {
            const Scalar V = ps.mass[j] / ps.rho[j];
            r.volumeDepth += V;
            r.pressureForce += ps.p[j] * V;
            r.momentumFlux += ps.mass[j] * ps.velocity[j].x() * ps.velocity[j].x();
        }
    }
    r.volumeDepth /= (to - from);
    r.pressureForce /= (to - from);
    r.momentumFlux /= (to - from);
    return r;
}

} // namespace wcsph::sampling
