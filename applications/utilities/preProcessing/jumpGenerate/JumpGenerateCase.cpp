#include "JumpGenerateCase.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"
#include "generation/BasinInput.hpp"
#include "generation/ChannelGeometry.hpp"
#include "io/dictionary/DictionaryChecks.hpp"
#include "io/case/Time.hpp"
#include "io/case/TimeControls.hpp"
#include "io/case/TimeFolder.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <memory>
#include <iostream>
#include <sstream>

namespace wcsph::jumpGenerate {

namespace fs = std::filesystem;
using io::Dictionary;

std::string formatNumber(Scalar v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
}

GenerateInput parseInput(const Dictionary& gen, const Dictionary& phys,
                         const Dictionary* sphSchemes, const Dictionary* controlDict) {
    GenerateInput in;
    generation::readCaseGeometry(gen, phys, sphSchemes, in);
    in.deltaT = 0.2 * in.h() / in.c0; // acoustic CFL 0.2: the solver's first step
    if (controlDict) {
        in.format = io::getEnumOrDefault<io::WriteFormat>(
            *controlDict, "writeFormat",
            {{"ascii", io::WriteFormat::ascii}, {"binary", io::WriteFormat::binary}},
            io::WriteFormat::ascii);
        in.precision = io::getInRangeOrDefault(*controlDict, "writePrecision", 1, 17, 6);
        in.deltaT = io::getGreaterThanOrDefault(*controlDict, "deltaT", 0.0, in.deltaT);
    }
    return in;
}

GenerateInput readInput(const fs::path& caseDir) {
    // caseFile: "system/jumpGenerateDict" for the current folder, "<case>/..." otherwise.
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
        io::TimeControls checked(*control); // every entry type- and range-checked, as wcsphFoam does
    }
    return parseInput(gen, phys, schemes.get(), control.get());
}

namespace {

std::string vec(const Vector2& v) {
    // append, not an operator+ chain: GCC 12 -O3 warns -Wrestrict falsely on that.
    std::string s = "(";
    s.append(formatNumber(v.x())).append(" ").append(formatNumber(v.y())).append(")");
    return s;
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

Dictionary stateDict(const generation::FlowState& s) {
    Dictionary d;
    d.set("depth", formatNumber(s.depth));
    d.set("velocity", formatNumber(s.velocity));
    return d;
}

Dictionary boxDict(const generation::Box& b) {
    Dictionary d;
    d.set("min", lenVec(b.min));
    d.set("max", lenVec(b.max));
    return d;
}

/// The mass of the fluid particles [kg per metre of width].
Scalar fluidMass(const ParticleSet& ps) {
    Scalar m = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            m += ps.mass[i];
        }
    }
    return m;
}

} // namespace

std::string particlePropertiesText(const GenerateInput& in, const ParticleSet& ps,
                                   const std::vector<generation::PatchRange>& patchRanges) {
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
        d.setDict("domain", boxDict(generation::caseDomain(in)));
        const bool basin = c.basin.active();
        Dictionary inflow;
        inflow.set("xStart", len(-c.inflowLayers * c.dx));
        inflow.set("xEnd", "0");
        inflow.set("depth", formatNumber(c.upstream.depth));
        inflow.set("velocity", formatNumber(c.upstream.velocity));
        inflow.set("layers", std::to_string(c.inflowLayers));
        if (basin) {
            inflow.set("bedY", len(generation::bedLevel(c.basin.bed, 0)));
        }
        if (c.inflowLevelBand > 0) {
            Dictionary vh;
            const Scalar x0 = generation::variableHeightBandStart(c);
            vh.set("flowRate", formatNumber(c.upstream.depth * c.upstream.velocity));
            vh.set("bandStart", len(x0));
            vh.set("bandEnd", len(x0 + c.inflowLevelBand));
            inflow.setDict("variableHeightFlowRate", vh);
        }
        d.setDict("inflow", inflow);
        Dictionary outflow;
        outflow.set("xStart", len(c.length));
        outflow.set("xEnd", len(c.length + c.outflowLayers * c.dx));
        outflow.set("depth", formatNumber(c.downstream.depth));
        outflow.set("velocity", formatNumber(c.downstream.velocity));
        outflow.set("layers", std::to_string(c.outflowLayers));
        if (basin) {
            outflow.set("bedY", len(generation::bedLevel(c.basin.bed, c.length)));
        }
        if (c.tailgateTimeScale > 0) {
            // The mass the tailgate holds: the fluid of the start (the step at jumpPosition).
            Dictionary tailgate;
            tailgate.set("timeScale", formatNumber(c.tailgateTimeScale));
            tailgate.set("fluidMass", formatNumber(fluidMass(ps)));
            outflow.setDict("tailgate", tailgate);
        }
        d.setDict("outflow", outflow);
        if (c.basin.gate) {
            const auto& gt = *c.basin.gate;
            Dictionary gate;
            gate.set("x", formatNumber(gt.x));
            gate.set("opening", formatNumber(gt.opening));
            gate.set("thickness", formatNumber(gt.thickness));
            gate.set("lip", len(generation::bedExtreme(c.basin.bed, gt.x, gt.x + gt.thickness,
                                                       false) +
                                gt.opening));
            gate.set("contraction", formatNumber(gt.contraction));
            d.setDict("gate", gate);
            d.setDict("jet", stateDict(c.jet));
        }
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
        d.setDict("domain", boxDict(generation::caseDomain(in)));
    }
    const generation::BasinSpec& basinSpec = channel ? in.channel.basin : in.tank.basin;
    if (basinSpec.active()) {
        // The bed as the solver and jumpSample see it: the polyline given (level beyond its
        // ends), y = 0 when only blocks are given.
        std::string bed = "(";
        for (const Vector2& p : basinSpec.bed.empty()
                                    ? std::vector<Vector2>{Vector2(0, 0), Vector2(1, 0)}
                                    : basinSpec.bed) {
            bed.append(bed.size() > 1 ? " " : "").append(lenVec(p));
        }
        d.set("bed", bed + ")");
        Dictionary blocks;
        for (const auto& b : basinSpec.blocks) {
            std::string outline = "(";
            for (const Vector2& p : b.outline) {
                outline.append(outline.size() > 1 ? " " : "").append(lenVec(p));
            }
            blocks.set(b.name, outline + ")");
        }
        if (!basinSpec.blocks.empty()) {
            d.setDict("blocks", blocks);
        }
        // The solids themselves: the solver's wall check measures against them.
        d.setDict("solids", generation::solidsDict(channel ? generation::channelSolids(in.channel)
                                                           : generation::tankSolids(in.tank)));
    }
    // The wall patches: the ghosts of each are the ids firstId .. firstId + count - 1.
    {
        const auto ranges = patchRanges.empty() ? generation::singlePatch(in, ps) : patchRanges;
        Dictionary patches;
        for (const auto& r : ranges) {
            Dictionary one;
            one.set("firstId", std::to_string(r.first));
            one.set("count", std::to_string(r.count));
            patches.setDict(r.name, one);
        }
        d.setDict("patches", patches);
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

std::string summaryText(const GenerateInput& in, const ParticleSet& ps,
                        const std::vector<generation::PatchRange>& patches) {
    std::ostringstream os;
    os << std::setprecision(6);
    const bool channel = in.type == CaseType::channel;
    if (channel) {
        const auto& c = in.channel;
        os << "Channel: length " << c.length << " m, jumpPosition " << c.jumpPosition
           << " m, height " << in.channelHeight << " m"
           << (in.heightGiven ? "" : " (default: max(3 max(h1, h2), h1 + U1^2/2g))") << "\n"
           << "    upstream   depth " << c.upstream.depth << " m, velocity " << c.upstream.velocity
           << " m/s";
        if (in.upstreamGiven == generation::UpstreamGiven::froude) {
            os << " (from froude " << channelHydraulics(in).fr1 << ")";
        } else if (in.upstreamGiven == generation::UpstreamGiven::discharge) {
            os << " (from discharge " << c.upstream.depth * c.upstream.velocity << " m2/s)";
        } else if (in.upstreamGiven == generation::UpstreamGiven::gate) {
            os << " (discharge " << c.upstream.depth * c.upstream.velocity
               << " m2/s from the energy equation through the gate)";
        }
        if (c.basin.gate) {
            const auto& gt = *c.basin.gate;
            os << "\n    gate       x " << gt.x << " m, opening " << gt.opening << " m, thickness "
               << gt.thickness << " m; jet (Cc " << gt.contraction << ") depth " << c.jet.depth
               << " m, velocity " << c.jet.velocity << " m/s, Fr "
               << generation::froudeNumber(c.jet.velocity, c.jet.depth, -in.g.y());
        }
        os << "\n"
           << "    downstream depth " << c.downstream.depth << " m"
           << (in.downstreamDepthGiven ? "" : " (Belanger)") << ", velocity "
           << c.downstream.velocity << " m/s"
           << (in.downstreamVelocityGiven ? "" : " (continuity)") << "\n";
        if (c.tailgateTimeScale > 0) {
            os << "    tailgate   the outflow velocity holds the fluid mass " << fluidMass(ps)
               << " kg/m, time scale " << c.tailgateTimeScale << " s\n";
        }
        os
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
    os << "    " << std::left << std::setw(8) << "total" << std::right << ps.size() << "\n";
    if (!patches.empty() && (patches.size() > 1 || generation::hasBasin(in))) {
        os << "\nWall patches\n";
        for (const auto& r : patches) {
            os << "    " << std::left << std::setw(12) << r.name << std::right << r.count
               << " ghosts\n";
        }
    }
    os << "\n";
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
        const bool held = !in.channel.basin.blocks.empty();
        const bool gateTailwater = in.channel.basin.gate && in.downstreamDepthGiven;
        if (held) {
            // A basin's blocks hold a jump whose tailwater differs from the conjugate depth.
            os << "Tailwater / Belanger depth = " << in.channel.downstream.depth / hy.belangerDepth
               << " (the blocks must hold the jump: its force closes the momentum balance)\n";
        } else if (gateTailwater) {
            // A tailwater chosen below the jet's conjugate keeps the jump off the gate.
            os << "Tailwater / Belanger depth of the jet = "
               << in.channel.downstream.depth / hy.belangerDepth
               << (in.channel.downstream.depth < hy.belangerDepth
                       ? " (below 1: the jump is pushed downstream, the gate flows free)\n"
                       : " (above 1: the jump is pushed towards the gate, which may drown)\n");
        } else if (hy.relativeDifference > 0.02) {
            warnings.push_back("Belanger depth " + io::showValue(hy.belangerDepth) +
                               " m and continuity depth " + io::showValue(hy.continuityDepth) +
                               " m differ by " + io::showValue(100 * hy.relativeDifference) +
                               "%: the downstream state does not match the jump");
        }
    }
    for (const std::string& w : warnings) {
        os << "\n--> wcsph Warning : " << w << "\n";
    }
    return os.str();
}

void checkFinite(const ParticleSet& ps) {
    const auto bad = [&](std::size_t i, const std::string& field, const std::string& v) {
        throw Error("jumpGenerate: the generated " + field + " of particle " +
                    std::to_string(i) + " (" + kindName(ps.kind[i]) + ") is " + v +
                    ": the inputs are outside what the generator can represent; nothing "
                    "was written");
    };
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (!ps.position[i].allFinite()) {
            bad(i, "position", vec(ps.position[i]));
        }
        if (!ps.velocity[i].allFinite()) {
            bad(i, "velocity", vec(ps.velocity[i]));
        }
        if (!ps.mirror[i].allFinite()) {
            bad(i, "mirror point", vec(ps.mirror[i]));
        }
        if (!(std::isfinite(ps.rho[i]) && ps.rho[i] > 0)) {
            bad(i, "density", formatNumber(ps.rho[i]));
        }
        if (!std::isfinite(ps.p[i])) {
            bad(i, "pressure", formatNumber(ps.p[i]));
        }
        if (!(std::isfinite(ps.mass[i]) && ps.mass[i] > 0)) {
            bad(i, "mass", formatNumber(ps.mass[i]));
        }
    }
}

std::vector<std::string> laterTimes(const fs::path& caseDir) {
    std::vector<std::string> out;
    for (const auto& t : io::Time::listTimes(caseDir)) {
        if (t.second != "0") {
            out.push_back(t.second);
        }
    }
    // failed.<time> folders of a diverged run of the old set-up
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(caseDir.empty() ? fs::path(".") : caseDir, ec)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("failed.", 0) == 0 && e.is_directory(ec)) {
            out.push_back(n);
        }
    }
    return out;
}

void writeCase(const fs::path& caseDir, const GenerateInput& in, const ParticleSet& ps,
               bool overwrite, bool clean, const std::vector<generation::PatchRange>& patches) {
    const fs::path zero = caseDir / "0";
    if (fs::exists(zero) && !overwrite) {
        throw Error("time folder '" + caseFile(caseDir, "0").string() +
                    "' already exists: jumpGenerate does not overwrite it; remove it or rerun "
                    "with -overwrite");
    }
    if (clean && !overwrite) {
        throw ArgumentError("-clean: only with -overwrite (it removes the later time folders "
                            "of the old set-up)");
    }
    if (!fs::is_directory(caseDir / "constant")) {
        throw Error("folder '" + caseFile(caseDir, "constant").string() + "' not found");
    }
    checkFinite(ps);
    const std::vector<std::string> later = laterTimes(caseDir);
    if (!later.empty()) {
        std::string names;
        for (const auto& n : later) {
            names += (names.empty() ? "" : " ") + n;
        }
        if (!clean) {
            throw Error(caseFile(caseDir, later.front()).string() + ": later time folders " +
                        names + " of the old set-up are present: the solver would continue "
                        "from them with the new one; remove them (or run with -overwrite "
                        "-clean)");
        }
        for (const auto& n : later) {
            std::error_code ec;
            fs::remove_all(caseDir / n, ec);
            if (ec) {
                throw Error(caseFile(caseDir, n).string() + ": cannot remove: " + ec.message());
            }
        }
        std::cout << "\n-clean: removed the time folders " << names << "\n";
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
    io::writeFileAtomic(props, particlePropertiesText(in, ps, patches));
    // Self-check: what the solver will read must parse.
    (void)Dictionary::read(props).get<Scalar>("c0");
}

} // namespace wcsph::jumpGenerate
