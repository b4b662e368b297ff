/// \file JumpReport.cpp
/// \brief jumpSample's jump report: conjugate depths, discharges, toe, energy, the jump's
/// structure (JumpStructureReport.cpp), the bed distance and lost particles, then the
/// targets; and the figures of reportValues.dat.

#include "CaseReports.hpp"
#include "JumpStructureReport.hpp"

#include "sampling/Hydraulics.hpp"
#include "sampling/JumpStructure.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace wcsph::jumpSample {

namespace fs = std::filesystem;
using sampling::compare;
using sampling::number;
using sampling::Report;
using sampling::ReportValues;
using sampling::within;

namespace {

constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

struct WallMinimum {
    Scalar distance = std::numeric_limits<Scalar>::infinity(); ///< [m]
    std::string time = "n/a";
};

/// The smallest fluid-to-wall distance over every sampled time, and its time.
WallMinimum closestToWall(const std::vector<Sampled>& samples) {
    WallMinimum m;
    for (const Sampled& a : samples) {
        if (a.wall.distance < m.distance) {
            m.distance = a.wall.distance;
            m.time = a.name;
        }
    }
    return m;
}

/// The window mean of the raw depth profiles.
sampling::DepthProfile meanProfile(const std::vector<Sampled>& samples,
                                   const std::vector<std::size_t>& window) {
    sampling::DepthProfile m = samples[window.front()].profile;
    std::fill(m.h.begin(), m.h.end(), 0.0);
    for (std::size_t i : window) {
        for (std::size_t k = 0; k < m.h.size(); ++k) {
            m.h[k] += samples[i].profile.h[k] / static_cast<Scalar>(window.size());
        }
    }
    return m;
}

/// Mean (and minimum) of a profile over [from, to]; NaN when no probe lies there.
Scalar profileMean(const sampling::DepthProfile& p, Scalar from, Scalar to, bool minimum = false) {
    Scalar sum = 0, lo = std::numeric_limits<Scalar>::infinity();
    std::size_t n = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (p.x[k] >= from && p.x[k] <= to) {
            sum += p.h[k];
            lo = std::min(lo, p.h[k]);
            ++n;
        }
    }
    if (n == 0) {
        return nan;
    }
    return minimum ? lo : sum / static_cast<Scalar>(n);
}

/// The window mean of total_x of a forces function over [t0, t1] (every start folder's
/// postProcessing/<name>/<start>/force.dat), and the number of rows used.
std::pair<Scalar, std::size_t> meanForce(const fs::path& caseDir, const std::string& name,
                                         Scalar t0, Scalar t1) {
    Scalar sum = 0;
    std::size_t n = 0;
    const fs::path dir = caseDir / "postProcessing" / name;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        return {nan, 0};
    }
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        std::ifstream in(e.path() / "force.dat");
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') {
                continue;
            }
            std::istringstream ls(line);
            Scalar t = 0, fx = 0;
            if ((ls >> t >> fx) && t >= t0 - 1e-9 && t <= t1 + 1e-9 && std::isfinite(fx)) {
                sum += fx;
                ++n;
            }
        }
    }
    return {n ? sum / static_cast<Scalar>(n) : nan, n};
}

} // namespace

void jumpReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, const fs::path& caseDir, Report& r,
                ReportValues& values, JumpFiles& files) {
    std::vector<sampling::JumpSample> js;
    for (std::size_t i : window) {
        const Sampled& a = samples[i];
        js.push_back({a.t, a.profile, a.qIn, a.qUpstream, a.qOut});
    }
    sampling::JumpParams params = s.jump;
    bool fellBack = false;
    std::size_t crestsFound = 0;
    const sampling::JumpResult jr = sampling::analyseJumpAuto(js, params, fellBack, &crestsFound);
    const sampling::JumpParams& jp = params; // the analysis used
    files.undular = jp.undular;
    for (const Sampled& a : samples) {
        const auto toe = sampling::jumpToe(a.profile, jp);
        files.toe.push_back(toe ? *toe : nan);
    }
    sampling::StructureInput in;
    for (std::size_t i : window) {
        in.profiles.push_back(samples[i].profile);
        in.surfaceU.push_back(samples[i].surfaceU);
        in.pressureDeviation.push_back(samples[i].pressureDeviation);
    }
    const sampling::JumpStructure st = sampling::analyseStructure(in, jp, jr);
    const Scalar fr1 = sampling::froude(jp.U1, jp.h1, jp.g);
    const Scalar q1 = jp.h1 * jp.U1;

    r.section("Case");
    r.value("jump type", fr1, "Fr1",
            jp.undular ? "undular (toe = first crest)"
            : fellBack ? "full (toe = first rise to h1 + (h2-h1)/2): auto gave undular below "
                         "Fr1 = 1.7, but a first crest was found at " +
                             std::to_string(crestsFound) + " of " + std::to_string(jr.samples) +
                             " times"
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
    // The depth the mass fills, SUM V / length over the same ranges: it is what the
    // hydrostatic pressure on the bed carries. A disordered, shifted particle field swells,
    // and its surface then reads above it (doc/jumpSample.md, "Volume depths").
    Scalar vol1 = 0, vol2 = 0, force2 = 0;
    for (const std::size_t i : window) {
        vol1 += samples[i].upstream.volumeDepth / static_cast<Scalar>(window.size());
        vol2 += samples[i].downstream.volumeDepth / static_cast<Scalar>(window.size());
        force2 += samples[i].downstream.pressureForce / static_cast<Scalar>(window.size());
    }
    // The depth whose hydrostatic force rho0 g h^2 / 2 is the tailwater's own pressure force
    // SUM p V / length: what the momentum balance across the jump sees. A swollen column
    // carries the weight of its mass over a taller height, so its pressure force lies
    // between the hydrostatic forces of the volume depth and of the surface
    // (doc/validation.md, "Longer: the drift settles, the swelling grows").
    const Scalar pressureDepth2 =
        force2 > 0 ? std::sqrt(2 * force2 / (s.rho0 * jp.g)) : std::numeric_limits<Scalar>::quiet_NaN();
    {
        r.value("h1 volume depth", vol1, "m", "SUM m/rho / length over the upstream range");
        r.value("h2 volume depth", vol2, "m", "SUM m/rho / length over the downstream range");
        r.value("h2 volume depth error", 100 * (vol2 / jp.h2 - 1), "%", "against Belanger");
        r.value("h2 surface above volume", jr.h2 - vol2, "m",
                "downstream range: the swelling of a disordered particle field");
        r.value("h2 pressure depth", pressureDepth2, "m",
                "sqrt(2 SUM p V / length / (rho0 g)) downstream: the hydrostatic depth of the "
                "tailwater's pressure force, window mean");
        r.value("h2 pressure depth error", 100 * (pressureDepth2 / jp.h2 - 1), "%",
                "against Belanger: the momentum balance, free of the swelling");
    }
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
    Scalar tailgateU = nan;
    {
        // The tailgate (particleProperties outflow { tailgate }): its velocity over the
        // window, and the tailwater depth it lets through, q / U.
        std::vector<Scalar> us;
        for (const std::size_t k : window) {
            const auto b = readBuffers(caseDir / samples[k].name);
            if (b && std::isfinite(b->outflowVelocity)) {
                us.push_back(b->outflowVelocity);
            }
        }
        if (!us.empty()) {
            Scalar u = 0;
            for (const Scalar v : us) {
                u += v / static_cast<Scalar>(us.size());
            }
            tailgateU = u;
            r.value("tailgate outflow velocity", u, "m/s",
                    "window mean of " + std::to_string(us.size()) + " writes; U2 " +
                        number(s.U2) + " m/s");
            r.value("tailgate velocity / U2 - 1", 100 * (u / s.U2 - 1), "%",
                    "the tailwater it holds: q / U = " + number(q1 / u) + " m");
        }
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
                "per time: toe to " + number(jp.rollerLevel) + " h2 measured; found at " +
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

    structureSections(s, jr, st, r);
    files.meanSurface = meanSurfaceText(st);
    files.rollerProfile = rollerProfileText(st, jr);
    const WallMinimum wall = closestToWall(samples);
    r.section("Bed");
    std::string where = std::isfinite(wall.distance) ? "at t = " + wall.time + ", " : "";
    where += "over " + std::to_string(samples.size()) + " write times; as the solver's ";
    where += "\"closest fluid particle to a wall\"";
    r.value("closest fluid to the bed", wall.distance / s.dx, "dx", where);
    rangeNotes(jp, jr, st, r);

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
    r.value("behind a wall (max)", static_cast<Scalar>(belowBed), "",
            "fluid below the bed or inside a block or the gate, at any write");
    r.value("unaccounted", unaccounted, "",
            "N(0) + created - removed - backflow - N(t), non-wall particles");

    // ---- a basin (issue 12): the structures' force, the gate's jet ----
    const BasinSettings& bs = s.basin;
    const bool sill = bs.active && !bs.gate;
    // The forces' rows over the window; a window of one write time takes the rows since the
    // write before it (the forces are sampled between writes).
    const Scalar t1 = samples[window.back()].t;
    const Scalar t0 = window.size() == 1 && window.front() > 0 ? samples[window.front() - 1].t
                                                                : samples[window.front()].t;
    Scalar fMeasured = nan, fBalance = nan, hc = nan, qEnergy = nan, fAllWalls = nan;
    Scalar fVolume = nan, qEnergyVolume = nan, vc = 0;
    Scalar v1 = 0, v2 = 0, p1 = 0, p2 = 0, m1 = 0, m2 = 0;
    std::string forceNames;
    if (bs.active) {
        r.section("Basin");
        const sampling::DepthProfile mean = meanProfile(samples, window);
        // The sections from the particles themselves: the volume depths SUM V / length (the
        // depth the mass fills, that of an incompressible fluid), and the particles' own
        // pressure force SUM p V / length and momentum flux SUM m u^2 / length. A shifted,
        // disordered particle field swells: its surface can read 10 % above the depth its
        // mass fills (doc/validation.md, "Stilling basins").
        for (std::size_t i : window) {
            const Scalar w = 1.0 / static_cast<Scalar>(window.size());
            v1 += samples[i].upstream.volumeDepth * w;
            v2 += samples[i].downstream.volumeDepth * w;
            p1 += samples[i].upstream.pressureForce * w;
            p2 += samples[i].downstream.pressureForce * w;
            m1 += samples[i].upstream.momentumFlux * w;
            m2 += samples[i].downstream.momentumFlux * w;
            vc += samples[i].contracted.volumeDepth * w;
        }
        if (bs.gate) {
            const Scalar h0 = profileMean(mean, bs.reservoir.from, bs.reservoir.to);
            r.value("reservoir depth h0 measured", h0, "m",
                    "window mean over " + rangeText(bs.reservoir) + "; imposed " +
                        number(bs.h0) + " m");
            // The vena contracta: the shallowest mean depth between the gate and the toe.
            const Scalar toeEnd = std::isfinite(jr.toeMean) ? jr.toeMean : jp.length;
            hc = profileMean(mean, bs.gateEnd, std::max(bs.gateEnd, toeEnd - 2 * jp.h1), true);
            r.value("contracted depth measured", hc, "m",
                    "smallest window-mean depth from the gate to 2 h1 before the toe");
            r.value("Cc a", bs.contraction * bs.opening, "m",
                    "Cc = " + number(bs.contraction) + ", opening a = " + number(bs.opening) +
                        " m (sharp-edged gate, free flow)");
            const Scalar q = jr.qOut;
            const Scalar E0 = h0 + q * q / (2 * jp.g * h0 * h0);
            qEnergy = hc * std::sqrt(2 * jp.g * std::max<Scalar>(0, E0 - hc));
            r.value("q by the energy equation", qEnergy, "m2/s",
                    "hc sqrt(2 g (E0 - hc)), E0 = h0 + q^2/(2 g h0^2) = " + number(E0) + " m");
            r.value("contracted depth, volume", vc, "m",
                    "SUM V / length from 1 to 3 openings past the gate");
            qEnergyVolume = vc * std::sqrt(2 * jp.g * std::max<Scalar>(0, E0 - vc));
            r.value("q by the energy equation, volume", qEnergyVolume, "m2/s",
                    "with the volume contracted depth");
        }
        // The momentum balance from the toe (h1) to the tailwater (h2 measured), per metre:
        // F = rho g (h1^2 - h2^2) / 2 + rho q (U1 - U2), with q the imposed discharge.
        const Scalar U1m = q1 / jr.h1, U2m = q1 / jr.h2;
        fBalance = s.rho0 * jp.g * 0.5 * (jr.h1 * jr.h1 - jr.h2 * jr.h2) +
                   s.rho0 * q1 * (U1m - U2m);
        // The same balance with the volume depths, and with the particles' own pressure
        // force and momentum flux instead of the hydrostatic and uniform-velocity terms (the
        // solver conserves momentum pair by pair: in a steady state that one closes with the
        // force of all the walls).
        fVolume = s.rho0 * jp.g * 0.5 * (v1 * v1 - v2 * v2) +
                               s.rho0 * q1 * (q1 / v1 - q1 / v2);
        const Scalar fParticles = (p1 + m1) - (p2 + m2);
        if (sill) {
            r.value("apron end", bs.apronEnd, "m", "upstream face of block " + bs.firstBlock);
            r.value("momentum balance F", fBalance, "N/m",
                    "rho g (h1^2 - h2^2)/2 + rho q (U1 - U2), measured h1 and h2, q = h1 U1");
        }
        r.value("volume depths h1, h2", v1, "m",
                "and " + number(v2) + " m: SUM V / length over the two ranges (the surface "
                "reads " + number(jr.h1) + " and " + number(jr.h2) + " m)");
        r.value("pressure force at h1, h2", p1, "N/m",
                "and " + number(p2) + " N/m: SUM p V / length (hydrostatic of the volume "
                "depths: " + number(0.5 * s.rho0 * jp.g * v1 * v1) + " and " +
                number(0.5 * s.rho0 * jp.g * v2 * v2) + ")");
        if (sill) {
            r.value("momentum balance, volume depths", fVolume, "N/m",
                    "the formula above with the volume depths");
            r.value("momentum flux at h1, h2", m1, "N/m",
                    "and " + number(m2) + " N/m: SUM m u^2 / length (rho q^2 / h of the volume "
                    "depths: " + number(s.rho0 * q1 * q1 / v1) + " and " +
                    number(s.rho0 * q1 * q1 / v2) + ")");
            r.value("momentum balance, particles", fParticles, "N/m",
                    "(SUM p V + SUM m u^2) / length at h1 minus at h2: the solver's own");
        }
        for (const auto& f : bs.forces) {
            const auto [fx, rows] = meanForce(caseDir, f.name, t0, t1);
            std::string patches;
            for (const auto& p : f.patches) {
                patches.append(patches.empty() ? "" : " ").append(p);
            }
            r.value("force " + f.name + " x", fx, "N/m",
                    "(" + patches + "), window mean of " + std::to_string(rows) +
                        " rows of postProcessing/" + f.name);
            const bool onBlocks = std::find(f.patches.begin(), f.patches.end(), "bed") ==
                                      f.patches.end() &&
                                  std::find(f.patches.begin(), f.patches.end(), "gate") ==
                                      f.patches.end();
            if (rows > 0) {
                fAllWalls = std::isfinite(fAllWalls) ? fAllWalls + fx : fx;
            }
            if (sill && onBlocks && rows > 0) {
                fMeasured = std::isfinite(fMeasured) ? fMeasured + fx : fx;
                forceNames.append(forceNames.empty() ? "" : " + ").append(f.name);
            }
        }
        if (sill) {
            r.value("force / momentum balance", fMeasured / fBalance, "",
                    forceNames.empty() ? "no forces function on the blocks in controlDict"
                                       : forceNames);
            r.value("force / balance, volume depths", fMeasured / fVolume, "");
            r.value("all walls x / balance, particles", fAllWalls / fParticles, "",
                    "every forces function's total_x (blocks and bed) / the solver's balance");
        }
    }

    // ---- targets (issue 4) ----
    if (sill) {
        r.check("force on the blocks within 5% of the momentum balance",
                within(fMeasured, fBalance, 0.05),
                forceNames.empty() ? "no forces function on the blocks in system/controlDict"
                                   : compare(fMeasured, fBalance, "N/m") +
                                         "; with the volume depths " +
                                         compare(fMeasured, fVolume, "N/m"));
    } else {
        r.check(bs.gate ? "downstream depth within 3% of Belanger h2 of the jet"
                        : "downstream depth within 3% of Belanger h2",
                within(jr.h2, jp.h2, 0.03), compare(jr.h2, jp.h2, "m"));
    }
    if (bs.gate) {
        r.check("contracted depth within 5% of Cc a",
                within(hc, bs.contraction * bs.opening, 0.05),
                compare(hc, bs.contraction * bs.opening, "m") + "; volume depth " +
                    compare(vc, bs.contraction * bs.opening, "m"));
        r.check("discharge within 3% of the energy equation", within(jr.qOut, qEnergy, 0.03),
                compare(jr.qOut, qEnergy, "m2/s") + "; with the volume depth " +
                    compare(jr.qOut, qEnergyVolume, "m2/s"));
    } else {
        r.check("upstream depth within 3% of h1", within(jr.h1, jp.h1, 0.03),
                compare(jr.h1, jp.h1, "m"));
    }
    const bool toeEverywhere = jr.toeFound == jr.samples && jr.samples > 0;
    if (sill) {
        const bool onApron = toeEverywhere && jr.toeMean > 0 && jr.toeMean < bs.apronEnd;
        r.check("toe on the apron, upstream of " + bs.firstBlock, onApron,
                "toe " + number(jr.toeMean) + " m in (0, " + number(bs.apronEnd) + ") m" +
                    (toeEverywhere ? "" : "; no toe at " +
                                              std::to_string(jr.samples - jr.toeFound) +
                                              " times"));
    } else {
        const Scalar lo = bs.gate ? bs.gateEnd : 0.25 * jp.length;
        const bool middle = toeEverywhere && jr.toeMean >= lo && jr.toeMean <= 0.75 * jp.length;
        r.check(bs.gate ? "toe downstream of the gate, in the first three quarters"
                        : "toe inside the middle half of the flume",
                middle,
                "toe " + number(jr.toeMean) + " m in [" + number(lo) + ", " +
                    number(0.75 * jp.length) + "] m" +
                    (toeEverywhere ? "" : "; no toe at " +
                                              std::to_string(jr.samples - jr.toeFound) +
                                              " times"));
    }
    const bool drift = toeEverywhere && jr.toeFit.valid() &&
                       std::abs(jr.toeFit.slope) < 0.01 * jp.U1;
    r.check("toe drift below 1% of U1", drift,
            std::string("|") + number(jr.toeFit.valid() ? jr.toeFit.slope : nan) + "| m/s vs " +
                number(0.01 * jp.U1) + " m/s" + (jr.toeFit.valid() ? "" : " (fewer than 2 toes)"));
    r.check("outflow discharge within 2% of h1 U1", within(jr.qOut, q1, 0.02),
            compare(jr.qOut, q1, "m2/s"));
    const bool noneUnaccounted = !std::isfinite(unaccounted) || unaccounted == 0;
    const bool noneLost = belowBed == 0 && (!bLast || (backflow == 0 && noneUnaccounted));
    r.check("no particle lost (wall, inlet)", noneLost,
            "backflow " + number(backflow) + ", behind walls " + std::to_string(belowBed) +
                ", unaccounted " + number(unaccounted) +
                (bLast ? "" : " (no uniform/buffers: counters unknown)"));
    // ---- targets (issue 11), appended so that the lines above keep their order ----
    r.check("closest fluid particle to the bed above 0.25 dx",
            std::isfinite(wall.distance) && wall.distance > 0.25 * s.dx,
            number(wall.distance / s.dx, 3) + " dx vs 0.25 dx (the first row starts at 0.5 dx)");

    jumpValues(s, jr, st, values);
    values.set("minBedDistanceDx", wall.distance / s.dx);
    values.set("minBedDistanceTime", wall.time);
    values.set("h1VolumeDepth", vol1);
    values.set("h2VolumeDepth", vol2);
    values.set("h2VolumeError", 100 * (vol2 / jp.h2 - 1));
    values.set("h2PressureDepth", pressureDepth2);
    values.set("h2PressureError", 100 * (pressureDepth2 / jp.h2 - 1));
    values.set("tailgateVelocityOverU2", tailgateU / s.U2);
}


} // namespace wcsph::jumpSample
