#include "generation/CaseGeometry.hpp"

#include "generation/ChannelGeometry.hpp"
#include "io/dictionary/DictionaryChecks.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace wcsph::generation {

using io::Dictionary;
using io::getAtLeastOrDefault;
using io::getGreaterThan;
using io::getGreaterThanOrDefault;

namespace {

/// A number in a message (6 significant digits).
std::string str(Scalar v) { return io::showValue(v); }

/// Above this the tool refuses: a typo in dx (1e-5 for 1e-3) would otherwise fill the memory.
constexpr double maxParticles = 5e7;

/// A depth must hold at least one lattice row: (0 + 0.5) dx < depth.
void checkRows(const Dictionary& d, const std::string& key, Scalar depth, Scalar dx) {
    if (latticeRows(depth, dx) < 1) {
        throw d.error(key, "depth " + str(depth) + " holds no particle row at dx = " + str(dx) +
                               " (it must exceed dx/2)");
    }
}

/// The given length when it is a whole number of dx (to round-off), else nx dx.
Scalar wholeLength(Scalar given, int nx, Scalar dx) {
    return std::abs(nx * dx - given) <= 1e-9 * given ? given : nx * dx;
}

void parseChannel(const Dictionary& d, CaseGeometry& in) {
    d.checkKeys({"type", "dx", "nWallLayers", "c0", "soundSpeedFactor", "length", "height",
                 "jumpPosition", "upstream", "downstream", "inflow", "outflow"});
    auto& c = in.channel;
    c.dx = getGreaterThan(d, "dx", 0.0);
    c.nWallLayers = getAtLeastOrDefault(d, "nWallLayers", 1, 4);
    in.lengthGiven = getGreaterThan(d, "length", 0.0);
    const int nx = latticeColumns(in.lengthGiven, c.dx);
    c.length = wholeLength(in.lengthGiven, nx, c.dx);
    if (c.length != in.lengthGiven) {
        in.warnings.push_back("length " + str(in.lengthGiven) + " is not a whole number of dx = " +
                              str(c.dx) + ": using " + str(c.length));
    }

    const Dictionary& up = d.subDict("upstream");
    up.checkKeys({"depth", "velocity"});
    c.upstream.depth = getGreaterThan(up, "depth", 0.0);
    c.upstream.velocity = getGreaterThan(up, "velocity", 0.0);
    checkRows(up, "depth", c.upstream.depth, c.dx);

    const Scalar g = -in.g.y();
    const Dictionary down = d.subDictOrEmpty("downstream");
    down.checkKeys({"depth", "velocity"});
    in.downstreamDepthGiven = down.found("depth");
    in.downstreamVelocityGiven = down.found("velocity");
    c.downstream.depth = in.downstreamDepthGiven
                             ? getGreaterThan(down, "depth", 0.0)
                             : belangerDepth(c.upstream.depth, c.upstream.velocity, g);
    c.downstream.velocity = in.downstreamVelocityGiven
                                ? getGreaterThan(down, "velocity", 0.0)
                                : c.upstream.depth * c.upstream.velocity / c.downstream.depth;
    checkRows(in.downstreamDepthGiven ? down : d, in.downstreamDepthGiven ? "depth" : "upstream",
              c.downstream.depth, c.dx);

    const Scalar hMax = std::max(c.upstream.depth, c.downstream.depth);
    if (d.found("height")) {
        in.channelHeight = getGreaterThan(d, "height", 0.0);
        if (c.upstream.depth >= in.channelHeight) {
            throw up.error("depth", "upstream depth " + str(c.upstream.depth) +
                                        " must be below the channel height " +
                                        str(in.channelHeight));
        }
        if (c.downstream.depth >= in.channelHeight) {
            throw (in.downstreamDepthGiven ? down : d)
                .error(in.downstreamDepthGiven ? "depth" : "height",
                       "downstream depth " + str(c.downstream.depth) +
                           " must be below the channel height " + str(in.channelHeight));
        }
    } else {
        in.channelHeight = 3 * hMax;
    }

    c.jumpPosition = d.found("jumpPosition") ? d.get<Scalar>("jumpPosition") : 0.5 * c.length;
    if (!(c.jumpPosition > 0 && c.jumpPosition < c.length)) {
        throw d.error("jumpPosition", "must lie inside the flume (0, " + str(c.length) +
                                          "), found " + str(c.jumpPosition));
    }
    const Dictionary inflow = d.subDictOrEmpty("inflow");
    inflow.checkKeys({"layers"});
    c.inflowLayers = getAtLeastOrDefault(inflow, "layers", 1, 4);
    const Dictionary outflow = d.subDictOrEmpty("outflow");
    outflow.checkKeys({"layers"});
    c.outflowLayers = getAtLeastOrDefault(outflow, "layers", 1, 4);

    const double estimate =
        (nx + c.inflowLayers + c.outflowLayers + 2.0 * c.nWallLayers) *
        (c.nWallLayers + hMax / c.dx);
    if (estimate > maxParticles) {
        throw d.error("dx", "dx = " + str(c.dx) + " over a length of " + str(in.lengthGiven) +
                                " m and a depth of " + str(hMax) + " m gives about " +
                                str(estimate) + " particles, more than the limit " +
                                str(maxParticles) + " (check dx and length)");
    }

    in.waveSpeed = channelWaveSpeed(c.upstream, c.downstream, g);
    const Scalar fr1 = froudeNumber(c.upstream.velocity, c.upstream.depth, g);
    if (fr1 <= 1) {
        in.warnings.push_back("upstream Froude number " + str(fr1) +
                              " <= 1: the inflow is not supercritical, no jump can form");
    }
}

void parseTank(const Dictionary& d, CaseGeometry& in) {
    d.checkKeys({"type", "dx", "nWallLayers", "c0", "soundSpeedFactor", "length", "depth",
                 "wallHeight", "column"});
    auto& t = in.tank;
    t.dx = getGreaterThan(d, "dx", 0.0);
    t.nWallLayers = getAtLeastOrDefault(d, "nWallLayers", 1, 4);
    in.lengthGiven = getGreaterThan(d, "length", 0.0);
    const int nx = latticeColumns(in.lengthGiven, t.dx);
    t.length = wholeLength(in.lengthGiven, nx, t.dx);
    if (t.length != in.lengthGiven) {
        in.warnings.push_back("length " + str(in.lengthGiven) + " is not a whole number of dx = " +
                              str(t.dx) + ": using " + str(t.length));
    }
    t.depth = getGreaterThan(d, "depth", 0.0);
    checkRows(d, "depth", t.depth, t.dx);
    if (d.isDict("column")) {
        const Dictionary& col = d.subDict("column");
        col.checkKeys({"length", "depth"});
        DamColumn c;
        c.length = getGreaterThan(col, "length", 0.0);
        c.depth = getGreaterThan(col, "depth", 0.0);
        if (c.length >= t.length) {
            throw col.error("length", "the column must end inside the tank (length < " +
                                          str(t.length) + "), found " + str(c.length));
        }
        checkRows(col, "depth", c.depth, t.dx);
        t.column = c;
    } else if (d.found("column")) {
        throw d.error("column", "expected a sub-dictionary { length ...; depth ...; }");
    }
    const Scalar hMax = t.column ? std::max(t.depth, t.column->depth) : t.depth;
    if (d.found("wallHeight")) {
        t.wallHeight = getGreaterThan(d, "wallHeight", 0.0);
        if (hMax >= t.wallHeight) {
            throw d.error("wallHeight", "must be above the water depth " + str(hMax) +
                                            ", found " + str(t.wallHeight));
        }
    } else {
        t.wallHeight = defaultWallHeight(t);
    }
    const double estimate =
        (nx + 2.0 * t.nWallLayers) * (t.nWallLayers + t.wallHeight / t.dx);
    if (estimate > maxParticles) {
        throw d.error("dx", "dx = " + str(t.dx) + " over a length of " + str(in.lengthGiven) +
                                " m and walls " + str(t.wallHeight) + " m high gives about " +
                                str(estimate) + " particles, more than the limit " +
                                str(maxParticles) + " (check dx and length)");
    }
    in.waveSpeed = tankWaveSpeed(t.depth, t.column, -in.g.y());
}

} // namespace

void readCaseGeometry(const Dictionary& gen, const Dictionary& phys,
                      const Dictionary* sphSchemes, CaseGeometry& in) {

    // constant/physicalProperties: gravity first, the geometry's hydraulics need it.
    phys.checkKeys({"rho0", "g", "nu"});
    in.rho0 = getGreaterThan(phys, "rho0", 0.0);
    in.g = phys.get<Vector2>("g");
    if (!(in.g.y() < 0) || !in.g.allFinite()) {
        throw phys.error("g", "gravity must point down the y axis (bed at y = 0), e.g. "
                              "(0 -9.81), found (" + str(in.g.x()) + " " + str(in.g.y()) + ")");
    }
    if (in.g.x() != 0) {
        in.warnings.push_back("g has an x component " + str(in.g.x()) +
                              ": the initial state is hydrostatic along y only");
    }
    if (phys.found("nu") && !(phys.get<Scalar>("nu") >= 0)) {
        throw phys.error("nu", "must not be negative");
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
        if (in.c0 < 10 * in.waveSpeed) {
            in.warnings.push_back("c0 = " + str(in.c0) + " is below 10 times the largest wave "
                                  "speed " + str(in.waveSpeed) + ": density errors above 1%");
        }
    } else {
        in.soundSpeedFactor = getGreaterThanOrDefault(gen, "soundSpeedFactor", 0.0, 10.0);
        in.c0 = in.soundSpeedFactor * in.waveSpeed;
    }
    HydrostaticParams fluid{in.rho0, -in.g.y(), in.c0};
    in.channel.fluid = fluid;
    in.tank.fluid = fluid;

    if (sphSchemes) {
        in.hByDx = getGreaterThanOrDefault(*sphSchemes, "hByDx", 0.0, 4.0 / 3.0);
    }
}

ChannelHydraulics channelHydraulics(const CaseGeometry& in) {
    const auto& c = in.channel;
    const Scalar g = -in.g.y();
    ChannelHydraulics hy;
    hy.fr1 = froudeNumber(c.upstream.velocity, c.upstream.depth, g);
    hy.belangerDepth = belangerDepth(c.upstream.depth, c.upstream.velocity, g);
    hy.continuityDepth = c.upstream.depth * c.upstream.velocity / c.downstream.velocity;
    hy.relativeDifference =
        std::abs(hy.belangerDepth - hy.continuityDepth) / hy.belangerDepth;
    return hy;
}

ParticleSet generate(const CaseGeometry& in) {
    return in.type == CaseType::channel ? generateChannel(in.channel) : generateTank(in.tank);
}

} // namespace wcsph::generation
