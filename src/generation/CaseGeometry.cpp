#include "generation/CaseGeometry.hpp"

#include "core/Limits.hpp"
#include "generation/BasinGeometry.hpp"
#include "generation/BasinInput.hpp"
#include "generation/ChannelGeometry.hpp"
#include "io/dictionary/DictionaryChecks.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace wcsph::generation {

using io::Dictionary;
using io::getGreaterThan;

namespace {

/// A number in a message (6 significant digits).
std::string str(Scalar v) { return io::showValue(v); }

constexpr double maxParticles = limits::maxParticles;

/// A layer count (walls, buffers): 1 .. 20, default 4.
int layers(const Dictionary& d, const std::string& key) {
    return io::getInRangeOrDefault(d, key, limits::minLayers, limits::maxLayers, 4);
}

/// A velocity of a flow state: > 0 and at most limits::maxVelocity.
Scalar velocity(const Dictionary& d, const std::string& key) {
    const Scalar v = getGreaterThan(d, key, 0.0);
    if (v > limits::maxVelocity) {
        throw d.error(key, str(v) + " m/s is outside the range 0 .. " +
                               str(limits::maxVelocity) + " m/s");
    }
    return v;
}

/// The inflow speed U1 from the one entry of 'up' that gives it (velocity, froude or
/// discharge, with the depth h1), into 'given'. None or more than one is an error: at the
/// 'upstream' line for none, at the later entry for two.
Scalar upstreamVelocity(const Dictionary& d, const Dictionary& up, Scalar h1, Scalar g,
                        UpstreamGiven& given) {
    std::vector<UpstreamGiven> found;
    for (UpstreamGiven k :
         {UpstreamGiven::velocity, UpstreamGiven::froude, UpstreamGiven::discharge}) {
        if (up.found(upstreamKeyword(k))) {
            found.push_back(k);
        }
    }
    if (found.empty()) {
        throw d.error("upstream", "give the inflow speed with one of velocity (U1 [m/s]), "
                                  "froude (Fr1 = U1 / sqrt(g h1)) or discharge (q = h1 U1 "
                                  "[m2/s])");
    }
    if (found.size() > 1) {
        // Name the entry written last: the first one stays the user's choice.
        std::sort(found.begin(), found.end(), [&](UpstreamGiven a, UpstreamGiven b) {
            return up.line(upstreamKeyword(a)) < up.line(upstreamKeyword(b));
        });
        const std::string first = upstreamKeyword(found[0]);
        throw up.error(upstreamKeyword(found[1]),
                       "give only one of velocity, froude and discharge: " + first +
                           " is given too (line " + std::to_string(up.line(first)) + ")");
    }
    given = found.front();
    const std::string key = upstreamKeyword(given);
    Scalar u = 0;
    switch (given) {
    case UpstreamGiven::velocity:
        return velocity(up, key);
    case UpstreamGiven::froude:
        u = getGreaterThan(up, key, 0.0) * std::sqrt(g * h1);
        break;
    case UpstreamGiven::discharge:
        u = getGreaterThan(up, key, 0.0) / h1;
        break;
    case UpstreamGiven::gate: // not an entry: set by the caller
        break;
    }
    if (!(std::isfinite(u) && u > 0 && u <= limits::maxVelocity)) {
        throw up.error(key, "gives the inflow velocity U1 = " + str(u) + " m/s over the depth " +
                                str(h1) + " m, outside the range 0 .. " +
                                str(limits::maxVelocity) + " m/s");
    }
    return u;
}

/// A jump needs a supercritical inflow: Fr1 > 1, else the error names the entry given.
void checkSupercritical(const Dictionary& up, UpstreamGiven given, Scalar h1, Scalar u1,
                        Scalar g) {
    const std::string key = upstreamKeyword(given);
    const Scalar critical = std::sqrt(g * h1); // the speed at Fr1 = 1
    if (given == UpstreamGiven::froude) {
        const Scalar fr = up.get<Scalar>(key);
        if (!(fr > 1)) {
            throw up.error(key, "must be greater than 1 (a supercritical inflow: no jump forms "
                                "otherwise), found " + str(fr));
        }
        return;
    }
    const Scalar fr = froudeNumber(u1, h1, g);
    if (fr > 1) {
        return;
    }
    const std::string what =
        given == UpstreamGiven::velocity
            ? "U1 = " + str(u1) + " m/s"
            : "q = " + str(up.get<Scalar>(key)) + " m2/s (U1 = " + str(u1) + " m/s)";
    const std::string least = given == UpstreamGiven::velocity
                                  ? "a velocity above sqrt(g h1) = " + str(critical) + " m/s"
                                  : "a discharge above h1 sqrt(g h1) = " +
                                        str(h1 * critical) + " m2/s";
    throw up.error(key, what + " over the depth h1 = " + str(h1) + " m gives Fr1 = " + str(fr) +
                            " <= 1: the inflow is subcritical and no jump can form; give " +
                            least);
}

/// A depth must hold at least one lattice row: (0 + 0.5) dx < depth.
void checkRows(const Dictionary& d, const std::string& key, Scalar depth, Scalar dx) {
    if (!(depth > 0.5 * dx) || latticeRows(depth, dx) < 1) {
        throw d.error(key, "depth " + str(depth) + " holds no particle row at dx = " + str(dx) +
                               " (it must exceed dx/2)");
    }
}

/// The given length when it is a whole number of dx (to round-off), else nx dx.
Scalar wholeLength(Scalar given, Label nx, Scalar dx) {
    return std::abs(static_cast<Scalar>(nx) * dx - given) <= 1e-9 * given
               ? given
               : static_cast<Scalar>(nx) * dx;
}

/// One term of the particle-count estimate: a count of columns or rows, and the entry
/// (file, line, keyword) that sets it.
struct Term {
    const Dictionary* dict;
    std::string key;
    double count; ///< columns or rows, in double (no overflow)
    bool lattice; ///< a length over dx (dx is to blame when both directions are fine)
};

/// The estimate (sum of the column terms) x (sum of the row terms), in double, refused
/// above the particle limit naming the entry whose term dominates: dx when both directions
/// are finely resolved (each over sqrt(limit)), else the largest term of the larger factor.
void checkParticleCount(const std::vector<Term>& cols, const std::vector<Term>& rows,
                        const Dictionary& dxDict, const std::string& what) {
    double nc = 0, nr = 0;
    for (const Term& t : cols) {
        nc += t.count;
    }
    for (const Term& t : rows) {
        nr += t.count;
    }
    const double estimate = nc * nr;
    if (estimate <= maxParticles) {
        return;
    }
    const auto largest = [](const std::vector<Term>& ts) {
        const Term* m = &ts.front();
        for (const Term& t : ts) {
            if (t.count > m->count) {
                m = &t;
            }
        }
        return m;
    };
    const Term* c = largest(cols);
    const Term* r = largest(rows);
    const Dictionary* dict = &dxDict;
    std::string key = "dx";
    if (!(c->lattice && r->lattice && c->count > std::sqrt(maxParticles) &&
          r->count > std::sqrt(maxParticles))) {
        const Term* t = c->count >= r->count ? c : r;
        dict = t->dict;
        key = t->key;
    }
    throw dict->error(key, what + " gives about " +
                               (std::isfinite(estimate) ? str(estimate) : std::string("1e+308 or more")) +
                               " particles, more than the limit " + str(maxParticles) +
                               " (check " + key + ")");
}

/// The cell grid of the solver over the box (cells of 2 h, the smallest kernel support),
/// refused above the limit naming the entry that sets the top of the box.
void checkCells(const Box& box, Scalar h, const Dictionary& d, const std::string& key,
                Scalar top) {
    const double cells =
        limits::cellGridCells(box.max.x() - box.min.x(), box.max.y() - box.min.y(), 2 * h);
    if (!(cells <= limits::maxCells)) {
        throw d.error(key, str(top) + " m at h = " + str(h) + " gives a cell grid of about " +
                               str(cells) + " cells, more than the limit " +
                               str(limits::maxCells));
    }
}

void parseChannel(const Dictionary& d, CaseGeometry& in) {
    d.checkKeys({"type", "dx", "nWallLayers", "c0", "soundSpeedFactor", "length", "height",
                 "jumpPosition", "upstream", "downstream", "inflow", "outflow", "bed", "blocks",
                 "gate"});
    auto& c = in.channel;
    c.dx = getGreaterThan(d, "dx", 0.0);
    c.nWallLayers = layers(d, "nWallLayers");
    in.lengthGiven = getGreaterThan(d, "length", 0.0);
    c.basin = readBasin(d, true, c.dx, c.nWallLayers, in.warnings);
    const bool gate = c.basin.gate.has_value();

    const Scalar g = -in.g.y();
    const Dictionary& up = d.subDict("upstream");
    up.checkKeys({"depth", "velocity", "froude", "discharge"});
    c.upstream.depth = getGreaterThan(up, "depth", 0.0);
    if (gate && !up.found("velocity") && !up.found("froude") && !up.found("discharge")) {
        // The reservoir's discharge from the energy equation through the gate.
        const GateSpec& gt = *c.basin.gate;
        if (!(c.upstream.depth > gt.contraction * gt.opening)) {
            throw up.error("depth", "the reservoir depth " + str(c.upstream.depth) +
                                        " m must exceed the contracted jet Cc a = " +
                                        str(gt.contraction * gt.opening) + " m");
        }
        in.upstreamGiven = UpstreamGiven::gate;
        c.upstream.velocity =
            gateDischarge(c.upstream.depth, gt.opening, gt.contraction, g) / c.upstream.depth;
    } else {
        c.upstream.velocity = upstreamVelocity(d, up, c.upstream.depth, g, in.upstreamGiven);
    }
    if (gate) {
        // The jet at the vena contracta carries the reservoir's discharge.
        const GateSpec& gt = *c.basin.gate;
        c.jet.depth = gt.contraction * gt.opening;
        c.jet.velocity = c.upstream.depth * c.upstream.velocity / c.jet.depth;
        if (!(froudeNumber(c.jet.velocity, c.jet.depth, g) > 1)) {
            throw up.error(upstreamKeyword(in.upstreamGiven),
                           "the discharge " + str(c.upstream.depth * c.upstream.velocity) +
                               " m2/s through the contracted depth Cc a = " + str(c.jet.depth) +
                               " m gives a subcritical jet (Fr = " +
                               str(froudeNumber(c.jet.velocity, c.jet.depth, g)) +
                               "): no free jump forms below the gate; raise the discharge or "
                               "leave it out (the energy equation sets it)");
        }
    }
    const std::string upKey = upstreamKeyword(in.upstreamGiven); // the entry that set U1
    const Dictionary down = d.subDictOrEmpty("downstream");
    down.checkKeys({"depth", "velocity"});
    in.downstreamDepthGiven = down.found("depth");
    in.downstreamVelocityGiven = down.found("velocity");
    if (in.downstreamDepthGiven) {
        c.downstream.depth = getGreaterThan(down, "depth", 0.0);
    }
    if (in.downstreamVelocityGiven) {
        c.downstream.velocity = velocity(down, "velocity");
    }
    const Dictionary inflow = d.subDictOrEmpty("inflow");
    inflow.checkKeys({"layers", "variableHeightFlowRate"});
    c.inflowLayers = layers(inflow, "layers");
    if (inflow.found("variableHeightFlowRate")) {
        if (!inflow.isDict("variableHeightFlowRate")) {
            throw inflow.error("variableHeightFlowRate",
                               "must be a dictionary: variableHeightFlowRate { } (the default "
                               "band) or variableHeightFlowRate { band <m>; }");
        }
        const Dictionary& vh = inflow.subDict("variableHeightFlowRate");
        vh.checkKeys({"band"});
        // Ten spacings: the volume depth of a band moves by dx/10 per particle that enters
        // or leaves it, small against the half row at which the rows change.
        c.inflowLevelBand = vh.found("band") ? getGreaterThan(vh, "band", 0.0) : 10 * c.dx;
        if (!(c.inflowLevelBand >= c.dx)) {
            throw vh.error("band", "must be at least one spacing dx = " + str(c.dx) +
                                       " m, found " + str(c.inflowLevelBand) + " m");
        }
    }
    const Dictionary outflow = d.subDictOrEmpty("outflow");
    outflow.checkKeys({"layers", "tailgate"});
    c.outflowLayers = layers(outflow, "layers");
    in.tailgate = outflow.found("tailgate");
    if (in.tailgate) {
        if (!outflow.isDict("tailgate")) {
            throw outflow.error("tailgate", "must be a dictionary: tailgate { } (the default "
                                            "time scale) or tailgate { timeScale <s>; }");
        }
        const Dictionary& tg = outflow.subDict("tailgate");
        tg.checkKeys({"timeScale"});
        if (tg.found("timeScale")) {
            c.tailgateTimeScale = getGreaterThan(tg, "timeScale", 0.0);
            if (!(c.tailgateTimeScale <= limits::maxTailgateTimeScale)) {
                throw tg.error("timeScale", "must be at most " +
                                                str(limits::maxTailgateTimeScale) +
                                                " s, found " + str(c.tailgateTimeScale));
            }
        }
    }
    in.heightGiven = d.found("height");
    if (in.heightGiven) {
        in.channelHeight = getGreaterThan(d, "height", 0.0);
    }

    // The particle count, in double, before any lattice count is converted to an integer.
    const Scalar dx = c.dx;
    const auto checkCount = [&](Scalar hMax, const Dictionary& depthDict,
                                const std::string& depthKey) {
        checkParticleCount(
            {{&d, "length", in.lengthGiven / dx, true},
             {&inflow, "layers", double(c.inflowLayers), false},
             {&outflow, "layers", double(c.outflowLayers), false},
             {&d, "nWallLayers", 2.0 * c.nWallLayers, false}},
            {{&depthDict, depthKey, hMax / dx, true},
             {&d, "nWallLayers", double(c.nWallLayers), false}},
            d,
            "dx = " + str(dx) + " over a length of " + str(in.lengthGiven) +
                " m and a depth of " + str(hMax) + " m");
    };
    if (in.downstreamDepthGiven && c.downstream.depth > c.upstream.depth) {
        checkCount(c.downstream.depth, down, "depth");
    } else {
        checkCount(c.upstream.depth, up, "depth");
    }
    // Refused before Belanger's depth (which a subcritical Fr1 would make below h1).
    if (!gate) {
        checkSupercritical(up, in.upstreamGiven, c.upstream.depth, c.upstream.velocity, g);
    }
    if (c.inflowLevelBand > 0) {
        const Dictionary& vh = inflow.subDict("variableHeightFlowRate");
        if (!gate) {
            throw inflow.error("variableHeightFlowRate",
                               "is for a subcritical inflow (the reservoir upstream of a gate); "
                               "this inflow is supercritical (Fr1 = " +
                                   str(froudeNumber(c.upstream.velocity, c.upstream.depth, g)) +
                                   "): nothing downstream sets its level, so it imposes both "
                                   "its depth and its velocity");
        }
        const Scalar bandEnd = variableHeightBandStart(c) + c.inflowLevelBand;
        if (!(bandEnd <= c.basin.gate->x)) {
            throw vh.found("band")
                ? vh.error("band", "the level band x = " + str(variableHeightBandStart(c)) +
                                       " .. " + str(bandEnd) + " m reaches the gate at x = " +
                                       str(c.basin.gate->x) + " m")
                : inflow.error("variableHeightFlowRate",
                               "its default band of 10 dx (x = " +
                                   str(variableHeightBandStart(c)) + " .. " + str(bandEnd) +
                                   " m) reaches the gate at x = " + str(c.basin.gate->x) +
                                   " m; give a shorter band { band <m>; }");
        }
    }
    // The supercritical state the jump starts from: the inflow, or the gate's jet.
    const FlowState& supercritical = gate ? c.jet : c.upstream;

    if (!in.downstreamDepthGiven) {
        c.downstream.depth = belangerDepth(supercritical.depth, supercritical.velocity, g);
        if (!(std::isfinite(c.downstream.depth) && c.downstream.depth > 0.5 * dx)) {
            throw up.error(upKey,
                           "U1 = " + str(c.upstream.velocity) + " m/s over the depth " +
                               str(c.upstream.depth) + " m gives a downstream (Belanger) depth "
                               "of " + str(c.downstream.depth) + " m, which holds no particle "
                               "row at dx = " + str(dx) + " (upstream Froude number " +
                               str(froudeNumber(supercritical.velocity, supercritical.depth, g)) +
                               "); give downstream { depth ...; }");
        }
        checkCount(std::max(c.upstream.depth, c.downstream.depth), up, upKey);
    }
    if (!in.downstreamVelocityGiven) {
        c.downstream.velocity = c.upstream.depth * c.upstream.velocity / c.downstream.depth;
        if (!(std::isfinite(c.downstream.velocity) &&
              c.downstream.velocity <= limits::maxVelocity)) {
            throw (in.downstreamDepthGiven ? down : up)
                .error(in.downstreamDepthGiven ? "depth" : upKey,
                       "the downstream velocity by continuity h1 U1 / h2 = " +
                           str(c.downstream.velocity) + " m/s is outside the range 0 .. " +
                           str(limits::maxVelocity) + " m/s");
        }
    }

    const Label nx = latticeColumns(in.lengthGiven, dx);
    c.length = wholeLength(in.lengthGiven, nx, dx);
    if (c.length != in.lengthGiven) {
        in.warnings.push_back("length " + str(in.lengthGiven) + " is not a whole number of dx = " +
                              str(dx) + ": using " + str(c.length));
    }
    checkRows(up, "depth", c.upstream.depth, dx);
    checkRows(in.downstreamDepthGiven ? down : d, in.downstreamDepthGiven ? "depth" : "upstream",
              c.downstream.depth, dx);
    // The inflow buffer holds whole rows, so it imposes rows dx, not h1: at h1 / dx = 7.5 the
    // full jump ran with h1 and the discharge 7 % off (doc/validation.md, "Convergence").
    {
        const Label rows1 = latticeRows(c.upstream.depth, dx);
        const Scalar held = rows1 * dx;
        if (std::abs(held - c.upstream.depth) > 1e-6 * c.upstream.depth) {
            in.warnings.push_back(
                "upstream depth " + str(c.upstream.depth) + " is not a whole number of dx = " +
                str(dx) + ": the inflow holds " + std::to_string(rows1) + " rows, " +
                str(held) + " m (" + str(100 * (held / c.upstream.depth - 1)) +
                " %), and the discharge follows it; choose dx = h1 / n");
        }
    }

    if (in.heightGiven) {
        const std::string noHeightHint =
            " (or leave height out: the default is 3 max(h1, h2) or the upstream head)";
        if (c.upstream.depth >= in.channelHeight) {
            throw up.error("depth", "upstream depth " + str(c.upstream.depth) +
                                        " must be below the channel height " +
                                        str(in.channelHeight) + noHeightHint);
        }
        if (c.downstream.depth >= in.channelHeight) {
            throw (in.downstreamDepthGiven ? down : d)
                .error(in.downstreamDepthGiven ? "depth" : "height",
                       "downstream depth " + str(c.downstream.depth) +
                           " must be below the channel height " + str(in.channelHeight) +
                           noHeightHint);
        }
    } else {
        in.channelHeight = defaultChannelHeight(c, g);
    }

    c.jumpPosition = d.found("jumpPosition") ? d.get<Scalar>("jumpPosition") : 0.5 * c.length;
    if (!(c.jumpPosition > 0 && c.jumpPosition < c.length)) {
        throw d.error("jumpPosition", "must lie inside the flume (0, " + str(c.length) +
                                          "), found " + str(c.jumpPosition));
    }
    // The cells are checked for a default height too, naming what set it: the depths
    // (3 max(h1, h2)) or the inflow speed (the head E1 = h1 + U1^2 / 2g of a fast jet).
    const Scalar head = c.upstream.depth + c.upstream.velocity * c.upstream.velocity / (2 * g);
    const bool headSetsTop =
        !in.heightGiven && head > 3 * std::max(c.upstream.depth, c.downstream.depth);
    // A basin's top is the height above its highest bed point.
    c.top = in.channelHeight;
    if (c.basin.active()) {
        Scalar highest = 0;
        for (const Vector2& p : c.basin.bed) {
            highest = std::max(highest, p.y());
        }
        highest = std::max(highest, bedLevel(c.basin.bed, 0));
        c.top = highest + in.channelHeight;
        checkChannelBasin(d, c);
    }
    checkCells(caseDomain(in), in.h(), in.heightGiven ? d : up,
               in.heightGiven ? "height" : (headSetsTop ? upKey : std::string("depth")),
               in.channelHeight);

    if (in.tailgate && c.tailgateTimeScale == 0) {
        // The time a long wave takes to cross the subcritical reach: the tailgate then
        // corrects the volume no faster than the flume can pass the news upstream.
        c.tailgateTimeScale = (c.length - c.jumpPosition) / std::sqrt(g * c.downstream.depth);
    }

    in.waveSpeed = channelWaveSpeed(c.upstream, c.downstream, g);
    if (gate) {
        in.waveSpeed = std::max(in.waveSpeed, channelWaveSpeed(c.jet, c.jet, g));
    }
}

void parseTank(const Dictionary& d, CaseGeometry& in) {
    d.checkKeys({"type", "dx", "nWallLayers", "c0", "soundSpeedFactor", "length", "depth",
                 "wallHeight", "column", "bed", "blocks", "gate"});
    auto& t = in.tank;
    t.dx = getGreaterThan(d, "dx", 0.0);
    const Scalar dx = t.dx;
    t.nWallLayers = layers(d, "nWallLayers");
    t.basin = readBasin(d, false, dx, t.nWallLayers, in.warnings);
    in.lengthGiven = getGreaterThan(d, "length", 0.0);
    t.depth = getGreaterThan(d, "depth", 0.0);
    const Dictionary* colDict = nullptr;
    if (d.isDict("column")) {
        colDict = &d.subDict("column");
        colDict->checkKeys({"length", "depth"});
        DamColumn c;
        c.length = getGreaterThan(*colDict, "length", 0.0);
        c.depth = getGreaterThan(*colDict, "depth", 0.0);
        t.column = c;
    } else if (d.found("column")) {
        throw d.error("column", "expected a sub-dictionary { length ...; depth ...; }");
    }
    const bool columnHigher = t.column && t.column->depth > t.depth;
    const Scalar hMax = columnHigher ? t.column->depth : t.depth;
    const bool wallGiven = d.found("wallHeight");
    if (wallGiven) {
        t.wallHeight = getGreaterThan(d, "wallHeight", 0.0);
    } else {
        t.wallHeight = 1.5 * hMax; // defaultWallHeight, before the lattice rounding
    }
    // The particle count, in double, before any lattice count is converted to an integer.
    checkParticleCount(
        {{&d, "length", in.lengthGiven / dx, true},
         {&d, "nWallLayers", 2.0 * t.nWallLayers, false}},
        {{wallGiven ? &d : (columnHigher ? colDict : &d), wallGiven ? "wallHeight" : "depth",
          t.wallHeight / dx, true},
         {&d, "nWallLayers", double(t.nWallLayers), false}},
        d,
        "dx = " + str(dx) + " over a length of " + str(in.lengthGiven) + " m and walls " +
            str(t.wallHeight) + " m high");

    const Label nx = latticeColumns(in.lengthGiven, dx);
    t.length = wholeLength(in.lengthGiven, nx, dx);
    if (t.length != in.lengthGiven) {
        in.warnings.push_back("length " + str(in.lengthGiven) + " is not a whole number of dx = " +
                              str(dx) + ": using " + str(t.length));
    }
    checkRows(d, "depth", t.depth, dx);
    if (t.column) {
        if (t.column->length >= t.length) {
            throw colDict->error("length", "the column must end inside the tank (length < " +
                                               str(t.length) + "), found " +
                                               str(t.column->length));
        }
        checkRows(*colDict, "depth", t.column->depth, dx);
    }
    if (wallGiven) {
        if (hMax >= t.wallHeight) {
            throw d.error("wallHeight", "must be above the water depth " + str(hMax) +
                                            ", found " + str(t.wallHeight));
        }
    } else {
        t.wallHeight = defaultWallHeight(t);
    }
    if (t.basin.active()) {
        checkTankBasin(d, t);
    }
    in.waveSpeed = tankWaveSpeed(t.depth, t.column, -in.g.y());
}

} // namespace

void readCaseGeometry(const Dictionary& gen, const Dictionary& phys,
                      const Dictionary* sphSchemes, CaseGeometry& in) {
    if (sphSchemes) {
        in.hByDx = io::getInRangeOrDefault(*sphSchemes, "hByDx", 0.5, 4.0, 4.0 / 3.0);
    }

    // constant/physicalProperties: gravity first, the geometry's hydraulics need it.
    phys.checkKeys({"rho0", "g", "nu"});
    in.rho0 = getGreaterThan(phys, "rho0", 0.0);
    if (in.rho0 < limits::minRho0 || in.rho0 > limits::maxRho0) {
        throw phys.error("rho0", str(in.rho0) + " kg/m3 is outside the range " +
                                     str(limits::minRho0) + " .. " + str(limits::maxRho0) +
                                     " kg/m3");
    }
    in.g = phys.get<Vector2>("g");
    if (!(in.g.y() < 0) || !in.g.allFinite()) {
        throw phys.error("g", "gravity must point down the y axis (bed at y = 0), e.g. "
                              "(0 -9.81), found (" + str(in.g.x()) + " " + str(in.g.y()) + ")");
    }
    const Scalar gNorm = std::hypot(in.g.x(), in.g.y());
    if (!(gNorm >= limits::minGravity && gNorm <= limits::maxGravity)) {
        throw phys.error("g", "|g| = " + str(gNorm) + " m/s2 is outside the range " +
                                  str(limits::minGravity) + " .. " + str(limits::maxGravity) +
                                  " m/s2");
    }
    if (in.g.x() != 0) {
        in.warnings.push_back("g has an x component " + str(in.g.x()) +
                              ": the initial state is hydrostatic along y only");
    }
    if (phys.found("nu")) {
        const Scalar nu = phys.get<Scalar>("nu");
        if (!(nu >= 0)) {
            throw phys.error("nu", "must not be negative");
        }
        if (!(nu <= limits::maxNu)) {
            throw phys.error("nu", str(nu) + " m2/s is outside the range 0 .. " +
                                       str(limits::maxNu) + " m2/s");
        }
    }

    in.type = io::getEnum<CaseType>(gen, "type",
                                    {{"channel", CaseType::channel}, {"tank", CaseType::tank}});
    if (in.type == CaseType::channel) {
        parseChannel(gen, in);
    } else {
        parseTank(gen, in);
    }

    // Sound speed: given, or a factor times the largest wave speed (Mach 0.1 for 10).
    if (gen.found("c0") && gen.found("soundSpeedFactor")) {
        throw gen.error("soundSpeedFactor", "give either c0 or soundSpeedFactor, not both");
    }
    in.c0Given = gen.found("c0");
    if (in.c0Given) {
        in.c0 = getGreaterThan(gen, "c0", 0.0);
        if (!(in.c0 > in.waveSpeed && in.c0 <= limits::maxC0)) {
            throw gen.error("c0", str(in.c0) + " m/s is outside the range " +
                                      str(in.waveSpeed) + " (the largest wave speed) .. " +
                                      str(limits::maxC0) + " m/s");
        }
        if (in.c0 < 10 * in.waveSpeed) {
            in.warnings.push_back("c0 = " + str(in.c0) + " is below 10 times the largest wave "
                                  "speed " + str(in.waveSpeed) + ": density errors above 1%");
        }
    } else {
        in.soundSpeedFactor = io::getInRangeOrDefault(gen, "soundSpeedFactor",
                                                      limits::minSoundSpeedFactor,
                                                      limits::maxSoundSpeedFactor, 10.0);
        in.c0 = in.soundSpeedFactor * in.waveSpeed;
        if (!(in.c0 > 0 && in.c0 <= limits::maxC0)) {
            throw gen.error(gen.found("soundSpeedFactor") ? "soundSpeedFactor" : "type",
                            "c0 = " + str(in.soundSpeedFactor) + " x the largest wave speed " +
                                str(in.waveSpeed) + " m/s = " + str(in.c0) +
                                " m/s is outside the range 0 .. " + str(limits::maxC0) +
                                " m/s");
        }
    }
    HydrostaticParams fluid{in.rho0, -in.g.y(), in.c0};
    in.channel.fluid = fluid;
    in.tank.fluid = fluid;
}

const char* upstreamKeyword(UpstreamGiven g) {
    switch (g) {
    case UpstreamGiven::froude:
        return "froude";
    case UpstreamGiven::discharge:
        return "discharge";
    case UpstreamGiven::gate:
        return "depth";
    case UpstreamGiven::velocity:
        break;
    }
    return "velocity";
}

ChannelHydraulics channelHydraulics(const CaseGeometry& in) {
    const auto& c = in.channel;
    const Scalar g = -in.g.y();
    ChannelHydraulics hy;
    // With a gate the jump starts from the jet, not from the reservoir.
    const FlowState& s1 = c.basin.gate ? c.jet : c.upstream;
    hy.fr1 = froudeNumber(s1.velocity, s1.depth, g);
    hy.belangerDepth = belangerDepth(s1.depth, s1.velocity, g);
    hy.continuityDepth = s1.depth * s1.velocity / c.downstream.velocity;
    hy.relativeDifference =
        std::abs(hy.belangerDepth - hy.continuityDepth) / hy.belangerDepth;
    return hy;
}

bool hasBasin(const CaseGeometry& in) {
    return in.type == CaseType::channel ? in.channel.basin.active() : in.tank.basin.active();
}

std::vector<PatchRange> singlePatch(const CaseGeometry& in, const ParticleSet& ps) {
    return {{in.type == CaseType::channel ? "bed" : "walls", 0,
             static_cast<Label>(ps.count(ParticleKind::wall))}};
}

GeneratedParticles generatePatches(const CaseGeometry& in) {
    if (hasBasin(in)) {
        return in.type == CaseType::channel ? generateBasinChannel(in.channel)
                                            : generateBasinTank(in.tank);
    }
    GeneratedParticles out;
    out.particles =
        in.type == CaseType::channel ? generateChannel(in.channel) : generateTank(in.tank);
    out.patches = singlePatch(in, out.particles);
    return out;
}

ParticleSet generate(const CaseGeometry& in) { return generatePatches(in).particles; }

Box caseDomain(const CaseGeometry& in) {
    if (in.type == CaseType::channel) {
        return in.channel.basin.active() ? basinChannelDomain(in.channel)
                                         : channelDomain(in.channel, in.channelHeight);
    }
    return in.tank.basin.active() ? basinTankDomain(in.tank) : tankDomain(in.tank);
}

} // namespace wcsph::generation
