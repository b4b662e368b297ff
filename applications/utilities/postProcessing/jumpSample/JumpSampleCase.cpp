#include "JumpSampleCase.hpp"

#include "CaseReports.hpp"
#include "Plots.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"
#include "sampling/FlowMeasures.hpp"
#include "sampling/FreeSurface.hpp"
#include "sampling/Hydraulics.hpp"
#include "sampling/SurfaceStatistics.hpp"
#include "sampling/WallDistance.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
namespace wcsph::jumpSample {

namespace fs = std::filesystem;
using sampling::number;
using sampling::Report;

namespace {

/// The smallest exact distance of a fluid particle to a basin's walls within 'radius'
/// (negative: inside a solid), as the solver's wall check measures it.
sampling::WallDistance closestToSolids(const ParticleSet& ps, const generation::SolidGeometry& g,
                                       Scalar radius) {
    sampling::WallDistance out;
    out.distance = std::numeric_limits<Scalar>::infinity();
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const Scalar d = g.signedDistance(ps.position[i]);
        if (d < radius && d < out.distance) {
            out.distance = d;
            out.particle = i;
        }
    }
    return out;
}

} // namespace

namespace {

std::string fmt(Scalar v, int digits = 8) {
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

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

void writeSurface(PendingFiles& out, const fs::path& file, const sampling::DepthProfile& p,
                  Scalar t) {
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
        a.belowBed = sampling::countBehindWalls(ps, s.surface.floor);
        a.nonWall = countNonWall(ps);
        if (s.type == ReportType::jump) {
            a.qIn = sampling::sectionDischarge(ps, s.inflowSection, s.sectionWidth);
            const auto& up = s.jump.upstream;
            a.qUpstream = sampling::rangeDischarge(ps, up.from, up.to);
            a.qOut = sampling::sectionDischarge(ps, s.outflowSection, s.sectionWidth);
            a.upstream = sampling::reachSection(ps, up.from, up.to);
            a.downstream =
                sampling::reachSection(ps, s.jump.downstream.from, s.jump.downstream.to);
            if (s.basin.gate) {
                a.contracted = sampling::reachSection(ps, s.basin.gateEnd + s.basin.opening,
                                                      s.basin.gateEnd + 3 * s.basin.opening);
            }
            // The solver's wall-check radius: its kernel support 3 h = 4 dx.
            a.wall = s.solids ? closestToSolids(ps, *s.solids, 4 * s.dx)
                              : sampling::closestFluidToWall(ps, 4 * s.dx);
            if (std::binary_search(window.begin(), window.end(), i)) {
                a.surfaceU = sampling::surfaceVelocitySums(ps, a.profile, s.jump.surfaceLayer,
                                                           s.surface.floor);
                a.pressureDeviation = sampling::pressureDeviationSums(
                    ps, a.profile, s.rho0, s.g, s.rho0 * s.g * s.jump.h1, s.surface.floor);
            }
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
    sampling::ReportValues& kv = result.values;
    kv.set("caseName", caseName);
    kv.set("report", std::string(reportName(s.type)));
    if (s.type == ReportType::jump) {
        JumpFiles files;
        jumpReport(s, samples, window, o.caseDir, r, kv, files);
        writeSeries(out, result.outputDir / "toe.dat",
                    std::string("# Jump toe (") +
                        (files.undular ? "first crest" : "first rise to h1 + (h2 - h1)/2") +
                        "), nan where none\n# Time  x_toe [m]\n",
                    values, files.toe);
        out.add(result.outputDir / "meanSurface.dat", files.meanSurface);
        out.add(result.outputDir / "rollerProfile.dat", files.rollerProfile);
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
    kv.set("targetsPassed", static_cast<Scalar>(r.checks() - r.failures()));
    kv.set("targetsTotal", static_cast<Scalar>(r.checks()));
    out.add(result.outputDir / "report.dat", r.text());
    out.add(result.outputDir / "reportValues.dat", kv.text());
    out.writeAll();

    if (plots) {
        PlotRequest pr;
        pr.dir = result.outputDir;
        pr.title = caseName;
        // A basin's structures in the field pictures, clipped to the top of the picture by
        // gnuplot itself; the bed polyline (not level) as an outline down below it.
        pr.solids = s.surface.floor.solids;
        if (!s.surface.floor.bed.empty()) {
            std::vector<Vector2> bed = s.surface.floor.bed;
            Scalar low = bed.front().y();
            for (const Vector2& p : bed) {
                low = std::min(low, p.y());
            }
            const Scalar x0 = std::min(bed.front().x(), 0.0) - 1, x1 = std::max(bed.back().x(), s.length) + 1;
            bed.insert(bed.begin(), Vector2(x0, bed.front().y()));
            bed.push_back(Vector2(x1, bed.back().y()));
            bed.push_back(Vector2(x1, low - 1));
            bed.push_back(Vector2(x0, low - 1));
            pr.solids.push_back(bed);
        }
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

void printWritten(const RunResult& result, std::ostream& log) {
    log << "Wrote " << (result.outputDir / "report.dat").string();
    for (const auto& png : result.pngs) {
        log << "\n      " << png.string();
    }
}

} // namespace wcsph::jumpSample
