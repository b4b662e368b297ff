#include "SampleSettings.hpp"

#include "generation/BasinInput.hpp"

#include "core/Limits.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"
#include "io/dictionary/DictionaryChecks.hpp"
#include "sampling/Hydraulics.hpp"

#include <algorithm>
#include <cmath>

namespace wcsph::jumpSample {

namespace fs = std::filesystem;
using io::Dictionary;
using io::getAtLeastOrDefault;
using io::getEnumOrDefault;
using io::getPositive;
using io::getPositiveOrDefault;
using io::showValue;

const char* reportName(ReportType t) {
    switch (t) {
    case ReportType::jump:
        return "jump";
    case ReportType::tank:
        return "tank";
    case ReportType::damBreak:
        return "damBreak";
    }
    return "?";
}

const std::vector<std::string>& topLevelKeys() {
    static const std::vector<std::string> keys = {
        "report", "sections", "averaging", "upstream", "downstream", "profile",
        "discharge", "jump", "damBreak", "tank", "plots", "reservoir"};
    return keys;
}

namespace {

/// from/to of a range sub-dictionary, checked to be increasing and inside the flume
/// [0, length]: a range past the outlet would average over no water and name x values the
/// report never sampled.
sampling::XRange range(const Dictionary& parent, const std::string& key,
                       sampling::XRange deflt, Scalar length) {
    if (!parent.found(key)) {
        return deflt;
    }
    if (!parent.isDict(key)) {
        throw parent.error(key, "expected a sub-dictionary { from X; to Y; }");
    }
    const Dictionary& d = parent.subDict(key);
    d.checkKeys({"from", "to"});
    sampling::XRange r{d.getOrDefault<Scalar>("from", deflt.from),
                       d.getOrDefault<Scalar>("to", deflt.to)};
    if (!(r.to > r.from)) {
        throw d.error(d.found("to") ? "to" : "from", "the range must have to > from (from " +
                                                         showValue(r.from) + ", to " +
                                                         showValue(r.to) + ")");
    }
    if (r.from < 0 || r.to > length) {
        throw d.error(r.from < 0 ? "from" : "to",
                      "the range " + showValue(r.from) + " .. " + showValue(r.to) +
                          " m leaves the flume 0 .. " + showValue(length) + " m");
    }
    return r;
}

Averaging parseAveraging(const Dictionary& dict, ReportType type) {
    Averaging a;
    a.file = dict.fileName();
    a.line = dict.line("averaging");
    if (!dict.found("averaging")) {
        // Tank: the state at the end of the run; dam break: the second half (the bore has
        // run several h0 by then); jump: the last quarter, as issue 4 measures it.
        a.mode = type == ReportType::tank ? Averaging::Mode::lastTime
                                          : Averaging::Mode::lastFraction;
        a.fraction = type == ReportType::damBreak ? 0.5 : 0.25;
        return a;
    }
    if (!dict.isDict("averaging")) {
        throw dict.error("averaging", "expected a sub-dictionary: { lastFraction 0.25; }, "
                                      "{ startTime 12; endTime 16; } or { lastTime yes; }");
    }
    const Dictionary& d = dict.subDict("averaging");
    d.checkKeys({"lastFraction", "startTime", "endTime", "lastTime"});
    a.line = d.line("lastFraction");
    const bool fraction = d.found("lastFraction");
    const bool interval = d.found("startTime") || d.found("endTime");
    const bool last = d.getOrDefault<bool>("lastTime", false);
    if (int(fraction) + int(interval) + int(last) > 1) {
        throw d.error(fraction ? "lastFraction" : "startTime",
                      "give one of lastFraction, startTime/endTime or lastTime");
    }
    if (last) {
        a.mode = Averaging::Mode::lastTime;
    } else if (interval) {
        a.mode = Averaging::Mode::interval;
        a.startTime = d.getOrDefault<Scalar>("startTime", 0);
        a.endTime = d.getOrDefault<Scalar>("endTime", 1e300);
        a.line = d.line(d.found("startTime") ? "startTime" : "endTime");
        if (!(a.endTime > a.startTime)) {
            throw d.error("endTime", "must be greater than startTime");
        }
    } else {
        a.mode = Averaging::Mode::lastFraction;
        a.fraction = d.getOrDefault<Scalar>("lastFraction", 0.25);
        if (!(a.fraction > 0 && a.fraction <= 1)) {
            throw d.error("lastFraction", "must be in (0, 1], found " + showValue(a.fraction));
        }
    }
    return a;
}

} // namespace

sampling::XRange defaultUpstream(Scalar L, Scalar jumpPosition, Scalar h1) {
    // From 0.05 L (clear of the inflow section) to 0.25 L, but no further than half-way to
    // the initial toe, so that a toe that retreats towards the inlet stays out of the range;
    // at least 2 h1 long.
    const Scalar from = 0.05 * L;
    return {from, std::max(std::min(0.25 * L, 0.5 * jumpPosition), from + 2 * h1)};
}

sampling::XRange defaultDownstream(Scalar L, Scalar jumpPosition, Scalar h2) {
    // To 0.95 L (clear of the outflow buffer), from 0.75 L or, for a long jump, from the
    // initial toe plus 8 h2 (USBR's jump length 6 h2 and 2 h2 of toe motion), but leaving
    // at least 0.1 L: a flume too short for its jump gets a NOTE in the report.
    const Scalar to = 0.95 * L;
    return {std::min(std::max(0.75 * L, jumpPosition + 8 * h2), to - 0.1 * L), to};
}

sampling::Floor readFloor(const Dictionary& props, Scalar yMax) {
    sampling::Floor f;
    if (props.found("bed")) {
        f.bed = props.get<std::vector<Vector2>>("bed");
    }
    if (props.isDict("solids")) {
        // The blocks and the gate as jumpGenerate built them (a bevelled gate too); the bed
        // and a tank's side walls are not on the floor.
        const Dictionary& d = props.subDict("solids");
        for (const std::string& name : d.keys()) {
            const Dictionary& one = d.subDict(name);
            const std::string patch = one.get<std::string>("patch");
            if (patch != "bed" && patch != "leftWall" && patch != "rightWall") {
                f.solids.push_back(one.get<std::vector<Vector2>>("points"));
            }
        }
        return f;
    }
    if (props.isDict("blocks")) {
        const Dictionary& b = props.subDict("blocks");
        for (const std::string& name : b.keys()) {
            f.solids.push_back(b.get<std::vector<Vector2>>(name));
        }
    }
    if (props.isDict("gate")) {
        // The plate from its lip up past the top of the grid.
        const Dictionary& g = props.subDict("gate");
        const Scalar x = g.get<Scalar>("x"), t = g.get<Scalar>("thickness");
        const Scalar lip = g.get<Scalar>("lip");
        const Scalar top = std::max(yMax, lip) + 1;
        f.solids.push_back({Vector2(x, lip), Vector2(x + t, lip), Vector2(x + t, top),
                            Vector2(x, top)});
    }
    return f;
}

SampleSettings parseSettings(const Dictionary& dict, const Dictionary& props,
                             const fs::path& controlDictFile) {
    SampleSettings s;
    dict.checkKeys(topLevelKeys());

    // ---- the case, as jumpGenerate described it ----
    s.caseType = props.getChoice("type", {"channel", "tank"});
    s.dx = getPositive<Scalar>(props, "dx");
    s.rho0 = getPositiveOrDefault<Scalar>(props, "rho0", 1000);
    s.g = props.get<Vector2>("g").norm();
    if (!(s.g > 0)) {
        throw props.error("g", "gravity must not be zero");
    }
    s.length = getPositive<Scalar>(props, "length");
    if (!(s.length / s.dx <= 1e7)) {
        throw props.error("dx", "dx = " + showValue(s.dx) + " over the length " +
                                    showValue(s.length) + " m gives " +
                                    showValue(s.length / s.dx) +
                                    " surface columns, more than the limit 1e+07");
    }
    s.yMax = props.found("domain") ? props.subDict("domain").get<Vector2>("max").y() : 1.0;
    if (props.found("particles")) {
        const Dictionary& c = props.subDict("particles");
        s.initialParticles = c.getOrDefault<Label>("fluid", 0) +
                             c.getOrDefault<Label>("inlet", 0) +
                             c.getOrDefault<Label>("outlet", 0);
    }
    const bool column = props.found("column");
    const ReportType deflt = s.caseType == "channel" ? ReportType::jump
                             : column                ? ReportType::damBreak
                                                     : ReportType::tank;
    s.type = getEnumOrDefault<ReportType>(dict, "report",
                                          {{"jump", ReportType::jump},
                                           {"tank", ReportType::tank},
                                           {"damBreak", ReportType::damBreak}},
                                          deflt);
    if (s.type == ReportType::jump && s.caseType != "channel") {
        throw dict.error("report", "'jump' needs a channel case; " +
                                       props.fileName() + " says type " + s.caseType);
    }
    if (s.type != ReportType::jump && s.caseType != "tank") {
        throw dict.error("report", std::string("'") + reportName(s.type) + "' needs a tank case; " +
                                       props.fileName() + " says type " + s.caseType);
    }

    s.averaging = parseAveraging(dict, s.type);

    // ---- surface profile ----
    const Dictionary profile = dict.subDictOrEmpty("profile");
    profile.checkKeys({"from", "to", "spacing", "smoothing", "level"});
    s.profileFrom = profile.getOrDefault<Scalar>("from", 0);
    s.profileTo = profile.getOrDefault<Scalar>("to", s.length);
    if (!(s.profileTo > s.profileFrom)) {
        throw profile.error("to", "must be greater than from");
    }
    if (!std::isfinite(s.profileFrom) || !std::isfinite(s.profileTo)) {
        throw profile.error(std::isfinite(s.profileFrom) ? "to" : "from",
                            "must be a finite number");
    }
    s.profileSpacing = getPositiveOrDefault<Scalar>(profile, "spacing", s.dx);
    {
        // The probe count in double, before the probes are allocated.
        const double span = s.profileTo - s.profileFrom;
        const double probes = span / s.profileSpacing + 1;
        if (!(probes <= limits::maxProbes)) {
            throw profile.error("spacing", showValue(s.profileSpacing) + " over " +
                                               showValue(span) + " m gives about " +
                                               showValue(probes) +
                                               " probes, more than the limit " +
                                               showValue(limits::maxProbes));
        }
        if (s.profileSpacing < s.dx / 100) {
            throw profile.error("spacing", showValue(s.profileSpacing) +
                                               " is below dx/100 = " + showValue(s.dx / 100) +
                                               " (the surface is resolved to dx = " +
                                               showValue(s.dx) + ")");
        }
        if (s.profileSpacing > span) {
            throw profile.error("spacing", showValue(s.profileSpacing) +
                                               " is longer than the profile from " +
                                               showValue(s.profileFrom) + " to " +
                                               showValue(s.profileTo) + " (" + showValue(span) +
                                               " m): no profile to sample");
        }
    }
    s.surface.dx = s.dx;
    s.surface.floor = readFloor(props, s.yMax);
    s.solids = generation::readSolids(props);
    s.surface.yMax = s.yMax;
    s.surface.level = profile.getOrDefault<Scalar>("level", 0.5);
    if (s.caseType == "tank") {
        // Closed tank: the side walls mirror the fluid in the surface search.
        s.surface.wallLeft = 0;
        s.surface.wallRight = s.length;
    }
    if (!(s.surface.level > 0 && s.surface.level < 1)) {
        throw profile.error("level", "the fluid-fraction level must be in (0, 1)");
    }

    // ---- depth probes ----
    if (dict.found("sections")) {
        s.sections = dict.get<std::vector<Scalar>>("sections");
    } else {
        for (int i = 1; i <= 9; ++i) {
            s.sections.push_back(s.length * i / 10.0);
        }
    }
    for (Scalar x : s.sections) {
        if (x < 0 || x > s.length) {
            throw dict.error("sections", "probe x = " + showValue(x) +
                                             " lies outside the fluid domain [0, " +
                                             showValue(s.length) + "]");
        }
    }

    // ---- plots: `plots no;` or `plots { enabled yes; fields (2 8 16); profiles 3; }` ----
    if (dict.found("plots") && !dict.isDict("plots")) {
        s.plots.enabled = dict.get<bool>("plots");
    } else {
        const Dictionary plots = dict.subDictOrEmpty("plots");
        plots.checkKeys({"enabled", "fields", "profiles"});
        s.plots.enabled = plots.getOrDefault<bool>("enabled", true);
        s.plots.fieldTimes = plots.getOrDefault<std::vector<Scalar>>("fields", {});
        s.plots.profiles = io::getInRangeOrDefault(plots, "profiles", 1, 100, 3);
    }

    // ---- the report's own settings: only the block of the chosen report is allowed ----
    for (const char* block : {"jump", "damBreak", "tank"}) {
        if (dict.found(block) && std::string(block) != reportName(s.type)) {
            throw dict.error(block, std::string("this block belongs to 'report ") + block +
                                        ";', but the report is " + reportName(s.type));
        }
    }
    for (const char* key : {"upstream", "downstream", "discharge"}) {
        if (dict.found(key) && s.type != ReportType::jump) {
            throw dict.error(key, "used by 'report jump;' only");
        }
    }
    // The features searched (toe, crests, bore front) are about one inflow depth wide: the
    // default smoothing is that depth (the jump's h1, the dam break's still-water depth), and
    // at least 4 dx, the scale of the SPH surface noise.
    Scalar featureDepth = 0;
    if (s.type == ReportType::jump) {
        featureDepth = props.subDict("inflow").get<Scalar>("depth");
    } else if (s.type == ReportType::damBreak && props.found("depth")) {
        featureDepth = props.get<Scalar>("depth");
    }
    const Scalar smoothingDefault = std::max(4 * s.dx, featureDepth);
    const Scalar smoothing = getAtLeastOrDefault(profile, "smoothing", 0.0, smoothingDefault);

    if (s.type == ReportType::jump) {
        auto& j = s.jump;
        const Dictionary& inflow = props.subDict("inflow");
        j.h1 = inflow.get<Scalar>("depth");
        j.U1 = inflow.get<Scalar>("velocity");
        j.g = s.g;
        j.h2 = props.found("BelangerDepth")
                   ? props.get<Scalar>("BelangerDepth")
                   : sampling::belanger(j.h1, sampling::froude(j.U1, j.h1, s.g));
        j.length = s.length;
        j.smoothing = smoothing;
        // A basin: blocks hold the jump; a gate issues the jet the jump starts from.
        auto& b = s.basin;
        b.active = props.isDict("blocks") || props.isDict("gate");
        if (props.isDict("blocks")) {
            const Dictionary& blocks = props.subDict("blocks");
            for (const std::string& name : blocks.keys()) {
                Scalar lo = 1e300;
                for (const Vector2& p : blocks.get<std::vector<Vector2>>(name)) {
                    lo = std::min(lo, p.x());
                    b.lastBlockEnd = std::max(b.lastBlockEnd, p.x());
                }
                if (lo < b.apronEnd) {
                    b.apronEnd = lo;
                    b.firstBlock = name;
                }
            }
        }
        if (props.isDict("gate")) {
            const Dictionary& g = props.subDict("gate");
            b.gate = true;
            b.gateX = g.get<Scalar>("x");
            b.gateEnd = b.gateX + g.get<Scalar>("thickness");
            b.opening = g.get<Scalar>("opening");
            b.contraction = g.getOrDefault<Scalar>("contraction", 0.61);
            b.h0 = j.h1;
            b.U0 = j.U1;
            // The jump starts from the jet: its state is the supercritical one.
            const Dictionary& jet = props.subDict("jet");
            j.h1 = jet.get<Scalar>("depth");
            j.U1 = jet.get<Scalar>("velocity");
            j.h2 = sampling::belanger(j.h1, sampling::froude(j.U1, j.h1, s.g));
        }
        if (fs::exists(controlDictFile)) {
            const Dictionary control = Dictionary::read(controlDictFile);
            if (control.isDict("functions")) {
                const Dictionary& fns = control.subDict("functions");
                for (const std::string& name : fns.keys()) {
                    if (fns.isDict(name) &&
                        fns.subDict(name).getOrDefault("type", "") == std::string("forces")) {
                        b.forces.push_back(
                            {name, fns.subDict(name).get<std::vector<std::string>>("patches")});
                    }
                }
            }
        }
        s.continuityDepth = props.getOrDefault<Scalar>("continuityDepth", 0);
        s.U2 = props.found("outflow") ? props.subDict("outflow").get<Scalar>("velocity") : 0;
        // Default ranges from the case (doc/jumpSample.md, "Defaults from the case"), so that
        // a jumpGenerateDict edit (h1, U1, L, dx, jumpPosition) needs no jumpSampleDict edit.
        const Scalar L = s.length;
        j.jumpPosition = props.getOrDefault<Scalar>("jumpPosition", 0.5 * L);
        sampling::XRange upDefault = defaultUpstream(L, j.jumpPosition, j.h1);
        if (b.gate) {
            // The jet reach: from three openings past the gate to halfway to the initial toe;
            // the reservoir: the middle of the reach upstream of the gate.
            upDefault = {b.gateEnd + 3 * b.opening,
                         std::max(b.gateEnd + 3 * b.opening + 2 * j.h1,
                                  0.5 * (b.gateEnd + j.jumpPosition))};
            b.reservoir = range(dict, "reservoir", {0.25 * b.gateX, 0.75 * b.gateX}, L);
        }
        j.upstream = range(dict, "upstream", upDefault, L);
        sampling::XRange downDefault = defaultDownstream(L, j.jumpPosition, j.h2);
        if (b.lastBlockEnd > 0) {
            // The tailwater: clear of the last block's wake by 5 h2.
            downDefault.from = std::min(std::max(downDefault.from, b.lastBlockEnd + 5 * j.h2),
                                        downDefault.to - 0.05 * L);
        }
        j.downstream = range(dict, "downstream", downDefault, L);

        const Dictionary discharge = dict.subDictOrEmpty("discharge");
        discharge.checkKeys({"inflow", "outflow", "width"});
        s.sectionWidth = getPositiveOrDefault<Scalar>(discharge, "width", 10 * s.dx);
        s.inflowSection = discharge.getOrDefault<Scalar>("inflow", 10 * s.dx);
        s.outflowSection = discharge.getOrDefault<Scalar>("outflow", s.length - 10 * s.dx);
        for (const char* key : {"inflow", "outflow"}) {
            const Scalar x = key == std::string("inflow") ? s.inflowSection : s.outflowSection;
            if (x - 0.5 * s.sectionWidth < 0 || x + 0.5 * s.sectionWidth > s.length) {
                throw discharge.error(discharge.found(key) ? key : "width",
                                      std::string("the ") + key +
                                          " band x +- width/2 must lie inside [0, L]");
            }
        }

        const Dictionary jd = dict.subDictOrEmpty("jump");
        jd.checkKeys({"type", "toeSearchFrom", "crestProminence", "rollerLevel", "jumpLevel",
                      "surfaceLayer"});
        const Scalar fr1 = sampling::froude(j.U1, j.h1, s.g);
        const std::string jt = jd.getChoiceOrDefault("type", {"auto", "undular", "full"}, "auto");
        // Undular below Fr1 = 1.7 (the Chow/USBR classification, doc/physics notes 6.1).
        j.undular = jt == "undular" || (jt == "auto" && fr1 < 1.7);
        j.autoType = jt == "auto";
        j.toeSearchFrom = jd.getOrDefault<Scalar>(
            "toeSearchFrom", s.basin.gate ? s.basin.gateEnd + 2 * s.basin.opening : 0.0);
        j.crestProminence =
            getPositiveOrDefault<Scalar>(jd, "crestProminence", 0.25 * std::abs(j.h2 - j.h1));
        // Levels of the downstream depth: above 1.5 h2 no mean surface reaches them.
        j.rollerLevel = io::getInRangeOrDefault<Scalar>(jd, "rollerLevel", 0.5, 1.5, 0.95);
        j.jumpLevel = io::getInRangeOrDefault<Scalar>(jd, "jumpLevel", 0.5, 1.5, 0.99);
        // The top layer: about two rows of particles below the surface (the 0.5 level of
        // the fluid fraction lies half a spacing above the top row).
        j.surfaceLayer = getPositiveOrDefault<Scalar>(jd, "surfaceLayer", 2 * s.dx);
        if (j.surfaceLayer > j.h2) {
            throw jd.error("surfaceLayer", showValue(j.surfaceLayer) +
                                               " is deeper than Belanger's h2 = " +
                                               showValue(j.h2) +
                                               " m: the layer would hold the whole depth");
        }
    } else if (s.type == ReportType::damBreak) {
        auto& b = s.damBreak;
        const Dictionary bd = dict.subDictOrEmpty("damBreak");
        bd.checkKeys({"h0", "h1", "x0", "behindFrom", "behindTo"});
        const Dictionary col = props.subDictOrEmpty("column");
        const auto need = [&](const std::string& key, const Dictionary& from,
                              const std::string& fromKey) {
            if (bd.found(key)) {
                return getPositive<Scalar>(bd, key);
            }
            if (!from.found(fromKey)) {
                throw bd.error(key, "not given, and " + props.fileName() + " has no " +
                                        (from.scope().empty() ? "" : from.scope() + ".") +
                                        fromKey);
            }
            return getPositive<Scalar>(from, fromKey);
        };
        b.h0 = need("h0", col, "depth");
        b.h1 = need("h1", props, "depth");
        b.x0 = need("x0", col, "length");
        if (!(b.h0 > b.h1)) {
            throw bd.error(bd.found("h0") ? "h0" : "h1", "a dam break needs h0 > h1");
        }
        b.g = s.g;
        // The bore height is read from 12.5 h0 to 2.5 h0 behind the front (0.25 .. 0.05 m for
        // h0 = 20 mm): clear of the breaking front, and ahead of the rarefaction.
        b.behindFrom = getPositiveOrDefault<Scalar>(bd, "behindFrom", 12.5 * b.h0);
        b.behindTo = bd.getOrDefault<Scalar>("behindTo", 2.5 * b.h0);
        if (!(b.behindFrom > b.behindTo) || b.behindTo < 0) {
            throw bd.error("behindTo", "needs behindFrom > behindTo >= 0");
        }
        b.smoothing = smoothing;
    } else {
        auto& t = s.tank;
        const Dictionary td = dict.subDictOrEmpty("tank");
        td.checkKeys({"depth", "margin"});
        t.depth = getPositive<Scalar>(td.found("depth") ? td : props, "depth");
        t.length = s.length;
        t.rho0 = s.rho0;
        t.g = s.g;
        t.dx = s.dx;
        t.margin = td.getOrDefault<Scalar>("margin", 0);
        t.spacing = s.profileSpacing;
        t.surface = s.surface;
    }
    return s;
}

SampleSettings readSettings(const fs::path& caseDir) {
    const fs::path propsFile = caseFile(caseDir, "constant/particleProperties");
    if (!fs::exists(propsFile)) {
        throw InputError(propsFile.string(), 0, "",
                         "not found: run jumpGenerate first (it writes this file)");
    }
    const Dictionary props = Dictionary::read(propsFile);
    const fs::path dictFile = caseFile(caseDir, "system/jumpSampleDict");
    const Dictionary dict =
        fs::exists(dictFile) ? Dictionary::read(dictFile) : Dictionary(dictFile.string());
    return parseSettings(dict, props, caseFile(caseDir, "system/controlDict"));
}

} // namespace wcsph::jumpSample
