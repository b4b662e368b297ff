#include "generation/BasinInput.hpp"

#include "generation/BasinGeometry.hpp"
#include "generation/ChannelGeometry.hpp"
#include "generation/SolidGeometry.hpp"
#include "io/dictionary/DictionaryChecks.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace wcsph::generation {

using io::Dictionary;
using io::getGreaterThan;

namespace {

std::string str(Scalar v) { return io::showValue(v); }
std::string pt(const Vector2& p) { return "(" + str(p.x()) + " " + str(p.y()) + ")"; }

std::vector<Vector2> readBed(const Dictionary& d) {
    const auto bed = d.get<std::vector<Vector2>>("bed");
    if (bed.size() < 2) {
        throw d.error("bed", "give at least two points ((x y) (x y) ...), found " +
                                 std::to_string(bed.size()));
    }
    for (std::size_t k = 0; k < bed.size(); ++k) {
        if (!bed[k].allFinite()) {
            throw d.error("bed", "point " + std::to_string(k + 1) + " is not finite");
        }
        if (k == 0) {
            continue;
        }
        const Vector2& a = bed[k - 1];
        const Vector2& b = bed[k];
        if (b.x() < a.x()) {
            throw d.error("bed", "point " + std::to_string(k + 1) + " " + pt(b) +
                                     " lies upstream of point " + std::to_string(k) + " " +
                                     pt(a) + ": an overhang, which the bed does not support "
                                     "(x must not decrease along it; a vertical step repeats "
                                     "x; an overhanging structure is a block)");
        }
        if (b == a) {
            throw d.error("bed", "point " + std::to_string(k + 1) + " " + pt(b) +
                                     " repeats point " + std::to_string(k));
        }
        if (k >= 2 && bed[k - 2].x() == b.x()) {
            throw d.error("bed", "points " + std::to_string(k - 1) + " to " +
                                     std::to_string(k + 1) + " share x = " + str(b.x()) +
                                     ": a vertical step is two points, a wall of no "
                                     "thickness cannot be built");
        }
    }
    return bed;
}

/// A length of a block entry: > 0 (or >= 0 with zeroAllowed).
Scalar length(const Dictionary& b, const std::string& key, bool zeroAllowed = false) {
    const Scalar v = b.get<Scalar>(key);
    if (!std::isfinite(v) || v < 0 || (!zeroAllowed && v == 0)) {
        throw b.error(key, std::string("must be ") + (zeroAllowed ? "0 or more" : "positive") +
                               ", found " + str(v));
    }
    return v;
}

/// The outline of one block of 'blocks', its base on the bed.
BlockSpec readBlock(const Dictionary& blocks, const std::string& name,
                    const std::vector<Vector2>& bed) {
    if (!blocks.isDict(name)) {
        throw blocks.error(name, "expected a sub-dictionary { type rectangle | sill | polygon; "
                                 "... }");
    }
    const Dictionary& b = blocks.subDict(name);
    const std::string type = b.get<std::string>("type");
    BlockSpec out;
    out.name = name;
    if (name == "bed" || name == "gate" || name == "leftWall" || name == "rightWall") {
        throw blocks.error(name, "'" + name + "' is a reserved patch name; call the block "
                                 "something else");
    }
    if (type == "rectangle") {
        b.checkKeys({"type", "x", "width", "height"});
        const Scalar x = b.get<Scalar>("x");
        const Scalar w = length(b, "width");
        const Scalar h = length(b, "height");
        if (!std::isfinite(x)) {
            throw b.error("x", "must be a number");
        }
        const Scalar base = bedExtreme(bed, x, x + w, true);
        const Scalar top = bedExtreme(bed, x, x + w, false) + h;
        out.outline = {Vector2(x, base), Vector2(x + w, base), Vector2(x + w, top),
                       Vector2(x, top)};
    } else if (type == "sill") {
        b.checkKeys({"type", "x", "height", "crest", "upstreamSlope", "downstreamSlope"});
        const Scalar x = b.get<Scalar>("x");
        if (!std::isfinite(x)) {
            throw b.error("x", "must be a number");
        }
        const Scalar h = length(b, "height");
        const Scalar crest = b.found("crest") ? length(b, "crest", true) : 0.0;
        const Scalar m1 = b.found("upstreamSlope") ? length(b, "upstreamSlope", true) : 0.0;
        const Scalar m2 = b.found("downstreamSlope") ? length(b, "downstreamSlope", true) : 0.0;
        if (m1 > 20 || m2 > 20) {
            throw b.error(m1 > 20 ? "upstreamSlope" : "downstreamSlope",
                          "the faces are given as run over rise (H:V), 0 (vertical) to 20; "
                          "found " + str(std::max(m1, m2)));
        }
        const Scalar x1 = x + m1 * h, x2 = x1 + crest, x3 = x2 + m2 * h;
        if (!(x3 > x)) {
            throw b.error("crest", "a vertical-faced sill needs a crest width");
        }
        const Scalar base = bedExtreme(bed, x, x3, true);
        const Scalar top = bedExtreme(bed, x, x3, false) + h;
        // Toe, downstream foot, downstream crest edge, upstream crest edge; the repeated
        // corners of a vertical face or of no crest are removed below.
        out.outline = {Vector2(x, base), Vector2(x3, base), Vector2(x2, top), Vector2(x1, top)};
    } else if (type == "polygon") {
        b.checkKeys({"type", "points"});
        out.outline = b.get<std::vector<Vector2>>("points");
        if (out.outline.size() < 3) {
            throw b.error("points", "a polygon needs at least 3 points, found " +
                                        std::to_string(out.outline.size()));
        }
        for (const Vector2& p : out.outline) {
            if (!p.allFinite()) {
                throw b.error("points", "a point is not finite");
            }
        }
        if (selfIntersecting(out.outline)) {
            throw b.error("points", "the outline crosses itself (give the corners in order "
                                    "round the block)");
        }
        if (!(std::abs(signedArea(out.outline)) > 0)) {
            throw b.error("points", "the outline has no area");
        }
    } else {
        throw b.error("type", "unknown block type '" + type +
                                  "': choose rectangle, sill or polygon");
    }
    // Remove repeated corners a triangle-shaped sill may produce.
    out.outline.erase(std::unique(out.outline.begin(), out.outline.end()), out.outline.end());
    if (out.outline.size() >= 2 && out.outline.front() == out.outline.back()) {
        out.outline.pop_back();
    }
    // Sizes far below the lattice round to repeated corners (0.66 + 1e-300 is 0.66).
    if (out.outline.size() < 3 || !(std::abs(signedArea(out.outline)) > 0)) {
        throw blocks.error(name, "block '" + name + "' has no area at these sizes (its corners "
                                 "coincide in double precision)");
    }
    return out;
}

/// The x range of a block.
std::pair<Scalar, Scalar> xRange(const std::vector<Vector2>& pts) {
    Scalar lo = pts.front().x(), hi = lo;
    for (const auto& p : pts) {
        lo = std::min(lo, p.x());
        hi = std::max(hi, p.x());
    }
    return {lo, hi};
}

Scalar yTop(const std::vector<Vector2>& pts) {
    Scalar hi = pts.front().y();
    for (const auto& p : pts) {
        hi = std::max(hi, p.y());
    }
    return hi;
}

/// Blocks: inside (0, L) and below the top; warned when thinner than two ghost layers.
void checkBlocks(const Dictionary& d, const BasinSpec& basin, Scalar L, Scalar top, Scalar dx,
                 int nw) {
    if (basin.blocks.empty()) {
        return;
    }
    const Dictionary& blocks = d.subDict("blocks");
    for (const BlockSpec& b : basin.blocks) {
        const auto [lo, hi] = xRange(b.outline);
        if (!(lo > 0 && hi < L)) {
            throw blocks.error(b.name, "block '" + b.name + "' spans x = " + str(lo) + " .. " +
                                           str(hi) + " m, outside the flume (0, " + str(L) +
                                           ") m");
        }
        if (!(yTop(b.outline) < top)) {
            throw blocks.error(b.name, "block '" + b.name + "' reaches y = " +
                                           str(yTop(b.outline)) + " m, above the top of the "
                                           "grid " + str(top) + " m (raise height)");
        }
        Scalar low = std::numeric_limits<Scalar>::infinity(); // the deepest point below the bed
        for (const auto& p : b.outline) {
            low = std::min(low, p.y() - bedLevel(basin.bed, p.x()));
        }
        if (low < -(nw - 0.5) * dx) {
            throw blocks.error(b.name, "block '" + b.name + "' reaches " + str(-low) +
                                           " m below the bed, deeper than the ghost layers (" +
                                           str(nw * dx) + " m)");
        }
    }
}

} // namespace

Scalar gateDischarge(Scalar h0, Scalar opening, Scalar contraction, Scalar g) {
    const Scalar hc = contraction * opening;
    const Scalar r = hc / h0;
    return std::sqrt(2 * g * hc * hc * (h0 - hc) / (1 - r * r));
}

BasinSpec readBasin(const Dictionary& d, bool allowGate, Scalar dx, int nw,
                    std::vector<std::string>& warnings) {
    BasinSpec basin;
    if (d.found("bed")) {
        basin.bed = readBed(d);
    }
    if (d.found("blocks")) {
        if (!d.isDict("blocks")) {
            throw d.error("blocks", "expected a sub-dictionary of named blocks, e.g. blocks { "
                                    "endSill { type rectangle; x 1.1; width 0.02; height "
                                    "0.01; } }");
        }
        const Dictionary& blocks = d.subDict("blocks");
        for (const std::string& name : blocks.keys()) {
            basin.blocks.push_back(readBlock(blocks, name, basin.bed));
            const auto [lo, hi] = xRange(basin.blocks.back().outline);
            if (hi - lo < 2 * nw * dx) {
                warnings.push_back(
                    "block '" + name + "' is " + str(hi - lo) + " m long, less than two ghost "
                    "layers (" + str(2 * nw * dx) + " m): the ghosts of its two faces lie within "
                    "one kernel support, so the fluid on each side sees part of the other "
                    "side's pressure (doc/jumpGenerate.md, \"Thin structures\")");
            }
        }
    }
    if (d.found("gate")) {
        if (!allowGate) {
            throw d.error("gate", "a gate needs a channel (type channel): a tank has no inflow");
        }
        if (!d.isDict("gate")) {
            throw d.error("gate", "expected a sub-dictionary { x ...; opening ...; }");
        }
        const Dictionary& g = d.subDict("gate");
        g.checkKeys({"x", "opening", "thickness", "contraction", "lipWidth"});
        GateSpec gate;
        gate.x = g.get<Scalar>("x");
        if (!std::isfinite(gate.x)) {
            throw g.error("x", "must be a number");
        }
        gate.opening = g.get<Scalar>("opening");
        if (!(gate.opening > 0) || !std::isfinite(gate.opening)) {
            throw g.error("opening", "the gate's lip must be above the bed (opening > 0), "
                                     "found " + str(gate.opening) + ": a gate below the bed");
        }
        if (!(gate.opening > 1.5 * dx)) {
            throw g.error("opening", "the opening " + str(gate.opening) + " m holds less than "
                                     "one particle row and a half at dx = " + str(dx) +
                                     " m: the jet cannot be resolved");
        }
        gate.thickness = g.found("thickness") ? g.get<Scalar>("thickness") : 2 * nw * dx;
        if (!(gate.thickness > 0) || !std::isfinite(gate.thickness)) {
            throw g.error("thickness", "must be positive, found " + str(gate.thickness));
        }
        if (gate.thickness < 2 * nw * dx) {
            warnings.push_back(
                "the gate is " + str(gate.thickness) + " m thick, less than two ghost layers (" +
                str(2 * nw * dx) + " m): the reservoir's pressure reaches part of the "
                "downstream fluid through it (doc/jumpGenerate.md, \"Thin structures\")");
        }
        if (g.found("lipWidth")) {
            gate.lipWidth = g.get<Scalar>("lipWidth");
            if (!(gate.lipWidth > 0 && gate.lipWidth < gate.thickness)) {
                throw g.error("lipWidth", "the flat lip must be in (0, thickness = " +
                                              str(gate.thickness) + "), found " +
                                              str(gate.lipWidth));
            }
        }
        gate.contraction = g.found("contraction") ? g.get<Scalar>("contraction") : 0.61;
        if (!(gate.contraction > 0.3 && gate.contraction <= 1)) {
            throw g.error("contraction", "must be in (0.3, 1], found " + str(gate.contraction));
        }
        basin.gate = gate;
    }
    return basin;
}

void checkChannelBasin(const Dictionary& d, const ChannelSpec& s) {
    const BasinSpec& basin = s.basin;
    const Scalar dx = s.dx;
    const int nw = s.nWallLayers;
    const Scalar L = s.length;
    if (!basin.bed.empty()) {
        // Within reach of the flume: the lattice spans the bed's depth and its x range.
        for (const Vector2& p : basin.bed) {
            if (!(p.x() >= -L && p.x() <= 2 * L && std::abs(p.y()) <= L)) {
                throw d.error("bed", "point " + pt(p) + " lies far outside the flume (x in [" +
                                         str(-L) + ", " + str(2 * L) + "], |y| <= " + str(L) +
                                         " m, L the length)");
            }
        }
        // Level under both buffers and the ghost columns beyond them.
        const Scalar in0 = -(s.inflowLayers + nw) * dx;
        const Scalar out1 = L + (s.outflowLayers + nw) * dx;
        if (bedExtreme(basin.bed, in0, 0, true) != bedExtreme(basin.bed, in0, 0, false)) {
            throw d.error("bed", "the bed must be level under the inflow buffer (x = " +
                                     str(in0) + " .. 0 m, buffer and ghost columns): start the "
                                     "slope at x >= 0");
        }
        if (bedExtreme(basin.bed, L, out1, true) != bedExtreme(basin.bed, L, out1, false)) {
            throw d.error("bed", "the bed must be level under the outflow buffer (x = " +
                                     str(L) + " .. " + str(out1) + " m): end the slope at x <= " +
                                     str(L) + " m");
        }
        // The water above the bed everywhere in the flume at the start.
        std::vector<Scalar> xs = {0.5 * dx, L - 0.5 * dx, s.jumpPosition};
        for (const Vector2& p : basin.bed) {
            if (p.x() > 0 && p.x() < L) {
                xs.push_back(p.x());
            }
        }
        for (const Scalar x : xs) {
            const Scalar bed = bedLevel(basin.bed, x);
            const Scalar level = channelLevel(s, x);
            if (!(level - bed > 0.5 * dx)) {
                throw d.error("bed", "at x = " + str(x) + " m the bed (y = " + str(bed) +
                                         " m) is not below the initial water level " +
                                         str(level) + " m: water below the bed (lower the bed "
                                         "there or move jumpPosition)");
            }
        }
        Scalar hi = basin.bed.front().y();
        for (const Vector2& p : basin.bed) {
            hi = std::max(hi, p.y());
        }
        if (!(hi < s.top)) {
            throw d.error("bed", "the bed reaches y = " + str(hi) + " m, above the top of the "
                                     "grid " + str(s.top) + " m (raise height)");
        }
    }
    checkBlocks(d, basin, L, s.top, dx, nw);
    if (basin.gate) {
        const GateSpec& g = *basin.gate;
        const Dictionary& gd = d.subDict("gate");
        const Scalar reach = (nw + 1) * dx;
        if (!(g.x > reach && g.x + g.thickness < L - reach)) {
            throw gd.error("x", "the gate (x = " + str(g.x) + " .. " + str(g.x + g.thickness) +
                                    " m) must lie inside the flume, more than " + str(reach) +
                                    " m from both ends (0, " + str(L) + ") m");
        }
        if (!(s.jumpPosition > g.x + g.thickness)) {
            throw d.error("jumpPosition", "with a gate the jump starts downstream of it: "
                                          "jumpPosition must exceed " +
                                          str(g.x + g.thickness) + " m, found " +
                                          str(s.jumpPosition));
        }
        const Scalar lip = bedExtreme(basin.bed, g.x, g.x + g.thickness, false) + g.opening;
        const Scalar level = bedLevel(basin.bed, 0) + s.upstream.depth;
        if (!(level > lip + dx)) {
            const Dictionary& up = d.subDict("upstream");
            throw up.error("depth", "the reservoir level " + str(level) + " m does not reach "
                                    "above the gate's lip " + str(lip) + " m by a particle "
                                    "row: the gate would not hold the flow");
        }
        if (!(lip < s.top)) {
            throw gd.error("opening", "the gate's lip " + str(lip) + " m is above the top of "
                                      "the grid " + str(s.top) + " m");
        }
        for (const BlockSpec& b : basin.blocks) {
            const auto [lo, hi] = xRange(b.outline);
            if (hi > g.x && lo < g.x + g.thickness) {
                throw gd.error("x", "the gate overlaps block '" + b.name + "'");
            }
        }
    }
    // The solids must build: what the checks above let through and the polygons still
    // refuse is named at the entry that made them.
    try {
        (void)channelSolids(s);
    } catch (const Error& e) {
        throw d.error(!basin.blocks.empty() ? "blocks" : basin.gate ? "gate" : "bed", e.what());
    }
}

void checkTankBasin(const Dictionary& d, const TankSpec& t) {
    const BasinSpec& basin = t.basin;
    const Scalar dx = t.dx;
    const Scalar L = latticeColumns(t.length, dx) * dx;
    const Scalar hMax = t.column ? std::max(t.depth, t.column->depth) : t.depth;
    if (!basin.bed.empty()) {
        bool wet = false;
        Scalar hi = basin.bed.front().y();
        for (Label i = 0; i < latticeColumns(t.length, dx); ++i) {
            const Scalar x = (static_cast<Scalar>(i) + 0.5) * dx;
            wet = wet || bedLevel(basin.bed, x) + 0.5 * dx < t.depth;
        }
        for (const Vector2& p : basin.bed) {
            hi = std::max(hi, p.y());
        }
        if (!wet) {
            throw d.error("depth", "the water level " + str(t.depth) + " m is below the bed "
                                   "everywhere: water below the bed (depth is a level above "
                                   "y = 0 when a bed is given)");
        }
        if (!(hi < t.wallHeight)) {
            throw d.error("bed", "the bed reaches y = " + str(hi) + " m, above the side walls (" +
                                     str(t.wallHeight) + " m)");
        }
    }
    checkBlocks(d, basin, L, std::max(3 * hMax, t.wallHeight), dx, t.nWallLayers);
    for (const Vector2& p : basin.bed) {
        if (!(p.x() >= -L && p.x() <= 2 * L && std::abs(p.y()) <= L)) {
            throw d.error("bed", "point " + pt(p) + " lies far outside the tank (x in [" +
                                     str(-L) + ", " + str(2 * L) + "], |y| <= " + str(L) + " m)");
        }
    }
    try {
        (void)tankSolids(t);
    } catch (const Error& e) {
        throw d.error(!basin.blocks.empty() ? "blocks" : "bed", e.what());
    }
}

std::unique_ptr<SolidGeometry> readSolids(const Dictionary& props) {
    if (!props.isDict("solids")) {
        return nullptr;
    }
    const Dictionary& d = props.subDict("solids");
    auto g = std::make_unique<SolidGeometry>();
    for (const std::string& name : d.keys()) {
        const Dictionary& sd = d.subDict(name);
        SolidPolygon p;
        p.patch = g->addPatch(sd.get<std::string>("patch"));
        p.points = sd.get<std::vector<Vector2>>("points");
        for (const int v : sd.get<std::vector<int>>("dry")) {
            p.edgeDry.push_back(v != 0);
        }
        if (p.edgeDry.size() != p.points.size()) {
            throw sd.error("dry", "one flag per edge: " + std::to_string(p.points.size()) +
                                      " expected");
        }
        try {
            g->addSolid(p, name);
        } catch (const Error& e) {
            throw sd.error("points", e.what());
        }
    }
    g->finalise();
    return g;
}

Dictionary solidsDict(const SolidGeometry& g) {
    Dictionary d;
    int k = 0;
    for (const SolidPolygon& p : g.solids()) {
        Dictionary one;
        one.set("patch", g.patchNames()[static_cast<std::size_t>(p.patch)]);
        std::ostringstream pts, dry;
        pts << std::setprecision(15) << '(';
        dry << '(';
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            pts << (i ? " " : "") << '(' << p.points[i].x() << ' ' << p.points[i].y() << ')';
            dry << (i ? " " : "") << (p.edgeDry[i] ? 1 : 0);
        }
        pts << ')';
        dry << ')';
        one.set("points", pts.str());
        one.set("dry", dry.str());
        d.setDict("solid" + std::to_string(k++), one);
    }
    return d;
}

} // namespace wcsph::generation
