#include "generation/BasinGeometry.hpp"

#include "core/Error.hpp"
#include "generation/ChannelGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace wcsph::generation {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) {
        throw Error("BasinGeometry: " + what);
    }
}

Scalar centre(Label i, Scalar dx) { return (static_cast<Scalar>(i) + 0.5) * dx; }

/// The bed points extended level to xLeft and xRight (flat at y = 0 when none are given).
std::vector<Vector2> extendedBed(const std::vector<Vector2>& bed, Scalar xLeft, Scalar xRight) {
    std::vector<Vector2> pts = bed;
    if (pts.empty()) {
        pts = {Vector2(xLeft, 0), Vector2(xRight, 0)};
    }
    if (pts.front().x() > xLeft) {
        pts.insert(pts.begin(), Vector2(xLeft, pts.front().y()));
    }
    if (pts.back().x() < xRight) {
        pts.push_back(Vector2(xRight, pts.back().y()));
    }
    return pts;
}

/// The solid below the bed polyline, from xLeft to xRight, down to yBottom: only the bed
/// itself is a wall.
SolidPolygon bedPolygon(const std::vector<Vector2>& bed, Scalar xLeft, Scalar xRight,
                        Scalar yBottom, int patch) {
    SolidPolygon p;
    p.patch = patch;
    const std::vector<Vector2> top = extendedBed(bed, xLeft, xRight);
    // Clockwise from the left end of the bed along it: bed, right end, bottom, left end.
    for (const Vector2& v : top) {
        p.points.push_back(v);
        p.edgeDry.push_back(false);
    }
    p.edgeDry.back() = true; // right end, down
    p.points.push_back(Vector2(top.back().x(), yBottom));
    p.edgeDry.push_back(true); // bottom
    p.points.push_back(Vector2(top.front().x(), yBottom));
    p.edgeDry.push_back(true); // left end, up to the first bed point
    return p;
}

/// A rectangle x0..x1, y0..y1 with the given dry edges (bottom, right, top, left).
SolidPolygon box(Scalar x0, Scalar x1, Scalar y0, Scalar y1, int patch,
                 std::vector<bool> dry) {
    SolidPolygon p;
    p.patch = patch;
    p.points = {Vector2(x0, y0), Vector2(x1, y0), Vector2(x1, y1), Vector2(x0, y1)};
    p.edgeDry = std::move(dry);
    return p;
}

/// The lowest bed point (with the structures' bases) of a polyline.
Scalar lowestBed(const std::vector<Vector2>& bed) {
    Scalar y = bed.empty() ? 0.0 : bed.front().y();
    for (const Vector2& p : bed) {
        y = std::min(y, p.y());
    }
    return y;
}

/// Appends particles of the hydrostatic state below a level.
struct Hydrostatic {
    ParticleSet& ps;
    const HydrostaticParams& f;
    Scalar dx2;
    void add(const Vector2& x, const Vector2& u, Scalar level, ParticleKind k,
             const Vector2& mirror = Vector2::Zero()) {
        const Scalar p = std::max<Scalar>(0, f.rho0 * f.g * (level - x.y()));
        const Scalar rho = f.rho0 + p / (f.c0 * f.c0);
        ps.add(x, u, rho, p, rho * dx2, k, static_cast<Label>(ps.size()), mirror);
    }
};

/// The lattice of a case: nodes ((i + 0.5) dx, y0 + (j + 0.5) dx) for i0 <= i < i1 and
/// j0 <= j < j1.
struct Lattice {
    Scalar dx = 0;
    Scalar y0 = 0;
    Label i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    Vector2 node(Label i, Label j) const { return {centre(i, dx), y0 + centre(j, dx)}; }
};

/// The ghosts of the lattice, patch by patch, each row from the top down and left to right.
std::vector<PatchRange> addGhosts(const SolidGeometry& solids, const Lattice& lat, int layers,
                                  const std::function<Scalar(Scalar)>& level, Hydrostatic& b) {
    struct Ghost {
        Vector2 x, mirror;
        int patch;
    };
    std::vector<Ghost> ghosts;
    const Scalar reach = layers * lat.dx * (1 - 1e-9);
    for (Label j = lat.j1 - 1; j >= lat.j0; --j) {
        for (Label i = lat.i0; i < lat.i1; ++i) {
            const Vector2 x = lat.node(i, j);
            if (!solids.inside(x)) {
                continue;
            }
            const NearestWall w = solids.nearest(x);
            if (w.patch < 0 || !(w.distance < reach)) {
                continue;
            }
            ghosts.push_back({x, 2.0 * w.point - x, w.patch});
        }
    }
    std::stable_sort(ghosts.begin(), ghosts.end(),
                     [](const Ghost& a, const Ghost& c) { return a.patch < c.patch; });
    std::vector<PatchRange> ranges;
    for (std::size_t p = 0; p < solids.patchNames().size(); ++p) {
        ranges.push_back({solids.patchNames()[p], static_cast<Label>(b.ps.size()), 0});
        for (const Ghost& g : ghosts) {
            if (g.patch == static_cast<int>(p)) {
                b.add(g.x, Vector2::Zero(), level(g.mirror.x()), ParticleKind::wall, g.mirror);
                ++ranges.back().count;
            }
        }
    }
    return ranges;
}

/// Fluid nodes of columns [i0, i1): outside every solid and below the level.
void addWater(const SolidGeometry& solids, const Lattice& lat, Label i0, Label i1,
              const std::function<Scalar(Scalar)>& level,
              const std::function<Vector2(Scalar)>& velocity, Hydrostatic& b) {
    for (Label i = i0; i < i1; ++i) {
        const Scalar x = centre(i, lat.dx);
        const Scalar eta = level(x);
        for (Label j = lat.j0; j < lat.j1; ++j) {
            const Vector2 r = lat.node(i, j);
            if (r.y() >= eta) {
                break;
            }
            if (!solids.inside(r)) {
                b.add(r, velocity(x), eta, ParticleKind::fluid);
            }
        }
    }
}

/// The first lattice row j with y0 + (j + 0.5) dx above y.
Label rowAbove(Scalar y, Scalar y0, Scalar dx) {
    return static_cast<Label>(std::floor((y - y0) / dx - 0.5)) + 1;
}

} // namespace

Scalar bedExtreme(const std::vector<Vector2>& bed, Scalar x0, Scalar x1, bool lowest) {
    Scalar y = bedLevel(bed, x0);
    const auto take = [&](Scalar v) { y = lowest ? std::min(y, v) : std::max(y, v); };
    take(bedLevel(bed, x1));
    for (const Vector2& p : bed) {
        if (p.x() >= x0 && p.x() <= x1) {
            take(p.y());
        }
    }
    return y;
}

Scalar channelLevel(const ChannelSpec& s, Scalar x) {
    const auto& bed = s.basin.bed;
    if (x >= s.jumpPosition) {
        return bedLevel(bed, s.length) + s.downstream.depth;
    }
    if (s.basin.gate) {
        return x < s.basin.gate->x ? bedLevel(bed, 0) + s.upstream.depth
                                   : bedLevel(bed, x) + s.jet.depth;
    }
    return bedLevel(bed, std::max<Scalar>(x, 0)) + s.upstream.depth;
}

SolidGeometry channelSolids(const ChannelSpec& s) {
    const Scalar dx = s.dx;
    const int nw = s.nWallLayers;
    SolidGeometry g;
    const int bed = g.addPatch("bed");
    const Scalar xLeft = -(s.inflowLayers + nw + 1) * dx;
    const Scalar xRight = s.length + (s.outflowLayers + nw + 1) * dx;
    const Scalar yBottom = lowestBed(s.basin.bed) - (nw + 2) * dx;
    g.addSolid(bedPolygon(s.basin.bed, xLeft, xRight, yBottom, bed), "bed");
    for (const BlockSpec& b : s.basin.blocks) {
        SolidPolygon p;
        p.points = b.outline;
        p.patch = g.addPatch(b.name);
        g.addSolid(p, "block " + b.name);
    }
    if (s.basin.gate) {
        const GateSpec& gt = *s.basin.gate;
        const Scalar lip = bedExtreme(s.basin.bed, gt.x, gt.x + gt.thickness, false) + gt.opening;
        const int patch = g.addPatch("gate");
        // The top is no wall: the plate goes on above the grid.
        const Scalar top = s.top + (nw + 2) * dx;
        if (gt.lipWidth < gt.thickness) {
            // Sharp upstream edge, the downstream underside bevelled at 45 degrees.
            SolidPolygon p;
            p.patch = patch;
            const Scalar x1 = gt.x + gt.lipWidth, x2 = gt.x + gt.thickness;
            p.points = {Vector2(gt.x, lip), Vector2(x1, lip), Vector2(x2, lip + (x2 - x1)),
                        Vector2(x2, top), Vector2(gt.x, top)};
            p.edgeDry = {false, false, false, true, false};
            g.addSolid(p, "gate");
        } else {
            g.addSolid(box(gt.x, gt.x + gt.thickness, lip, top, patch, {false, false, true, false}),
                       "gate");
        }
    }
    g.finalise();
    return g;
}

SolidGeometry tankSolids(const TankSpec& t) {
    const Scalar dx = t.dx;
    const int nw = t.nWallLayers;
    const Scalar L = latticeColumns(t.length, dx) * dx;
    SolidGeometry g;
    const int bed = g.addPatch("bed");
    const int left = g.addPatch("leftWall");
    const int right = g.addPatch("rightWall");
    const Scalar xLeft = -(nw + 1) * dx;
    const Scalar xRight = L + (nw + 1) * dx;
    const Scalar yBottom = lowestBed(t.basin.bed) - (nw + 2) * dx;
    g.addSolid(bedPolygon(t.basin.bed, xLeft, xRight, yBottom, bed), "bed");
    // Side walls: only the inner face is a wall (their tops stay dry in a tank).
    g.addSolid(box(xLeft, 0, yBottom, t.wallHeight, left, {true, false, true, true}),
               "leftWall");
    g.addSolid(box(L, xRight, yBottom, t.wallHeight, right, {true, true, true, false}),
               "rightWall");
    for (const BlockSpec& b : t.basin.blocks) {
        SolidPolygon p;
        p.points = b.outline;
        p.patch = g.addPatch(b.name);
        g.addSolid(p, "block " + b.name);
    }
    g.finalise();
    return g;
}

GeneratedParticles generateBasinChannel(const ChannelSpec& s) {
    require(s.dx > 0 && s.length > 0 && s.upstream.depth > 0 && s.downstream.depth > 0,
            "dx, length and depths must be positive");
    const Scalar dx = s.dx;
    const int nw = s.nWallLayers;
    const Label nx = latticeColumns(s.length, dx);
    const Scalar bedIn = bedLevel(s.basin.bed, 0);
    const Scalar bedOut = bedLevel(s.basin.bed, s.length);
    const SolidGeometry solids = channelSolids(s);

    Lattice lat;
    lat.dx = dx;
    lat.y0 = bedIn;
    lat.i0 = -(s.inflowLayers + nw);
    lat.i1 = nx + s.outflowLayers + nw;
    lat.j0 = rowAbove(lowestBed(s.basin.bed) - nw * dx, bedIn, dx);
    lat.j1 = rowAbove(s.top, bedIn, dx);

    const auto level = [&](Scalar x) { return channelLevel(s, x); };
    GeneratedParticles out;
    ParticleSet& ps = out.particles;
    Hydrostatic b{ps, s.fluid, dx * dx};
    out.patches = addGhosts(solids, lat, nw, level, b);

    const bool gate = s.basin.gate.has_value();
    const Vector2 u1(s.upstream.velocity, 0);
    for (Label i = 0; i < s.inflowLayers; ++i) {
        for (Label j = 0; j < latticeRows(s.upstream.depth, dx); ++j) {
            b.add(Vector2(-centre(i, dx), bedIn + centre(j, dx)), u1, bedIn + s.upstream.depth,
                  ParticleKind::inlet);
        }
    }
    const Vector2 uJet(s.jet.velocity, 0);
    const Vector2 u2(s.downstream.velocity, 0);
    addWater(solids, lat, 0, nx, level,
             [&](Scalar x) {
                 if (x >= s.jumpPosition) {
                     return u2;
                 }
                 return gate && x >= s.basin.gate->x ? uJet : u1;
             },
             b);
    for (Label i = 0; i < s.outflowLayers; ++i) {
        for (Label j = 0; j < latticeRows(s.downstream.depth, dx); ++j) {
            b.add(Vector2(nx * dx + centre(i, dx), bedOut + centre(j, dx)), u2,
                  bedOut + s.downstream.depth, ParticleKind::outlet);
        }
    }
    return out;
}

GeneratedParticles generateBasinTank(const TankSpec& t) {
    require(t.dx > 0 && t.length > 0 && t.depth > 0 && t.wallHeight > 0,
            "dx, length, depth and wallHeight must be positive");
    const Scalar dx = t.dx;
    const int nw = t.nWallLayers;
    const Label nx = latticeColumns(t.length, dx);
    const SolidGeometry solids = tankSolids(t);
    Lattice lat;
    lat.dx = dx;
    lat.y0 = 0;
    lat.i0 = -nw;
    lat.i1 = nx + nw;
    lat.j0 = rowAbove(lowestBed(t.basin.bed) - nw * dx, 0, dx);
    lat.j1 = rowAbove(t.wallHeight, 0, dx);
    const auto level = [&](Scalar x) {
        return (t.column && x < t.column->length) ? t.column->depth : t.depth;
    };
    GeneratedParticles out;
    Hydrostatic b{out.particles, t.fluid, dx * dx};
    out.patches = addGhosts(solids, lat, nw, level, b);
    addWater(solids, lat, 0, nx, level, [](Scalar) { return Vector2(0, 0); }, b);
    return out;
}

Box basinChannelDomain(const ChannelSpec& s) {
    const Scalar dx = s.dx;
    const Label nx = latticeColumns(s.length, dx);
    const int nw = s.nWallLayers;
    const Scalar bedIn = bedLevel(s.basin.bed, 0);
    Box box;
    box.min = Vector2(centre(-(s.inflowLayers + nw), dx) - dx,
                      bedIn + centre(rowAbove(lowestBed(s.basin.bed) - nw * dx, bedIn, dx), dx) -
                          dx);
    // As channelDomain: up to at least 3 times the largest depth above the highest bed.
    const Scalar hMax = std::max({s.upstream.depth, s.downstream.depth, s.jet.depth});
    Scalar highest = bedIn;
    for (const Vector2& p : s.basin.bed) {
        highest = std::max(highest, p.y());
    }
    box.max = Vector2(centre(nx + s.outflowLayers + nw - 1, dx) + dx,
                      bedIn + std::ceil((std::max(s.top, highest + 3 * hMax) - bedIn) / dx - 1e-9) *
                                  dx);
    return box;
}

Box basinTankDomain(const TankSpec& t) {
    const Scalar dx = t.dx;
    const Label nx = latticeColumns(t.length, dx);
    const int nw = t.nWallLayers;
    Box box;
    box.min = Vector2(centre(-nw, dx) - dx,
                      centre(rowAbove(lowestBed(t.basin.bed) - nw * dx, 0, dx), dx) - dx);
    const Scalar hMax = t.column ? std::max(t.depth, t.column->depth) : t.depth;
    box.max = Vector2(centre(nx + nw - 1, dx) + dx,
                      std::ceil(std::max(3 * hMax, t.wallHeight + dx) / dx - 1e-9) * dx);
    return box;
}

} // namespace wcsph::generation
