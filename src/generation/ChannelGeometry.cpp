#include "generation/ChannelGeometry.hpp"

#include "core/Error.hpp"
#include "core/Limits.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace wcsph::generation {

namespace {

/// Relative tolerance of lattice counting: a depth of exactly (j + 0.5) dx excludes row j
/// whatever the round-off in depth / dx.
constexpr Scalar latticeTol = 1e-9;

void require(bool ok, const std::string& what) {
    if (!ok) {
        throw Error("ChannelGeometry: " + what);
    }
}

void checkCommon(Scalar dx, Scalar length, int nWallLayers, const HydrostaticParams& f) {
    require(dx > 0 && std::isfinite(dx), "dx must be positive");
    require(length > 0 && std::isfinite(length), "length must be positive");
    require(length >= dx, "length must hold at least one dx");
    require(nWallLayers >= 1, "nWallLayers must be at least 1");
    require(f.rho0 > 0 && f.g > 0 && f.c0 > 0 && std::isfinite(f.rho0) &&
                std::isfinite(f.g) && std::isfinite(f.c0),
            "rho0, g and c0 must be positive and finite");
    require(nWallLayers <= limits::maxLayers, "nWallLayers above the limit");
}

/// Appends particles with the hydrostatic state of a column of depth 'depth'.
class Builder {
public:
    Builder(ParticleSet& ps, const HydrostaticParams& f, Scalar dx)
        : ps_(ps), f_(f), dx2_(dx * dx) {}

    /// p = rho0 g (depth - yRef), clipped at 0 above the surface.
    void add(const Vector2& x, const Vector2& u, Scalar depth, Scalar yRef, ParticleKind k,
             const Vector2& mirror = Vector2::Zero()) {
        const Scalar p = std::max<Scalar>(0, f_.rho0 * f_.g * (depth - yRef));
        const Scalar rho = f_.rho0 + p / (f_.c0 * f_.c0);
        ps_.add(x, u, rho, p, rho * dx2_, k, static_cast<Label>(ps_.size()), mirror);
    }

private:
    ParticleSet& ps_;
    const HydrostaticParams& f_;
    Scalar dx2_;
};

Scalar centre(Label i, Scalar dx) { return (static_cast<Scalar>(i) + 0.5) * dx; }

/// v rounded up to a whole number of dx (the top of the cell grid).
Scalar upToLattice(Scalar v, Scalar dx) { return std::ceil(v / dx - latticeTol) * dx; }

} // namespace

Label latticeRows(Scalar depth, Scalar dx) {
    if (!(depth > 0) || !(dx > 0)) {
        return 0;
    }
    // rows j with j + 0.5 < depth/dx: j < depth/dx - 0.5
    const Scalar limit = depth / dx - 0.5 - latticeTol;
    require(limit < limits::maxParticles,
            "depth over dx gives more rows than the particle limit");
    return limit < 0 ? 0 : static_cast<Label>(std::floor(limit)) + 1;
}

Label latticeColumns(Scalar length, Scalar dx) {
    const Scalar n = length / dx;
    require(n < limits::maxParticles,
            "length over dx gives more columns than the particle limit");
    return std::max<Label>(1, static_cast<Label>(std::llround(n)));
}

Scalar froudeNumber(Scalar velocity, Scalar depth, Scalar g) {
    return velocity / std::sqrt(g * depth);
}

Scalar belangerDepth(Scalar h1, Scalar velocity1, Scalar g) {
    const Scalar fr = froudeNumber(velocity1, h1, g);
    return 0.5 * h1 * (std::sqrt(1.0 + 8.0 * fr * fr) - 1.0);
}

Scalar channelWaveSpeed(const FlowState& up, const FlowState& down, Scalar g) {
    return std::max(std::abs(up.velocity) + std::sqrt(g * up.depth),
                    std::abs(down.velocity) + std::sqrt(g * down.depth));
}

Scalar tankWaveSpeed(Scalar depth, const std::optional<DamColumn>& column, Scalar g) {
    Scalar c = std::sqrt(g * depth);
    if (column) {
        c = std::max(c, std::sqrt(2.0 * g * column->depth));
    }
    return c;
}

Scalar defaultWallHeight(const TankSpec& spec) {
    const Scalar hMax = spec.column ? std::max(spec.depth, spec.column->depth) : spec.depth;
    return std::ceil(1.5 * hMax / spec.dx - latticeTol) * spec.dx;
}

Scalar defaultChannelHeight(const ChannelSpec& s, Scalar g) {
    const Scalar hMax = std::max(s.upstream.depth, s.downstream.depth);
    const Scalar head = s.upstream.depth + s.upstream.velocity * s.upstream.velocity /
                                               (2 * g);
    return upToLattice(std::max(3 * hMax, head), s.dx);
}

ParticleSet generateChannel(const ChannelSpec& s) {
    checkCommon(s.dx, s.length, s.nWallLayers, s.fluid);
    require(s.upstream.depth > 0 && s.downstream.depth > 0, "depths must be positive");
    require(s.inflowLayers >= 1 && s.outflowLayers >= 1, "buffer layers must be at least 1");
    require(s.inflowLayers <= limits::maxLayers && s.outflowLayers <= limits::maxLayers,
            "buffer layers above the limit");
    require(static_cast<double>(s.length / s.dx + s.inflowLayers + s.outflowLayers +
                                2.0 * s.nWallLayers) *
                    (std::max(s.upstream.depth, s.downstream.depth) / s.dx + s.nWallLayers) <=
                limits::maxParticles,
            "more particles than the limit");
    const Scalar dx = s.dx;
    const Label nx = latticeColumns(s.length, dx);
    const Scalar L = nx * dx;
    require(s.jumpPosition > 0 && s.jumpPosition < L, "jumpPosition must lie inside (0, L)");
    const Label rows1 = latticeRows(s.upstream.depth, dx);
    const Label rows2 = latticeRows(s.downstream.depth, dx);
    require(rows1 >= 1 && rows2 >= 1, "each depth must hold at least one row of particles");

    const int nIn = s.inflowLayers;
    const int nOut = s.outflowLayers;
    const int nw = s.nWallLayers;
    // The depth of the column a bed ghost (or its mirror) stands in.
    auto depthAt = [&](Scalar x) {
        return x < s.jumpPosition ? s.upstream.depth : s.downstream.depth;
    };

    ParticleSet ps;
    const Label wallCols = nx + nIn + nOut + 2 * nw;
    const std::size_t nFluidMax =
        static_cast<std::size_t>(nx) * static_cast<std::size_t>(std::max(rows1, rows2));
    ps.reserve(static_cast<std::size_t>(wallCols) * nw + nIn * rows1 + nOut * rows2 + nFluidMax);
    Builder b(ps, s.fluid, dx);

    // Bed ghosts, row by row from the bed down, left to right.
    for (int k = 0; k < nw; ++k) {
        const Scalar y = -centre(k, dx);
        for (Label i = -(nIn + nw); i < nx + nOut + nw; ++i) {
            const Scalar x = centre(i, dx);
            b.add(Vector2(x, y), Vector2::Zero(), depthAt(x), y, ParticleKind::wall,
                  Vector2(x, -y));
        }
    }
    // Inflow buffer, from the domain entrance upstream.
    const Vector2 u1(s.upstream.velocity, 0);
    for (Label i = 0; i < nIn; ++i) {
        for (Label j = 0; j < rows1; ++j) {
            const Scalar y = centre(j, dx);
            b.add(Vector2(-centre(i, dx), y), u1, s.upstream.depth, y, ParticleKind::inlet);
        }
    }
    // Fluid, column by column.
    const Vector2 u2(s.downstream.velocity, 0);
    for (Label i = 0; i < nx; ++i) {
        const Scalar x = centre(i, dx);
        const bool up = x < s.jumpPosition;
        const Label rows = up ? rows1 : rows2;
        for (Label j = 0; j < rows; ++j) {
            const Scalar y = centre(j, dx);
            b.add(Vector2(x, y), up ? u1 : u2, depthAt(x), y, ParticleKind::fluid);
        }
    }
    // Outflow buffer, from the domain exit downstream.
    for (Label i = 0; i < nOut; ++i) {
        for (Label j = 0; j < rows2; ++j) {
            const Scalar y = centre(j, dx);
            b.add(Vector2(L + centre(i, dx), y), u2, s.downstream.depth, y, ParticleKind::outlet);
        }
    }
    return ps;
}

ParticleSet generateTank(const TankSpec& s) {
    checkCommon(s.dx, s.length, s.nWallLayers, s.fluid);
    require(s.depth > 0, "depth must be positive");
    require((s.length / s.dx + 2.0 * s.nWallLayers) *
                    ((s.wallHeight > 0 ? s.wallHeight
                                       : 1.5 * std::max(s.depth, s.column ? s.column->depth : 0.0)) /
                         s.dx +
                     s.nWallLayers) <=
                limits::maxParticles,
            "more particles than the limit");
    const Scalar dx = s.dx;
    const Label nx = latticeColumns(s.length, dx);
    const Scalar L = nx * dx;
    if (s.column) {
        require(s.column->length > 0 && s.column->length < L,
                "column length must lie inside (0, L)");
        require(s.column->depth > 0, "column depth must be positive");
    }
    const Scalar wallHeight = s.wallHeight > 0 ? s.wallHeight : defaultWallHeight(s);
    const Label wallRows = latticeRows(wallHeight, dx);
    const int nw = s.nWallLayers;
    auto depthAt = [&](Scalar x) {
        return (s.column && x < s.column->length) ? s.column->depth : s.depth;
    };

    ParticleSet ps;
    Builder b(ps, s.fluid, dx);
    // Bottom wall with both corner blocks, row by row from the bed down, left to right.
    // The mirror of a corner ghost is its image through the corner point.
    for (int k = 0; k < nw; ++k) {
        const Scalar y = -centre(k, dx);
        for (Label i = -nw; i < nx + nw; ++i) {
            const Scalar x = centre(i, dx);
            Scalar mx = x;
            if (i < 0) {
                mx = -x;
            } else if (i >= nx) {
                mx = 2 * L - x;
            }
            b.add(Vector2(x, y), Vector2::Zero(), depthAt(mx), y, ParticleKind::wall,
                  Vector2(mx, -y));
        }
    }
    // Side walls above the bed, row by row upwards: left layers, then right layers.
    for (Label j = 0; j < wallRows; ++j) {
        const Scalar y = centre(j, dx);
        for (Label i = 0; i < nw; ++i) {
            const Scalar a = centre(i, dx);
            b.add(Vector2(-a, y), Vector2::Zero(), depthAt(a), y, ParticleKind::wall,
                  Vector2(a, y));
        }
        for (Label i = 0; i < nw; ++i) {
            const Scalar a = centre(i, dx);
            b.add(Vector2(L + a, y), Vector2::Zero(), depthAt(L - a), y, ParticleKind::wall,
                  Vector2(L - a, y));
        }
    }
    // Still water (and the column), column by column.
    for (Label i = 0; i < nx; ++i) {
        const Scalar x = centre(i, dx);
        const Scalar d = depthAt(x);
        const Label rows = latticeRows(d, dx);
        for (Label j = 0; j < rows; ++j) {
            const Scalar y = centre(j, dx);
            b.add(Vector2(x, y), Vector2::Zero(), d, y, ParticleKind::fluid);
        }
    }
    return ps;
}

Box channelDomain(const ChannelSpec& s, Scalar top) {
    const Scalar dx = s.dx;
    const Label nx = latticeColumns(s.length, dx);
    const int nw = s.nWallLayers;
    const Scalar hMax = std::max(s.upstream.depth, s.downstream.depth);
    Box box;
    // first/last ghost column centre -/+ dx; lowest ghost - dx
    box.min = Vector2(centre(-(s.inflowLayers + nw), dx) - dx, -centre(nw - 1, dx) - dx);
    box.max = Vector2(centre(nx + s.outflowLayers + nw - 1, dx) + dx,
                      upToLattice(std::max(3 * hMax, top), dx));
    return box;
}

Box tankDomain(const TankSpec& s) {
    const Scalar dx = s.dx;
    const Label nx = latticeColumns(s.length, dx);
    const int nw = s.nWallLayers;
    const Scalar hMax = s.column ? std::max(s.depth, s.column->depth) : s.depth;
    const Scalar wallHeight = s.wallHeight > 0 ? s.wallHeight : defaultWallHeight(s);
    Box box;
    box.min = Vector2(centre(-nw, dx) - dx, -centre(nw - 1, dx) - dx);
    box.max = Vector2(centre(nx + nw - 1, dx) + dx,
                      upToLattice(std::max(3 * hMax, wallHeight + dx), dx));
    return box;
}

} // namespace wcsph::generation
