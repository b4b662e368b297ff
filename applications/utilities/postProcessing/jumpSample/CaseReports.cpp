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
} // namespace

// ---------------------------------------------------------------------------------------
// shared by the reports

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
    b.outflowVelocity =
        d.getOrDefault<Scalar>("outflowVelocity", std::numeric_limits<Scalar>::quiet_NaN());
    return b;
}

std::string rangeText(const sampling::XRange& r) {
    return "x = " + number(r.from) + " .. " + number(r.to) + " m";
}

std::string windowText(const std::vector<Sampled>& samples, const std::vector<std::size_t>& w) {
    return "t = " + number(samples[w.front()].t) + " .. " + number(samples[w.back()].t) +
           " s, " + std::to_string(w.size()) + " write times";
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
    const bool floor = !s.surface.floor.bed.empty() || !s.surface.floor.solids.empty();
    Scalar slopeWorst = nan, slopeErr = -1;
    if (floor) {
        r.note("  with a bed or blocks: each particle within dx of the floor extrapolates");
        r.note("  p + rho0 g (y - floor) against rho0 g (H - floor), H the level; x rho0 g H");
        for (std::size_t i : window) {
            const Scalar sp = samples[i].tank.slopePressure;
            const Scalar e = std::abs(sp / pRef - 1);
            if (std::isfinite(sp) && !(e <= slopeErr)) {
                slopeErr = e;
                slopeWorst = sp;
            }
        }
        r.value("slope pressure worst", slopeWorst, "Pa",
                "the particles over sloped bed only (n/a: no slope)");
    }
    r.section("Free surface");
    r.value("mean depth last", last.meanDepth, "m",
            "probes x = " + number(probes.front()) + " .. " + number(probes.back()) + " m");
    r.value("max |h - H| last", last.maxSurfaceError, "m");
    r.value("max |h - H| / dx worst", hErr / s.dx, "");

    r.check("RMS velocity below 1% of sqrt(g H)", rms < 0.01 * c,
            number(rms / c) + " vs 0.01");
    r.check("bed pressure within 2% of rho0 g H", pErr <= 0.02 && std::isfinite(pWorst),
            compare(pWorst, pRef, "Pa"));
    if (floor) {
        std::size_t behind = 0;
        for (const Sampled& a : samples) {
            behind = std::max(behind, a.belowBed);
        }
        if (std::isfinite(slopeWorst)) {
            r.check("pressure along the slope within 2% of hydrostatic", slopeErr <= 0.02,
                    compare(slopeWorst, pRef, "Pa"));
        }
        r.check("no fluid particle behind a wall", behind == 0,
                std::to_string(behind) + " at the worst write (below the bed or inside a "
                                         "block)");
    }
    r.check("free surface within dx of H", hErr < s.dx,
            "max |h - H| " + number(hErr) + " m vs dx " + number(s.dx) + " m");
}

} // namespace wcsph::jumpSample
