#include "JumpStructureReport.hpp"

#include "sampling/Hydraulics.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace wcsph::jumpSample {

using sampling::number;
using sampling::Regime;

namespace {

constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();

/// "valid for 2.5 <= Fr1" or "OUTSIDE its range 2.5 <= Fr1 (Fr1 = 1.88)": every line that
/// uses a literature formula says whether the case lies in the formula's range.
std::string validity(Scalar fr1, Scalar lo, Scalar hi) {
    std::string range = (std::isfinite(lo) ? number(lo) + " <= " : std::string()) + "Fr1" +
                        (std::isfinite(hi) ? " <= " + number(hi) : std::string());
    const bool inside = fr1 >= lo && fr1 <= hi;
    return inside ? "valid for " + range
                  : "OUTSIDE its range " + range + " (Fr1 = " + number(fr1, 3) + ")";
}

std::string fmt(Scalar v) {
    if (!std::isfinite(v)) {
        return "nan";
    }
    std::ostringstream os;
    os << std::setprecision(8) << v;
    return os.str();
}

/// The normalising roller length and toe of the roller profile.
Scalar rollerLength(const sampling::JumpStructure& st) { return st.roller.hager.length; }

} // namespace

void structureSections(const SampleSettings& s, const sampling::JumpResult& jr,
                       const sampling::JumpStructure& st, sampling::Report& r) {
    const sampling::JumpParams& jp = s.jump;
    const sampling::RollerResult& ro = st.roller;
    const Scalar fr1 = sampling::froude(jp.U1, jp.h1, jp.g);
    const std::string hager = validity(fr1, 2.5, inf);
    const std::string wang = validity(fr1, 3.8, 10);
    const std::string searchTo = number(jp.downstream.to);

    r.section("Structure of the jump (window-mean surface, doc/jumpSample.md)");
    r.note("  literature values from the imposed h1 and Fr1; ratios are measured / literature");
    const char* rule = ro.regime == Regime::breaking
                           ? "mean surface velocity <= 0 past the toe: a surface roller"
                       : ro.regime == Regime::undular
                           ? "no surface backflow; a crest above h2 and a trough: a wave train"
                           : "no toe, or neither a surface backflow nor a wave train";
    r.word("regime", sampling::regimeName(ro.regime), rule);
    r.value("mean-surface toe", ro.toe, "m", "tangent through the 10% and 30% points of the rise");
    r.value("min mean surface velocity", ro.minSurfaceVelocity, "m/s",
            "top layer " + number(jp.surfaceLayer) + " m, toe .. x = " + searchTo + " m");
    if (ro.crest) {
        r.value("first crest (mean surface)", ro.firstCrest.x, "m",
                "depth " + number(ro.firstCrest.h) + " m");
    }
    r.value("Lr (" + number(jp.rollerLevel) + " h2)", ro.levelLength, "m",
            "toe to where the mean surface reaches " + number(jp.rollerLevel) + " h2 measured");
    r.value("Lr (surface velocity)", ro.velocityLength, "m",
            "toe to the last x <= " + searchTo + " m with mean surface velocity <= 0");
    r.value("Lr Hager 1990", st.rollerHager, "m", "h1 (-12 + 160 tanh(Fr1/20)); " + hager);
    r.value("Lr Wang & Chanson 2015", st.rollerWangChanson, "m", "6 h1 (Fr1 - 1); " + wang);
    r.value("Lr (level) / h1", ro.levelLength / jp.h1, "");
    r.value("Lr (velocity) / h1", ro.velocityLength / jp.h1, "");
    r.value("Lr (level) / Hager", ro.levelLength / st.rollerHager, "", hager);
    r.value("Lr (velocity) / Hager", ro.velocityLength / st.rollerHager, "", hager);
    r.value("Lr (level) / Wang-Chanson", ro.levelLength / st.rollerWangChanson, "", wang);
    r.value("Lr (velocity) / Wang-Chanson", ro.velocityLength / st.rollerWangChanson, "", wang);
    r.value("jump length Lj", ro.jumpLength, "m",
            "toe to where the mean surface reaches " + number(jp.jumpLevel) + " h2 measured" +
                (ro.regime == Regime::undular ? " (undular: the rise to the first crest)" : ""));
    r.value("Lj / h2", ro.jumpLength / jr.h2, "", "h2 measured");
    r.value("Lj USBR 6 h2", st.jumpUSBR, "m",
            "Belanger h2; " + validity(fr1, 4, 20) + ", 'somewhat less' below");
    r.value("Lj Silvester 1964", st.jumpSilvester, "m",
            "9.75 h1 (Fr1 - 1)^1.01; recalled, range not confirmed");
    r.value("Lj / USBR", ro.jumpLength / st.jumpUSBR, "", validity(fr1, 4, 20));
    r.value("Lj / Silvester", ro.jumpLength / st.jumpSilvester, "");

    r.section("Roller profile against Hager: (eta - h1)/(h2 - h1) = tanh(1.5 x/Lr)");
    r.note("  x from the mean-surface toe, normalised by Lr (level); measured h1, h2; " + hager);
    r.value("normalising Lr", rollerLength(st), "m",
            ro.regime == Regime::breaking ? "Lr (level)" : "no roller");
    r.value("rms difference", ro.hager.rms, "",
            std::to_string(ro.hager.points) + " probes with 0 <= x/Lr <= 1");
    for (std::size_t k = 0; k < sampling::hagerPoints.size(); ++k) {
        const Scalar X = sampling::hagerPoints[k];
        r.value("profile at x/Lr = " + number(X), ro.hager.at[k], "",
                "Hager " + number(sampling::hagerProfile(X), 3));
    }

    r.section("Head loss (E1 - E2)/E1");
    r.note("  figures, not targets: below Fr1 = 1.7 the loss (< 2 %) is within the noise of h2");
    r.value("measured", st.headLossMeasured, "",
            "E = h + q^2/(2 g h^2), measured depths, q inflow section");
    r.value("exact, measured depths", st.headLossExactMeasured, "",
            "(Y-1)^3/(2Y(2+Fr1^2)), Y = h2/h1 measured, Fr1 of q inflow");
    r.value("exact, Belanger depths", st.headLossExactBelanger, "",
            "Y = Belanger h2 / h1, Fr1 imposed");
    r.value("measured - exact (measured)", 100 * (st.headLossMeasured /
                                                 st.headLossExactMeasured - 1),
            "%", "relative difference; issue target: within 10 %");
    r.value("measured - exact (Belanger)", 100 * (st.headLossMeasured /
                                                 st.headLossExactBelanger - 1),
            "%", "relative difference; issue target: within 15 %");

    const sampling::Oscillation& o = st.toe;
    r.section("Toe oscillation (window toe series, detrended by the drift line)");
    r.value("toe rms", o.rms, "m", std::to_string(o.n) + " toe samples");
    r.value("toe rms / h1", o.rms / jp.h1, "");
    r.value("dominant frequency", o.frequency, "Hz",
            o.n < sampling::minOscillationSamples
                ? "n/a: fewer than " + std::to_string(sampling::minOscillationSamples) +
                      " samples"
                : "periodogram peak; resolution 1/T = " + number(o.resolution, 3) + " Hz");
    r.value("Nyquist frequency", o.nyquist, "Hz",
            "1/(2 dt) of the write times: faster oscillations alias below it");
    r.value("frequency h1 / U1", o.frequency * jp.h1 / jp.U1, "",
            "dimensionless (toe 0.003 - 0.01 recalled, unverified)");

    r.section("Free-surface fluctuation (RMS over time of eta(x, t) about its mean)");
    r.value("rms eta downstream", st.fluctuationDownstream, "m",
            "mean over x = " + number(jp.downstream.from) + " .. " + searchTo + " m");
    r.value("rms eta downstream / (h2 - h1)", st.fluctuationDownstream / (jr.h2 - jr.h1), "",
            "measured depths; amplitudes are scale-free (Wang & Chanson 2016)");
    r.value("max rms eta", st.fluctuationMax, "m", "from the toe to x = " + searchTo + " m");
    r.value("x of max rms eta", st.fluctuationMaxX, "m");
    r.value("(x - toe) / Lr of max rms", (st.fluctuationMaxX - ro.toe) / rollerLength(st), "",
            "Chachereau & Chanson 2011: in the first part of the roller; " +
                validity(fr1, 2.4, 5.1));

    r.section("Pressure noise: rms of (p - rho0 g (eta - y)) / (rho0 g h1), window mean");
    r.value("subcritical reach", st.noiseSubcritical, "",
            "fluid particles, x = " + number(jp.downstream.from) + " .. " + searchTo + " m");
    r.value("roller", st.noiseRoller, "",
            std::isfinite(st.noiseRoller)
                ? "x = toe .. toe + Lr = " + number(ro.toe) + " .. " +
                      number(ro.toe + rollerLength(st)) + " m (not hydrostatic there)"
                : "no roller");
}

void rangeNotes(const sampling::JumpParams& jp, const sampling::JumpResult& jr,
                const sampling::JumpStructure& st, sampling::Report& r) {
    Scalar minToe = inf, maxToe = -inf;
    for (Scalar t : jr.toe) {
        if (std::isfinite(t)) {
            minToe = std::min(minToe, t);
            maxToe = std::max(maxToe, t);
        }
    }
    const sampling::RollerResult& ro = st.roller;
    if (std::isfinite(ro.toe)) {
        minToe = std::min(minToe, ro.toe);
    }
    if (std::isfinite(minToe) && jp.upstream.to > minToe) {
        r.note("NOTE: the upstream range x = " + number(jp.upstream.from) + " .. " +
               number(jp.upstream.to) + " m reaches the toe (x = " + number(minToe) +
               " m at the earliest): h1 and Fr1 measured there are not the inflow's");
    }
    // The end of the jump: the furthest of the roller ends, the jump end and the toe.
    Scalar end = maxToe;
    for (Scalar x : {ro.levelEnd, ro.velocityEnd, ro.jumpEnd}) {
        if (std::isfinite(x)) {
            end = std::max(end, x);
        }
    }
    if (std::isfinite(end) && jp.downstream.from < end) {
        r.note("NOTE: the downstream range x = " + number(jp.downstream.from) + " .. " +
               number(jp.downstream.to) + " m overlaps the jump (it reaches x = " +
               number(end) + " m): h2 measured there is not the subcritical depth");
    }
}

std::string meanSurfaceText(const sampling::JumpStructure& st) {
    std::ostringstream os;
    os << "# Window-mean free surface (jumpSample): mean and RMS over the window times of\n"
          "# eta(x, t), and the mean x-velocity of the top layer (nan: no particle there)\n"
          "# x [m]  eta mean [m]  eta rms [m]  u surface [m/s]\n";
    const auto& m = st.surface.mean;
    for (std::size_t i = 0; i < m.size(); ++i) {
        os << fmt(m.x[i]) << " " << fmt(m.h[i]) << " " << fmt(st.surface.rms[i]) << " "
           << fmt(i < st.surfaceVelocity.size() ? st.surfaceVelocity[i] : nan) << "\n";
    }
    return os.str();
}

std::string rollerProfileText(const sampling::JumpStructure& st,
                              const sampling::JumpResult& jr) {
    std::ostringstream os;
    const Scalar Lr = rollerLength(st);
    os << "# Roller profile (jumpSample): X = (x - toe)/Lr with the mean-surface toe "
       << fmt(st.roller.toe) << " m and Lr " << fmt(Lr) << " m;\n# F = (eta - h1)/(h2 - h1) "
       << "of the window-mean surface, h1 " << fmt(jr.h1) << " m, h2 " << fmt(jr.h2)
       << " m measured;\n# Hager's tanh(1.5 X) (0 upstream of the toe)."
       << (std::isfinite(Lr) ? "" : " No roller: no points.") << "\n# X  F  Hager\n";
    for (const auto& q : sampling::normalisedProfile(st.surface.mean, st.roller.toe, Lr, jr.h1,
                                                     jr.h2, -0.25, 2)) {
        os << fmt(q.X) << " " << fmt(q.F) << " " << fmt(q.hager) << "\n";
    }
    return os.str();
}

void jumpValues(const SampleSettings& s, const sampling::JumpResult& jr,
                const sampling::JumpStructure& st, sampling::ReportValues& v) {
    const sampling::JumpParams& jp = s.jump;
    const sampling::RollerResult& ro = st.roller;
    v.set("Fr1Imposed", sampling::froude(jp.U1, jp.h1, jp.g));
    v.set("Fr1Measured", jr.Fr1);
    v.set("h1Imposed", jp.h1);
    v.set("h1Measured", jr.h1);
    v.set("h2Belanger", jp.h2);
    v.set("h2Measured", jr.h2);
    v.set("h2Error", 100 * (jr.h2 / jp.h2 - 1));
    v.set("h1Error", 100 * (jr.h1 / jp.h1 - 1));
    v.set("toeMean", jr.toeMean);
    v.set("toeOverL", jr.toeMean / jp.length);
    v.set("toeDriftOverU1", jr.toeFit.valid() ? 100 * jr.toeFit.slope / jp.U1 : nan);
    v.set("qOutError", 100 * (jr.qOut / (jp.h1 * jp.U1) - 1));
    v.set("rollerToe", ro.toe);
    v.set("rollerLengthLevel", ro.levelLength);
    v.set("rollerLengthVelocity", ro.velocityLength);
    v.set("rollerLengthHager", st.rollerHager);
    v.set("rollerLengthWangChanson", st.rollerWangChanson);
    v.set("jumpLength", ro.jumpLength);
    v.set("jumpLengthUSBR", st.jumpUSBR);
    v.set("jumpLengthSilvester", st.jumpSilvester);
    v.set("profileRmsHager", ro.hager.rms);
    v.set("headLossRatioMeasured", st.headLossMeasured);
    v.set("headLossRatioExactMeasured", st.headLossExactMeasured);
    v.set("headLossRatioExactBelanger", st.headLossExactBelanger);
    v.set("regime", std::string(sampling::regimeName(ro.regime)));
    v.set("toeRms", st.toe.rms);
    v.set("toeFrequency", st.toe.frequency);
    v.set("toeNyquist", st.toe.nyquist);
    v.set("surfaceFluctuation", st.fluctuationDownstream);
    v.set("surfaceFluctuationMaxX", st.fluctuationMaxX);
    v.set("densityNoiseSubcritical", st.noiseSubcritical);
    v.set("densityNoiseRoller", st.noiseRoller);
}

} // namespace wcsph::jumpSample
