#include "CaseReports.hpp"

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

std::string rangeText(const sampling::XRange& r) {
    return "x = " + number(r.from) + " .. " + number(r.to) + " m";
}

std::string windowText(const std::vector<Sampled>& samples, const std::vector<std::size_t>& w) {
    return "t = " + number(samples[w.front()].t) + " .. " + number(samples[w.back()].t) +
           " s, " + std::to_string(w.size()) + " write times";
}

} // namespace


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
    const bool noneUnaccounted = !std::isfinite(unaccounted) || unaccounted == 0;
    const bool noneLost = belowBed == 0 && (!bLast || (backflow == 0 && noneUnaccounted));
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

} // namespace wcsph::jumpSample
