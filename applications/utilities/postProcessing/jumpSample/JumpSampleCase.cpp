#include "JumpSampleCase.hpp"

#include "Plots.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"
#include "sampling/FlowMeasures.hpp"
#include "sampling/FreeSurface.hpp"
#include "sampling/Hydraulics.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>

namespace wcsph::jumpSample {

namespace fs = std::filesystem;
using sampling::Report;
using sampling::compare;
using sampling::number;
using sampling::percent;
using sampling::within;

namespace {

constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

/// The counters the solver writes in <time>/uniform/buffers.
struct Buffers {
    Label created = 0, removed = 0, backflow = 0;
    Scalar massIn = 0, massOut = 0;
};

std::optional<Buffers> readBuffers(const fs::path& timeDir) {
    const fs::path file = timeDir / "uniform" / "buffers";
    if (!fs::exists(file)) {
        return std::nullopt;
    }
    const io::Dictionary d = io::Dictionary::read(file);
    Buffers b;
    b.created = d.getOrDefault<Label>("created", 0);
    b.removed = d.getOrDefault<Label>("removed", 0);
    b.backflow = d.getOrDefault<Label>("backflow", 0);
    b.massIn = d.getOrDefault<Scalar>("massIn", 0);
    b.massOut = d.getOrDefault<Scalar>("massOut", 0);
    return b;
}

std::string fmt(Scalar v, int digits = 8) {
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

std::string rangeText(const sampling::XRange& r) {
    return "x = " + number(r.from) + " .. " + number(r.to) + " m";
}

/// One sampled write time.
struct Sampled {
    Scalar t = 0;
    std::string name;
    sampling::DepthProfile profile;
    std::vector<Scalar> probes;
    Scalar qIn = 0, qUpstream = 0, qOut = 0; // jump
    std::size_t belowBed = 0;
    std::size_t nonWall = 0;
    sampling::TankMeasures tank;             // tank
};

/// The output files of a run, held back until every time is read and every report computed:
/// a case with a broken time folder gets no half-written postProcessing/ (nothing at all).
class PendingFiles {
public:
    void add(const fs::path& file, std::string text) {
        files_.emplace_back(file, std::move(text));
    }
    void writeAll() const {
        for (const auto& [file, text] : files_) {
            fs::create_directories(file.parent_path());
            io::writeFileAtomic(file, text);
        }
    }

private:
    std::vector<std::pair<fs::path, std::string>> files_;
};

std::size_t countNonWall(const ParticleSet& ps) {
    return ps.size() - ps.count(ParticleKind::wall);
}

void writeSurface(PendingFiles& out, const fs::path& file, const sampling::DepthProfile& p, Scalar t) {
    std::ostringstream os;
    os << "# Free-surface depth at t = " << fmt(t) << " s (0.5 level of the kernel fluid "
       << "fraction; jumpSample)\n# x [m]  h [m]\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
        os << fmt(p.x[i]) << " " << fmt(p.h[i]) << "\n";
    }
    out.add(file, os.str());
}

void writeParticlesDat(PendingFiles& out, const fs::path& file, const ParticleSet& ps, Scalar t) {
    std::ostringstream os;
    os << "# Non-wall particles at t = " << fmt(t) << " s, for the field pictures\n"
       << "# x [m]  y [m]  |U| [m/s]  rho [kg/m3]  kind (0 fluid, 2 inlet, 3 outlet)\n";
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::wall) {
            continue;
        }
        os << fmt(ps.position[j].x()) << " " << fmt(ps.position[j].y()) << " "
           << fmt(ps.velocity[j].norm(), 6) << " " << fmt(ps.rho[j]) << " "
           << static_cast<int>(ps.kind[j]) << "\n";
    }
    out.add(file, os.str());
}

void writeProbes(PendingFiles& out, const fs::path& file, const std::vector<Scalar>& sections,
                 const std::vector<Sampled>& samples) {
    std::ostringstream os;
    for (std::size_t i = 0; i < sections.size(); ++i) {
        os << "# Probe " << i << " (" << fmt(sections[i]) << ")\n";
    }
    os << "# Time";
    for (std::size_t i = 0; i < sections.size(); ++i) {
        os << " h" << i;
    }
    os << "\n";
    for (const Sampled& s : samples) {
        os << fmt(s.t);
        for (Scalar h : s.probes) {
            os << " " << fmt(h);
        }
        os << "\n";
    }
    out.add(file, os.str());
}

/// A two-column (time, value) file; NaN rows are written as "nan" so that gaps show.
void writeSeries(PendingFiles& out, const fs::path& file, const std::string& header,
                 const std::vector<Scalar>& t, const std::vector<Scalar>& v) {
    std::ostringstream os;
    os << header;
    for (std::size_t i = 0; i < t.size(); ++i) {
        os << fmt(t[i]) << " " << (std::isfinite(v[i]) ? fmt(v[i]) : "nan") << "\n";
    }
    out.add(file, os.str());
}

std::string windowText(const std::vector<Sampled>& samples, const std::vector<std::size_t>& w) {
    return "t = " + number(samples[w.front()].t) + " .. " + number(samples[w.back()].t) +
           " s, " + std::to_string(w.size()) + " write times";
}

// ---------------------------------------------------------------------------------------
// jump

void jumpReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, const fs::path& caseDir, Report& r,
                std::vector<Scalar>& toeSeries) {
    const sampling::JumpParams& jp = s.jump;
    std::vector<sampling::JumpSample> js;
    for (std::size_t i : window) {
        const Sampled& a = samples[i];
        js.push_back({a.t, a.profile, a.qIn, a.qUpstream, a.qOut});
    }
    const sampling::JumpResult jr = sampling::analyseJump(js, jp);
    for (const Sampled& a : samples) {
        const auto toe = sampling::jumpToe(a.profile, jp);
        toeSeries.push_back(toe ? *toe : nan);
    }
    const Scalar fr1 = sampling::froude(jp.U1, jp.h1, jp.g);
    const Scalar q1 = jp.h1 * jp.U1;

    r.section("Case");
    r.value("jump type", fr1, "Fr1", jp.undular ? "undular (toe = first crest)"
                                                : "full (toe = first rise to h1 + (h2-h1)/2)");
    r.value("dx", s.dx, "m", "particle spacing");
    r.value("resolution h1/dx", jp.h1 / s.dx, "", "particles per h1");
    r.value("averaging window", samples[window.back()].t - samples[window.front()].t, "s",
            windowText(samples, window));

    r.section("Conjugate depths");
    r.value("h1 imposed", jp.h1, "m", "inflow buffer depth");
    r.value("h1 measured", jr.h1, "m", "mean over " + rangeText(jp.upstream));
    r.value("h1 relative error", 100 * (jr.h1 / jp.h1 - 1), "%");
    r.value("h2 Belanger", jp.h2, "m", "from the imposed h1, U1");
    r.value("h2 measured", jr.h2, "m", "mean over " + rangeText(jp.downstream));
    r.value("h2 relative error", 100 * (jr.h2 / jp.h2 - 1), "%", "against Belanger");
    r.value("h2 Belanger of measured h1", jr.h2FromMeasured, "m", "from measured h1, Fr1");
    if (s.continuityDepth > 0) {
        r.value("h2 continuity h1 U1/U2", s.continuityDepth, "m",
                "U2 = " + number(s.U2) + " m/s imposed at the outflow");
    }

    r.section("Froude number and discharge");
    r.value("Fr1 imposed", fr1, "", "U1 / sqrt(g h1), U1 = " + number(jp.U1) + " m/s");
    r.value("U1 measured", jr.U1, "m/s", "q over the upstream range / h1 measured");
    r.value("Fr1 measured", jr.Fr1, "", "upstream range");
    r.value("q imposed h1 U1", q1, "m2/s");
    r.value("q inflow section", jr.qIn, "m2/s",
            "band x = " + number(s.inflowSection) + " +- " + number(0.5 * s.sectionWidth) + " m");
    r.value("q upstream range", jr.qUpstream, "m2/s", rangeText(jp.upstream));
    r.value("q outflow section", jr.qOut, "m2/s",
            "band x = " + number(s.outflowSection) + " +- " + number(0.5 * s.sectionWidth) +
                " m");
    const auto b0 = readBuffers(caseDir / samples[window.front()].name);
    const auto b1 = readBuffers(caseDir / samples[window.back()].name);
    const Scalar span = samples[window.back()].t - samples[window.front()].t;
    if (b0 && b1 && span > 0) {
        r.value("q in (buffer counters)", (b1->massIn - b0->massIn) / (s.rho0 * span), "m2/s",
                "mass turned fluid at the inflow / (rho0 dt)");
        r.value("q out (buffer counters)", (b1->massOut - b0->massOut) / (s.rho0 * span),
                "m2/s", "mass removed at the outflow / (rho0 dt)");
    }

    r.section("Toe and roller");
    r.value("toe position", jr.toeMean, "m",
            "window mean; found at " + std::to_string(jr.toeFound) + " of " +
                std::to_string(jr.samples) + " times");
    r.value("toe / L", jr.toeMean / jp.length, "", "middle half: 0.25 .. 0.75");
    r.value("toe drift speed", jr.toeFit.valid() ? jr.toeFit.slope : nan, "m/s",
            "least-squares fit over the window, +- " + number(jr.toeFit.slopeError) + " m/s");
    r.value("toe drift / U1", jr.toeFit.valid() ? 100 * jr.toeFit.slope / jp.U1 : nan, "%");
    if (!jp.undular) {
        r.value("roller length Lr", jr.rollerLength, "m",
                "toe to " + number(jp.rollerLevel) + " h2 measured; found at " +
                    std::to_string(jr.rollerFound) + " times");
        r.value("Lr / h1", jr.rollerLength / jp.h1, "");
    }

    r.section("Energy");
    r.value("E1 - E2 measured", jr.energyLoss, "m",
            "E = h + q^2/(2 g h^2), measured depths, q inflow section");
    r.value("(h2-h1)^3/(4 h1 h2) measured", jr.energyLossTheory, "m", "measured depths");
    r.value("(h2-h1)^3/(4 h1 h2) nominal", jr.energyLossNominal, "m", "h1 and Belanger h2");
    r.value("E1 nominal", sampling::specificEnergy(jp.h1, jp.U1, jp.g), "m");

    if (jp.undular) {
        r.section("Undular jump");
        r.value("first crest position", jr.crestX, "m", "window mean");
        r.value("first crest depth", jr.crestDepth, "m");
        r.value("first crest amplitude", jr.crestAmplitude, "m", "crest depth - h2 measured");
        r.value("crest estimate h1 Fr1^2", jr.crestEstimate, "m",
                "solitary-wave estimate (rough bound)");
        r.value("wavelength", jr.wavelength, "m",
                "mean crest spacing; " + std::to_string(jr.wavelengthFound) + " times");
        r.value("wavelength linear theory", jr.wavelengthTheory, "m",
                "U2^2 = (g/k) tanh(k h2), U2 = h1 U1 / h2");
    }

    // Particles lost: back through the inlet (the solver counts them), through the bed
    // (found below it), or missing from the count balance.
    r.section("Particles");
    std::size_t belowBed = 0;
    for (const Sampled& a : samples) {
        belowBed = std::max(belowBed, a.belowBed);
    }
    const auto bLast = readBuffers(caseDir / samples.back().name);
    Scalar backflow = nan, unaccounted = nan;
    if (bLast) {
        backflow = static_cast<Scalar>(bLast->backflow);
        if (s.initialParticles >= 0) {
            unaccounted = static_cast<Scalar>(s.initialParticles + bLast->created -
                                              bLast->removed - bLast->backflow -
                                              static_cast<Label>(samples.back().nonWall));
        }
    }
    r.value("back through the inlet", backflow, "",
            "backflow counter at t = " + samples.back().name);
    r.value("below the bed (max)", static_cast<Scalar>(belowBed), "", "fluid with y < 0");
    r.value("unaccounted", unaccounted, "",
            "N(0) + created - removed - backflow - N(t), non-wall particles");

    // ---- targets (issue 4) ----
    r.check("downstream depth within 3% of Belanger h2", within(jr.h2, jp.h2, 0.03),
            compare(jr.h2, jp.h2, "m"));
    r.check("upstream depth within 3% of h1", within(jr.h1, jp.h1, 0.03),
            compare(jr.h1, jp.h1, "m"));
    const bool toeEverywhere = jr.toeFound == jr.samples && jr.samples > 0;
    const bool middle = toeEverywhere && jr.toeMean >= 0.25 * jp.length &&
                        jr.toeMean <= 0.75 * jp.length;
    r.check("toe inside the middle half of the flume", middle,
            "toe " + number(jr.toeMean) + " m in [" + number(0.25 * jp.length) + ", " +
                number(0.75 * jp.length) + "] m" +
                (toeEverywhere ? "" : "; no toe at " +
                                          std::to_string(jr.samples - jr.toeFound) + " times"));
    const bool drift = toeEverywhere && jr.toeFit.valid() &&
                       std::abs(jr.toeFit.slope) < 0.01 * jp.U1;
    r.check("toe drift below 1% of U1", drift,
            "|" + number(jr.toeFit.valid() ? jr.toeFit.slope : nan) + "| m/s vs " +
                number(0.01 * jp.U1) + " m/s" + (jr.toeFit.valid() ? "" : " (fewer than 2 toes)"));
    r.check("outflow discharge within 2% of h1 U1", within(jr.qOut, q1, 0.02),
            compare(jr.qOut, q1, "m2/s"));
    const bool noneLost = belowBed == 0 && (!bLast || (backflow == 0 && (!std::isfinite(unaccounted) ||
                                                                         unaccounted == 0)));
    r.check("no particle lost (wall, inlet)", noneLost,
            "backflow " + number(backflow) + ", below bed " + std::to_string(belowBed) +
                ", unaccounted " + number(unaccounted) +
                (bLast ? "" : " (no uniform/buffers: counters unknown)"));
}

// ---------------------------------------------------------------------------------------
// dam break

void damBreakReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                    const std::vector<std::size_t>& window, Report& r,
                    std::vector<Scalar>& frontSeries) {
    const sampling::DamBreakParams& bp = s.damBreak;
    std::vector<sampling::DamBreakSample> ds;
    for (std::size_t i : window) {
        ds.push_back({samples[i].t, samples[i].profile});
    }
    const sampling::DamBreakResult br = sampling::analyseDamBreak(ds, bp);
    for (const Sampled& a : samples) {
        const auto f = sampling::boreFront(a.profile, bp, br.stoker);
        frontSeries.push_back(f ? *f : nan);
    }
    r.section("Case");
    r.value("h0", bp.h0, "m", "column behind the gate");
    r.value("h1", bp.h1, "m", "still water downstream");
    r.value("gate x0", bp.x0, "m");
    r.value("dx", s.dx, "m", "particle spacing");
    r.value("resolution h1/dx", bp.h1 / s.dx, "", "particles per h1");
    r.value("averaging window", samples[window.back()].t - samples[window.front()].t, "s",
            windowText(samples, window));

    r.section("Stoker (shallow water)");
    r.value("hm", br.stoker.hm, "m", "depth behind the bore");
    r.value("um", br.stoker.um, "m/s");
    r.value("S", br.stoker.S, "m/s", "bore speed");

    r.section("Bore");
    r.value("front at the last time", frontSeries.back(), "m",
            "last x where depth >= h1 + (hm - h1)/2, t = " + samples.back().name);
    r.value("front travel from x0", frontSeries.back() - bp.x0, "m");
    r.value("bore speed", br.frontFit.valid() ? br.frontFit.slope : nan, "m/s",
            "least-squares fit of front(t), +- " + number(br.frontFit.slopeError) + " m/s, " +
                std::to_string(br.frontFit.n) + " times");
    r.value("bore height", br.boreHeight, "m",
            "mean depth over front - " + number(bp.behindFrom) + " .. front - " +
                number(bp.behindTo) + " m, " + std::to_string(br.heightSamples) + " times");

    r.check("bore speed within 3% of Stoker S",
            br.frontFit.valid() && within(br.frontFit.slope, br.stoker.S, 0.03),
            compare(br.frontFit.valid() ? br.frontFit.slope : nan, br.stoker.S, "m/s"));
    r.check("bore height within 3% of Stoker hm", within(br.boreHeight, br.stoker.hm, 0.03),
            compare(br.boreHeight, br.stoker.hm, "m"));
}

// ---------------------------------------------------------------------------------------
// tank

void tankReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, Report& r) {
    const sampling::TankParams& tp = s.tank;
    const Scalar c = std::sqrt(tp.g * tp.depth);
    const Scalar pRef = tp.rho0 * tp.g * tp.depth;
    Scalar rms = 0, pErr = -1, pWorst = nan, hErr = 0;
    for (std::size_t i : window) {
        const sampling::TankMeasures& m = samples[i].tank;
        rms = std::max(rms, m.rmsVelocity);
        const Scalar e = std::abs(m.bedPressure / pRef - 1);
        if (!(e <= pErr)) { // also takes a NaN, which then fails the target
            pErr = std::isfinite(e) ? e : std::numeric_limits<Scalar>::infinity();
            pWorst = m.bedPressure;
        }
        hErr = std::max(hErr, m.maxSurfaceError);
    }
    const sampling::TankMeasures& last = samples[window.back()].tank;
    const auto probes = sampling::tankProbes(tp);

    r.section("Case");
    r.value("H", tp.depth, "m", "still-water depth");
    r.value("L", tp.length, "m", "tank length");
    r.value("dx", s.dx, "m", "particle spacing");
    r.value("resolution H/dx", tp.depth / s.dx, "", "particles per H");
    r.value("averaging window", samples[window.back()].t - samples[window.front()].t, "s",
            windowText(samples, window) + "; worst value over it");

    r.section("At rest");
    r.value("RMS |U| last", last.rmsVelocity, "m/s", "fluid particles, t = " +
                                                         samples[window.back()].name);
    r.value("RMS |U| / sqrt(g H) worst", rms / c, "", "sqrt(g H) = " + number(c) + " m/s");
    r.section("Bed pressure");
    r.note("  bed pressure = mean over the lowest row of fluid particles of p + rho0 g y,");
    r.note("  i.e. the hydrostatic pressure extrapolated from that row to the bed");
    r.value("bed pressure last", last.bedPressure, "Pa", "rho0 g H = " + number(pRef) + " Pa");
    r.value("bed pressure worst", pWorst, "Pa", "largest |p/(rho0 g H) - 1| in the window");
    r.section("Free surface");
    r.value("mean depth last", last.meanDepth, "m",
            "probes x = " + number(probes.front()) + " .. " + number(probes.back()) + " m");
    r.value("max |h - H| last", last.maxSurfaceError, "m");
    r.value("max |h - H| / dx worst", hErr / s.dx, "");

    r.check("RMS velocity below 1% of sqrt(g H)", rms < 0.01 * c,
            number(rms / c) + " vs 0.01");
    r.check("bed pressure within 2% of rho0 g H", pErr <= 0.02 && std::isfinite(pWorst),
            compare(pWorst, pRef, "Pa"));
    r.check("free surface within dx of H", hErr < s.dx,
            "max |h - H| " + number(hErr) + " m vs dx " + number(s.dx) + " m");
}

/// Nearest sampled index of each requested time (each index once, in order).
std::vector<std::size_t> nearestIndices(const std::vector<Scalar>& want,
                                        const std::vector<Scalar>& have) {
    std::vector<std::size_t> out;
    for (Scalar t : want) {
        std::size_t best = 0;
        for (std::size_t i = 1; i < have.size(); ++i) {
            if (std::abs(have[i] - t) < std::abs(have[best] - t)) {
                best = i;
            }
        }
        if (std::find(out.begin(), out.end(), best) == out.end()) {
            out.push_back(best);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

std::vector<std::size_t> windowIndices(const Averaging& a, const std::vector<Scalar>& times) {
    std::vector<std::size_t> w;
    if (times.empty()) {
        return w;
    }
    const Scalar t0 = times.front(), t1 = times.back();
    const Scalar eps = 1e-9 * std::max(1.0, std::abs(t1));
    for (std::size_t i = 0; i < times.size(); ++i) {
        const Scalar t = times[i];
        bool in = false;
        switch (a.mode) {
        case Averaging::Mode::lastTime:
            in = i + 1 == times.size();
            break;
        case Averaging::Mode::lastFraction:
            in = t >= t1 - a.fraction * (t1 - t0) - eps;
            break;
        case Averaging::Mode::interval:
            in = t >= a.startTime - eps && t <= a.endTime + eps;
            break;
        }
        if (in) {
            w.push_back(i);
        }
    }
    if (w.empty()) {
        throw InputError(a.file, a.line, "averaging",
                         "no sampled write time in [" + number(a.startTime) + ", " +
                             number(a.endTime) + "] s (the times run from " + number(t0) +
                             " to " + number(t1) + " s)");
    }
    return w;
}

RunResult run(const SampleSettings& s, const RunOptions& o, std::ostream& log) {
    RunResult result;
    result.outputDir = o.caseDir / "postProcessing" / "jumpSample";
    PendingFiles out;

    // Times with particles only (a time folder may hold uniform/ alone).
    std::vector<std::pair<Scalar, std::string>> times;
    for (const auto& t : o.times) {
        if (fs::is_directory(o.caseDir / t.second / "particles")) {
            times.push_back(t);
        } else {
            log << "Warning: " << t.second << "/particles missing: time skipped\n";
        }
    }
    if (times.empty()) {
        throw Error("jumpSample: no time folder with particles selected in " +
                    o.caseDir.string());
    }
    std::vector<Scalar> values;
    for (const auto& t : times) {
        values.push_back(t.first);
    }
    const std::vector<std::size_t> window = windowIndices(s.averaging, values);
    const bool plots = o.plots && s.plots.enabled;
    std::vector<std::size_t> fieldIdx;
    if (plots) {
        fieldIdx = s.plots.fieldTimes.empty() ? std::vector<std::size_t>{times.size() - 1}
                                              : nearestIndices(s.plots.fieldTimes, values);
    }

    const std::vector<Scalar> xs =
        sampling::probePositions(s.profileFrom, s.profileTo, s.profileSpacing);
    std::vector<Sampled> samples;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const auto& [t, name] = times[i];
        const ParticleSet ps = io::readParticles(o.caseDir / name / "particles");
        Sampled a;
        a.t = t;
        a.name = name;
        a.profile.x = xs;
        a.profile.h = sampling::surfaceDepths(ps, xs, s.surface);
        a.probes = sampling::surfaceDepths(ps, s.sections, s.surface);
        a.belowBed = sampling::countBelowBed(ps, s.surface.bedY);
        a.nonWall = countNonWall(ps);
        if (s.type == ReportType::jump) {
            a.qIn = sampling::sectionDischarge(ps, s.inflowSection, s.sectionWidth);
            const auto& up = s.jump.upstream;
            a.qUpstream = sampling::rangeDischarge(ps, up.from, up.to);
            a.qOut = sampling::sectionDischarge(ps, s.outflowSection, s.sectionWidth);
        } else if (s.type == ReportType::tank) {
            a.tank = sampling::measureTank(ps, s.tank);
        }
        writeSurface(out, result.outputDir / name / "surface.dat", a.profile, t);
        if (std::find(fieldIdx.begin(), fieldIdx.end(), i) != fieldIdx.end()) {
            writeParticlesDat(out, result.outputDir / name / "particles.dat", ps, t);
        }
        log << "Time = " << name << "  particles " << ps.size() << ", mean h(x) "
            << number(sampling::meanDepth(a.profile, s.profileFrom, s.profileTo)) << " m\n";
        samples.push_back(std::move(a));
    }
    writeProbes(out, result.outputDir / "depthProbes.dat", s.sections, samples);

    Report& r = result.report;
    const std::string caseName = fs::weakly_canonical(fs::absolute(o.caseDir)).filename().string();
    r = Report("jumpSample report: " + caseName + " (report " + reportName(s.type) + ")");
    std::vector<std::pair<std::string, Scalar>> levels;
    if (s.type == ReportType::jump) {
        std::vector<Scalar> toe;
        jumpReport(s, samples, window, o.caseDir, r, toe);
        writeSeries(out, result.outputDir / "toe.dat",
                    std::string("# Jump toe (") +
                        (s.jump.undular ? "first crest" : "first rise to h1 + (h2 - h1)/2") +
                        "), nan where none\n# Time  x_toe [m]\n",
                    values, toe);
        std::ostringstream os;
        os << "# Discharge per unit width [m2/s] at every write time: Hann-weighted sum of\n"
              "# u V at the inflow and outflow sections, box mean over the upstream range\n"
              "# Time  qInflow  qUpstream  qOutflow\n";
        for (const Sampled& a : samples) {
            os << fmt(a.t) << " " << fmt(a.qIn) << " " << fmt(a.qUpstream) << " "
               << fmt(a.qOut) << "\n";
        }
        out.add(result.outputDir / "discharge.dat", os.str());
        levels = {{"h1", s.jump.h1}, {"h2 Belanger", s.jump.h2}};
    } else if (s.type == ReportType::damBreak) {
        std::vector<Scalar> front;
        damBreakReport(s, samples, window, r, front);
        writeSeries(out, result.outputDir / "front.dat",
                    "# Bore front (last x where depth >= h1 + (hm - h1)/2), nan where none\n"
                    "# Time  x_front [m]\n",
                    values, front);
        const auto st = sampling::stoker(s.damBreak.h0, s.damBreak.h1, s.g);
        levels = {{"h1", s.damBreak.h1}, {"hm Stoker", st.hm}, {"h0", s.damBreak.h0}};
    } else {
        tankReport(s, samples, window, r);
        std::ostringstream os;
        os << "# Tank at rest: RMS |U| / sqrt(g H), bed pressure / (rho0 g H), "
              "max |h - H| / dx\n# Time  rmsU  bedPressure  surfaceError\n";
        const Scalar c = std::sqrt(s.tank.g * s.tank.depth);
        const Scalar pRef = s.tank.rho0 * s.tank.g * s.tank.depth;
        for (const Sampled& a : samples) {
            os << fmt(a.t) << " " << fmt(a.tank.rmsVelocity / c) << " "
               << fmt(a.tank.bedPressure / pRef) << " " << fmt(a.tank.maxSurfaceError / s.dx)
               << "\n";
        }
        out.add(result.outputDir / "tank.dat", os.str());
        levels = {{"H", s.tank.depth}};
    }
    out.add(result.outputDir / "report.dat", r.text());
    out.writeAll();

    if (plots) {
        PlotRequest pr;
        pr.dir = result.outputDir;
        pr.title = caseName;
        const std::size_t nProfiles =
            std::min<std::size_t>(static_cast<std::size_t>(s.plots.profiles), samples.size());
        Scalar top = 0;
        for (std::size_t k = samples.size() - nProfiles; k < samples.size(); ++k) {
            pr.profileTimes.push_back(samples[k].name);
            for (Scalar h : samples[k].profile.h) {
                top = std::max(top, h);
            }
        }
        for (const auto& lv : levels) {
            top = std::max(top, lv.second);
        }
        for (std::size_t i : fieldIdx) {
            pr.fieldTimes.push_back(samples[i].name);
            for (Scalar h : samples[i].profile.h) {
                top = std::max(top, h);
            }
        }
        pr.levels = levels;
        pr.xMin = s.profileFrom;
        pr.xMax = s.profileTo;
        pr.yMax = 1.3 * top;
        // Dots about 3/4 of the on-screen row spacing: rows stay apart, and in the wide
        // (depth-stretched) pictures the dots of a row merge into a band, like a field.
        const Scalar width = pr.xMax - pr.xMin;
        const Scalar pxPerM = width / pr.yMax <= 4 ? 720.0 / width : 340.0 / pr.yMax;
        pr.pointSize = std::clamp(pxPerM * s.dx / 12.0, 0.15, 2.0);
        result.pngs = makePlots(pr, log);
    }
    return result;
}

} // namespace wcsph::jumpSample
