#include "JumpGenerateCase.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace wcsph::jumpGenerate {

namespace fs = std::filesystem;
using io::Dictionary;

namespace {

/// Above this the tool refuses: a typo in dx (1e-5 for 1e-3) would otherwise fill the memory.
constexpr double maxParticles = 5e7;

std::string str(Scalar v) {
    std::ostringstream os;
    os << std::setprecision(6) << v;
    return os.str();
}

Scalar positive(const Dictionary& d, const std::string& key) {
    const Scalar v = d.get<Scalar>(key);
    if (!(v > 0) || !std::isfinite(v)) {
        throw d.error(key, "must be greater than 0, found " + str(v));
    }
    return v;
}

Scalar positiveOrDefault(const Dictionary& d, const std::string& key, Scalar deflt) {
    return d.found(key) ? positive(d, key) : deflt;
}

int layersOrDefault(const Dictionary& d, const std::string& key, int deflt) {
    const int n = d.getOrDefault<int>(key, deflt);
    if (n < 1) {
        throw d.error(key, "must be at least 1, found " + std::to_string(n));
    }
    return n;
}

/// A depth must hold at least one lattice row: (0 + 0.5) dx < depth.
void checkRows(const Dictionary& d, const std::string& key, Scalar depth, Scalar dx) {
    if (boundaries::latticeRows(depth, dx) < 1) {
        throw d.error(key, "depth " + str(depth) + " holds no particle row at dx = " + str(dx) +
                               " (it must exceed dx/2)");
    }
}

/// The given length when it is a whole number of dx (to round-off), else nx dx.
Scalar wholeLength(Scalar given, int nx, Scalar dx) {
    return std::abs(nx * dx - given) <= 1e-9 * given ? given : nx * dx;
}

void parseChannel(const Dictionary& d, GenerateInput& in) {
    d.checkKeys({"type", "dx", "nWallLayers", "c0", "soundSpeedFactor", "length", "height",
                 "jumpPosition", "upstream", "downstream", "inflow", "outflow"});
    auto& c = in.channel;
    c.dx = positive(d, "dx");
    c.nWallLayers = layersOrDefault(d, "nWallLayers", 4);
    in.lengthGiven = positive(d, "length");
    const int nx = boundaries::latticeColumns(in.lengthGiven, c.dx);
    c.length = wholeLength(in.lengthGiven, nx, c.dx);
    if (c.length != in.lengthGiven) {
        in.warnings.push_back("length " + str(in.lengthGiven) + " is not a whole number of dx = " +
                              str(c.dx) + ": using " + str(c.length));
    }

    const Dictionary& up = d.subDict("upstream");
    up.checkKeys({"depth", "velocity"});
    c.upstream.depth = positive(up, "depth");
    c.upstream.velocity = positive(up, "velocity");
    checkRows(up, "depth", c.upstream.depth, c.dx);

    const Scalar g = -in.g.y();
    const Dictionary down = d.subDictOrEmpty("downstream");
    down.checkKeys({"depth", "velocity"});
    in.downstreamDepthGiven = down.found("depth");
    in.downstreamVelocityGiven = down.found("velocity");
    c.downstream.depth = in.downstreamDepthGiven
                             ? positive(down, "depth")
                             : boundaries::belangerDepth(c.upstream.depth, c.upstream.velocity, g);
    c.downstream.velocity = in.downstreamVelocityGiven
                                ? positive(down, "velocity")
                                : c.upstream.depth * c.upstream.velocity / c.downstream.depth;
    checkRows(in.downstreamDepthGiven ? down : d, in.downstreamDepthGiven ? "depth" : "upstream",
              c.downstream.depth, c.dx);

    const Scalar hMax = std::max(c.upstream.depth, c.downstream.depth);
    if (d.found("height")) {
        in.channelHeight = positive(d, "height");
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
    c.inflowLayers = layersOrDefault(inflow, "layers", 4);
    const Dictionary outflow = d.subDictOrEmpty("outflow");
    outflow.checkKeys({"layers"});
    c.outflowLayers = layersOrDefault(outflow, "layers", 4);

    const double estimate =
        (nx + c.inflowLayers + c.outflowLayers + 2.0 * c.nWallLayers) *
        (c.nWallLayers + hMax / c.dx);
    if (estimate > maxParticles) {
        throw d.error("dx", "dx = " + str(c.dx) + " over a length of " + str(in.lengthGiven) +
                                " m and a depth of " + str(hMax) + " m gives about " +
                                str(estimate) + " particles, more than the limit " +
                                str(maxParticles) + " (check dx and length)");
    }

    in.waveSpeed = boundaries::channelWaveSpeed(c.upstream, c.downstream, g);
    const Scalar fr1 = boundaries::froudeNumber(c.upstream.velocity, c.upstream.depth, g);
    if (fr1 <= 1) {
        in.warnings.push_back("upstream Froude number " + str(fr1) +
                              " <= 1: the inflow is not supercritical, no jump can form");
    }
}

void parseTank(const Dictionary& d, GenerateInput& in) {
    d.checkKeys({"type", "dx", "nWallLayers", "c0", "soundSpeedFactor", "length", "depth",
                 "wallHeight", "column"});
    auto& t = in.tank;
    t.dx = positive(d, "dx");
    t.nWallLayers = layersOrDefault(d, "nWallLayers", 4);
    in.lengthGiven = positive(d, "length");
    const int nx = boundaries::latticeColumns(in.lengthGiven, t.dx);
    t.length = wholeLength(in.lengthGiven, nx, t.dx);
    if (t.length != in.lengthGiven) {
        in.warnings.push_back("length " + str(in.lengthGiven) + " is not a whole number of dx = " +
                              str(t.dx) + ": using " + str(t.length));
    }
    t.depth = positive(d, "depth");
    checkRows(d, "depth", t.depth, t.dx);
    if (d.isDict("column")) {
        const Dictionary& col = d.subDict("column");
        col.checkKeys({"length", "depth"});
        boundaries::DamColumn c;
        c.length = positive(col, "length");
        c.depth = positive(col, "depth");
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
        t.wallHeight = positive(d, "wallHeight");
        if (hMax >= t.wallHeight) {
            throw d.error("wallHeight", "must be above the water depth " + str(hMax) +
                                            ", found " + str(t.wallHeight));
        }
    } else {
        t.wallHeight = boundaries::defaultWallHeight(t);
    }
    const double estimate =
        (nx + 2.0 * t.nWallLayers) * (t.nWallLayers + t.wallHeight / t.dx);
    if (estimate > maxParticles) {
        throw d.error("dx", "dx = " + str(t.dx) + " over a length of " + str(in.lengthGiven) +
                                " m and walls " + str(t.wallHeight) + " m high gives about " +
                                str(estimate) + " particles, more than the limit " +
                                str(maxParticles) + " (check dx and length)");
    }
    in.waveSpeed = boundaries::tankWaveSpeed(t.depth, t.column, -in.g.y());
}

} // namespace

fs::path caseFile(const fs::path& caseDir, const std::string& rel) {
    std::error_code ec;
    if (caseDir.empty() || caseDir == "." ||
        fs::equivalent(caseDir, fs::current_path(ec), ec)) {
        return fs::path(rel);
    }
    return caseDir / rel;
}

std::string formatNumber(Scalar v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
}

GenerateInput parseInput(const Dictionary& gen, const Dictionary& phys,
                         const Dictionary* sphSchemes, const Dictionary* controlDict) {
    GenerateInput in;

    // constant/physicalProperties: gravity first, the geometry's hydraulics need it.
    phys.checkKeys({"rho0", "g", "nu"});
    in.rho0 = positive(phys, "rho0");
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

    const std::string type = gen.getChoice("type", {"channel", "tank"});
    in.type = type == "channel" ? CaseType::channel : CaseType::tank;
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
        in.c0 = positive(gen, "c0");
        if (in.c0 < 10 * in.waveSpeed) {
            in.warnings.push_back("c0 = " + str(in.c0) + " is below 10 times the largest wave "
                                  "speed " + str(in.waveSpeed) + ": density errors above 1%");
        }
    } else {
        in.soundSpeedFactor = positiveOrDefault(gen, "soundSpeedFactor", 10);
        in.c0 = in.soundSpeedFactor * in.waveSpeed;
    }
    boundaries::HydrostaticParams fluid{in.rho0, -in.g.y(), in.c0};
    in.channel.fluid = fluid;
    in.tank.fluid = fluid;

    if (sphSchemes) {
        in.hByDx = positiveOrDefault(*sphSchemes, "hByDx", 4.0 / 3.0);
    }
    in.deltaT = 0.2 * in.h() / in.c0; // acoustic CFL 0.2: the solver's first step
    if (controlDict) {
        const std::string f =
            controlDict->getChoiceOrDefault("writeFormat", {"ascii", "binary"}, "ascii");
        in.format = f == "binary" ? io::WriteFormat::binary : io::WriteFormat::ascii;
        in.precision = controlDict->getOrDefault<int>("writePrecision", 6);
        if (in.precision < 1 || in.precision > 17) {
            throw controlDict->error("writePrecision", "must be in 1..17, found " +
                                                           std::to_string(in.precision));
        }
        if (controlDict->found("deltaT")) {
            in.deltaT = positive(*controlDict, "deltaT");
        }
    }
    return in;
}

GenerateInput readInput(const fs::path& caseDir) {
    const Dictionary gen = Dictionary::read(caseFile(caseDir, "system/jumpGenerateDict"));
    const Dictionary phys = Dictionary::read(caseFile(caseDir, "constant/physicalProperties"));
    std::unique_ptr<Dictionary> schemes, control;
    if (fs::exists(caseFile(caseDir, "system/sphSchemes"))) {
        schemes = std::make_unique<Dictionary>(
            Dictionary::read(caseFile(caseDir, "system/sphSchemes")));
    }
    if (fs::exists(caseFile(caseDir, "system/controlDict"))) {
        control = std::make_unique<Dictionary>(
            Dictionary::read(caseFile(caseDir, "system/controlDict")));
    }
    return parseInput(gen, phys, schemes.get(), control.get());
}

ChannelHydraulics channelHydraulics(const GenerateInput& in) {
    const auto& c = in.channel;
    const Scalar g = -in.g.y();
    ChannelHydraulics hy;
    hy.fr1 = boundaries::froudeNumber(c.upstream.velocity, c.upstream.depth, g);
    hy.belangerDepth = boundaries::belangerDepth(c.upstream.depth, c.upstream.velocity, g);
    hy.continuityDepth = c.upstream.depth * c.upstream.velocity / c.downstream.velocity;
    hy.relativeDifference =
        std::abs(hy.belangerDepth - hy.continuityDepth) / hy.belangerDepth;
    return hy;
}

ParticleSet generate(const GenerateInput& in) {
    return in.type == CaseType::channel ? boundaries::generateChannel(in.channel)
                                        : boundaries::generateTank(in.tank);
}

namespace {

std::string vec(const Vector2& v) {
    return "(" + formatNumber(v.x()) + " " + formatNumber(v.y()) + ")";
}

/// Lengths made by arithmetic on dx (box corners, buffer ends): 15 digits, so that
/// 1.4 + 4 * 0.001 reads 1.404, not 1.4040000000000001.
std::string len(Scalar v) {
    std::ostringstream os;
    os << std::setprecision(15) << v;
    return os.str();
}

std::string lenVec(const Vector2& v) {
    std::ostringstream os;
    os << std::setprecision(15) << '(' << v.x() << ' ' << v.y() << ')';
    return os.str();
}

Dictionary stateDict(const boundaries::FlowState& s) {
    Dictionary d;
    d.set("depth", formatNumber(s.depth));
    d.set("velocity", formatNumber(s.velocity));
    return d;
}

Dictionary boxDict(const boundaries::Box& b) {
    Dictionary d;
    d.set("min", lenVec(b.min));
    d.set("max", lenVec(b.max));
    return d;
}

} // namespace

std::string particlePropertiesText(const GenerateInput& in, const ParticleSet& ps) {
    Dictionary d("constant/particleProperties");
    const bool channel = in.type == CaseType::channel;
    d.set("type", channel ? "channel" : "tank");
    d.set("dx", formatNumber(in.dx()));
    d.set("rho0", formatNumber(in.rho0));
    d.set("c0", formatNumber(in.c0));
    d.set("g", vec(in.g));
    d.set("nWallLayers",
          std::to_string(channel ? in.channel.nWallLayers : in.tank.nWallLayers));
    if (channel) {
        const auto& c = in.channel;
        d.set("length", len(c.length));
        d.set("jumpPosition", formatNumber(c.jumpPosition));
        d.setDict("domain", boxDict(boundaries::channelDomain(c, in.channelHeight)));
        Dictionary inflow;
        inflow.set("xStart", len(-c.inflowLayers * c.dx));
        inflow.set("xEnd", "0");
        inflow.set("depth", formatNumber(c.upstream.depth));
        inflow.set("velocity", formatNumber(c.upstream.velocity));
        inflow.set("layers", std::to_string(c.inflowLayers));
        d.setDict("inflow", inflow);
        Dictionary outflow;
        outflow.set("xStart", len(c.length));
        outflow.set("xEnd", len(c.length + c.outflowLayers * c.dx));
        outflow.set("depth", formatNumber(c.downstream.depth));
        outflow.set("velocity", formatNumber(c.downstream.velocity));
        outflow.set("layers", std::to_string(c.outflowLayers));
        d.setDict("outflow", outflow);
        d.setDict("upstream", stateDict(c.upstream));
        d.setDict("downstream", stateDict(c.downstream));
        const ChannelHydraulics hy = channelHydraulics(in);
        d.set("Fr1", formatNumber(hy.fr1));
        d.set("BelangerDepth", formatNumber(hy.belangerDepth));
        d.set("continuityDepth", formatNumber(hy.continuityDepth));
    } else {
        const auto& t = in.tank;
        d.set("length", len(t.length));
        d.set("depth", formatNumber(t.depth));
        d.set("wallHeight", len(t.wallHeight));
        if (t.column) {
            Dictionary col;
            col.set("length", formatNumber(t.column->length));
            col.set("depth", formatNumber(t.column->depth));
            d.setDict("column", col);
        }
        d.setDict("domain", boxDict(boundaries::tankDomain(t)));
    }
    Dictionary counts;
    for (ParticleKind k : {ParticleKind::wall, ParticleKind::inlet, ParticleKind::fluid,
                           ParticleKind::outlet}) {
        counts.set(kindName(k), std::to_string(ps.count(k)));
    }
    counts.set("total", std::to_string(ps.size()));
    d.setDict("particles", counts);

    std::ostringstream os;
    os << io::foamFileHeader("ascii", "dictionary", "\"constant\"", "particleProperties")
       << "// Generated by jumpGenerate from system/jumpGenerateDict and\n"
       << "// constant/physicalProperties: do not edit, rerun jumpGenerate -overwrite instead.\n"
       << "// Lengths [m], velocities [m/s], rho0 [kg/m3], c0 [m/s], g [m/s2].\n"
       << "// domain: the box of the solver's cell grid; inflow/outflow: the buffer zones.\n\n"
       << d.toString()
       << "\n// ************************************************************************* //\n";
    return os.str();
}

std::string uniformTimeText(const GenerateInput& in) {
    Dictionary d("0/uniform/time");
    d.set("value", "0");
    d.set("name", "\"0\"");
    d.set("index", "0");
    d.set("deltaT", formatNumber(in.deltaT));
    d.set("deltaT0", formatNumber(in.deltaT));
    return io::foamFileHeader("ascii", "dictionary", "\"0/uniform\"", "time") + d.toString() +
           "\n// ************************************************************************* //\n";
}

std::string summaryText(const GenerateInput& in, const ParticleSet& ps) {
    std::ostringstream os;
    os << std::setprecision(6);
    const bool channel = in.type == CaseType::channel;
    if (channel) {
        const auto& c = in.channel;
        os << "Channel: length " << c.length << " m, jumpPosition " << c.jumpPosition
           << " m, height " << in.channelHeight << " m\n"
           << "    upstream   depth " << c.upstream.depth << " m, velocity " << c.upstream.velocity
           << " m/s\n"
           << "    downstream depth " << c.downstream.depth << " m"
           << (in.downstreamDepthGiven ? "" : " (Belanger)") << ", velocity "
           << c.downstream.velocity << " m/s"
           << (in.downstreamVelocityGiven ? "" : " (continuity)") << "\n"
           << "    buffers    inflow " << c.inflowLayers << " layers, outflow "
           << c.outflowLayers << " layers; bed " << c.nWallLayers << " layers\n";
    } else {
        const auto& t = in.tank;
        os << "Tank: length " << t.length << " m, depth " << t.depth << " m, wallHeight "
           << t.wallHeight << " m, walls " << t.nWallLayers << " layers\n";
        if (t.column) {
            os << "    column     length " << t.column->length << " m, depth "
               << t.column->depth << " m (dam break)\n";
        }
    }
    os << "\nParticles\n";
    for (ParticleKind k : {ParticleKind::wall, ParticleKind::inlet, ParticleKind::fluid,
                           ParticleKind::outlet}) {
        os << "    " << std::left << std::setw(8) << kindName(k) << std::right << ps.count(k)
           << "\n";
    }
    os << "    " << std::left << std::setw(8) << "total" << std::right << ps.size() << "\n\n";
    os << "dx  = " << in.dx() << " m\n"
       << "h   = " << in.h() << " m (hByDx " << in.hByDx << ")\n"
       << "c0  = " << in.c0 << " m/s";
    if (in.c0Given) {
        os << " (given)\n";
    } else {
        os << " (" << in.soundSpeedFactor << " x largest wave speed " << in.waveSpeed
           << " m/s)\n";
    }
    std::vector<std::string> warnings = in.warnings;
    if (channel) {
        const ChannelHydraulics hy = channelHydraulics(in);
        os << "Fr1 = " << hy.fr1 << "\n"
           << "Belanger depth   h2 = h1/2 (sqrt(1 + 8 Fr1^2) - 1) = " << hy.belangerDepth
           << " m\n"
           << "Continuity depth h1 U1 / U2 = " << hy.continuityDepth << " m\n";
        if (hy.relativeDifference > 0.02) {
            warnings.push_back("Belanger depth " + str(hy.belangerDepth) +
                               " m and continuity depth " + str(hy.continuityDepth) +
                               " m differ by " + str(100 * hy.relativeDifference) +
                               "%: the downstream state does not match the jump");
        }
    }
    for (const std::string& w : warnings) {
        os << "\n--> wcsph Warning : " << w << "\n";
    }
    return os.str();
}

void writeCase(const fs::path& caseDir, const GenerateInput& in, const ParticleSet& ps,
               bool overwrite) {
    const fs::path zero = caseDir / "0";
    if (fs::exists(zero) && !overwrite) {
        throw Error("time folder '" + caseFile(caseDir, "0").string() +
                    "' already exists: jumpGenerate does not overwrite it; remove it or rerun "
                    "with -overwrite");
    }
    if (!fs::is_directory(caseDir / "constant")) {
        throw Error("folder '" + caseFile(caseDir, "constant").string() + "' not found");
    }
    io::TimeFolder::removeStale(caseDir);
    {
        io::TimeFolder tf(caseDir, "0");
        io::FieldWriteOptions opt;
        opt.format = in.format;
        opt.precision = in.precision;
        opt.location = "0/particles";
        io::writeParticles(tf.path() / "particles", ps, opt);
        fs::create_directories(tf.path() / "uniform");
        io::writeFileAtomic(tf.path() / "uniform" / "time", uniformTimeText(in));
        tf.commit();
    }
    const fs::path props = caseFile(caseDir, "constant/particleProperties");
    io::writeFileAtomic(props, particlePropertiesText(in, ps));
    // Self-check: what the solver will read must parse.
    (void)Dictionary::read(props).get<Scalar>("c0");
}

} // namespace wcsph::jumpGenerate
