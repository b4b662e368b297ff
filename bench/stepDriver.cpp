/// \file stepDriver.cpp
/// \brief A small driver around WcsphScheme for what a benchmark loop cannot show: peak memory
/// (run it under /usr/bin/time -v), bitwise determinism across thread counts (the final-state
/// hash), and the effect of an optimisation or of the precision on a physical result.
///
///   stepDriver channel N STEPS [THREADS]  still-water channel of StillChannel.hpp, N fluid
///                                          particles; prints throughput, peak RSS, state hash
///   stepDriver tank DX TIME [THREADS [single|double [PAIRS]]]
///                                          closed hydrostatic tank (L = 0.4 m, H = 0.2 m),
///                                          run to TIME s; prints rms |u|/sqrt(gH), the bed
///                                          pressure / rho0 g H, the mass-weighted mean
///                                          rho - rho0 (also every TIME/10 s) and the state
///                                          hash; 'single' runs with fieldPrecision single
///                                          (U, rho, p stored as float). Every TIME/10 s it
///                                          also prints the share of fluid particles whose
///                                          rho did not change in that step.
///                                          PAIRS: single (the default) or double, the
///                                          arithmetic of the pair loops (pairPrecision)
/// Not one of the *Bench programs: run.sh and compare.sh do not run it.

#include "StillChannel.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace wcsph;

/// FNV-1a over the raw bytes of the fields that the step writes.
std::uint64_t stateHash(const ParticleSet& ps) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, std::size_t bytes) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < bytes; ++k) {
            h = (h ^ b[k]) * 1099511628211ull;
        }
    };
    mix(ps.position.data(), ps.size() * sizeof(Vector2));
    mix(ps.velocity.data(), ps.size() * sizeof(Vector2));
    mix(ps.rho.data(), ps.size() * sizeof(Scalar));
    mix(ps.p.data(), ps.size() * sizeof(Scalar));
    mix(ps.id.data(), ps.size() * sizeof(Label));
    return h;
}

double peakRssMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // kB on Linux
}

int usage() {
    std::cerr << "usage: stepDriver channel N STEPS [THREADS]\n"
                 "       stepDriver tank DX TIME [THREADS [single|double [PAIRS: single|double]]]\n";
    return 2;
}

int runChannel(std::int64_t n, int steps) {
    bench::StillChannel c = bench::makeStillChannel(n);
    boundaries::OpenBoundaries open(c.openParams);
    solvers::WcsphScheme scheme(c.params, c.set, &open);
    double time = 0;
    auto step = [&] {
        const double dt = scheme.stableDeltaT(time);
        scheme.step(dt);
        time += dt;
    };
    step(); // sort the generator order, grow the scratch
    const std::uint64_t i0 = scheme.interactions();
    const std::uint64_t s0 = scheme.particleSteps();
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) {
        step();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double ps = static_cast<double>(scheme.particleSteps() - s0);
    const double in = static_cast<double>(scheme.interactions() - i0);
    std::printf("particles %zu (fluid %.0f), steps %d, threads %d\n", c.set.size(), ps / steps,
                steps, omp_get_max_threads());
    std::printf("wall %.3f s, %.4g particle-steps/s, %.4g interactions/s, %.1f ns/particle-step\n",
                wall, ps / wall, in / wall, 1e9 * wall / ps);
    const solvers::SchemeTimers& t = scheme.timers();
    std::printf("timers: neighbours %.3f forces %.3f boundaries %.3f integration %.3f s\n",
                t.neighbours, t.forces, t.boundaries, t.integration);
    std::printf("peak RSS %.1f MiB = %.0f bytes per particle (set %zu B, scratch %zu B)\n",
                peakRssMiB(), peakRssMiB() * 1048576.0 / static_cast<double>(c.set.size()),
                c.set.bytes(), scheme.scratchBytes());
    std::printf("state hash %016llx\n", static_cast<unsigned long long>(stateHash(c.set)));
    return 0;
}

/// rms |u| / sqrt(gH), bed pressure / (rho0 g H), surface y + dx/2 - H, mass-weighted mean
/// rho - rho0 [kg/m3] of the fluid.
struct TankFigures {
    double rms = 0, bed = 0, surface = 0, drho = 0;
    std::size_t n = 0;
};

TankFigures tankFigures(const ParticleSet& ps, double dx, double depth) {
    double sum2 = 0, pBed = 0, yTop = 0, mRho = 0, m = 0;
    std::size_t n = 0, nBed = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        sum2 += ps.velocity[i].squaredNorm();
        ++n;
        yTop = std::max(yTop, ps.position[i].y());
        mRho += ps.mass[i] * (ps.rho[i] - 1000);
        m += ps.mass[i];
        if (ps.position[i].y() < dx) {
            pBed += ps.p[i] + 1000 * 9.81 * ps.position[i].y();
            ++nBed;
        }
    }
    TankFigures f;
    f.rms = std::sqrt(sum2 / n) / std::sqrt(9.81 * depth);
    f.bed = pBed / nBed / (1000 * 9.81 * depth);
    f.surface = yTop + 0.5 * dx - depth;
    f.drho = mRho / m;
    f.n = n;
    return f;
}

int runTank(double dx, double endTime, bool single, bool singlePairs) {
    generation::TankSpec t;
    t.dx = dx;
    t.length = 0.4;
    t.depth = 0.2;
    t.fluid.c0 = 10 * std::sqrt(9.81 * t.depth);
    ParticleSet ps = generation::generateTank(t);
    const generation::Box box = generation::tankDomain(t);
    solvers::SchemeParams p;
    p.dx = dx;
    p.h = 4.0 / 3.0 * dx;
    p.eos.c0 = t.fluid.c0;
    p.lo = box.min;
    p.hi = box.max;
    p.minDeltaT = 1e-6 * p.cfl * p.h / p.eos.c0;
    p.singleFields = single;
    p.singlePairs = singlePairs;
    solvers::WcsphScheme scheme(p, ps);
    double time = 0;
    long steps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    double nextReport = 0;
    std::vector<Scalar> rhoBefore;
    while (time < endTime) {
        const bool report = time >= nextReport;
        const double dt = scheme.stableDeltaT(time);
        if (report) {
            rhoBefore = ps.rho; // after the sort of stableDeltaT: step() keeps the order
        }
        scheme.step(dt);
        if (report) {
            // Fluid particles whose density did not change at all in this step: with float
            // storage a change below half an ulp (3e-5 kg/m3 near 1000) is rounded away.
            std::size_t same = 0, nf = 0;
            for (std::size_t i = 0; i < ps.size(); ++i) {
                if (ps.kind[i] == ParticleKind::fluid) {
                    same += ps.rho[i] == rhoBefore[i];
                    ++nf;
                }
            }
            const TankFigures f = tankFigures(ps, dx, t.depth);
            std::printf("t %.4f  rms|u|/sqrt(gH) %.6e  bed p/(rho0 g H) %.8f  "
                        "mean(rho-rho0) %.6e kg/m3  rho unchanged in the step %.1f %%\n",
                        time + dt, f.rms, f.bed, f.drho, 100.0 * same / nf);
            nextReport += 0.1 * endTime;
        }
        time += dt;
        ++steps;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const TankFigures f = tankFigures(ps, dx, t.depth);
    std::printf("tank dx %g, t %.4f s, %ld steps, %zu fluid, fields %s, pairs %s, wall %.2f s\n",
                dx, time, steps, f.n, single ? "single" : "double",
                singlePairs ? "single" : "double", wall);
    std::printf("rms|u|/sqrt(gH) %.6e  bed p/(rho0 g H) %.8f  top+dx/2-H %.6e m  "
                "mean(rho-rho0) %.6e kg/m3\n",
                f.rms, f.bed, f.surface, f.drho);
    std::printf("state hash %016llx\n", static_cast<unsigned long long>(stateHash(ps)));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        return usage();
    }
    if (argc > 4) {
        omp_set_num_threads(std::atoi(argv[4]));
    }
    try {
        if (std::strcmp(argv[1], "channel") == 0) {
            return runChannel(std::atoll(argv[2]), std::atoi(argv[3]));
        }
        if (std::strcmp(argv[1], "tank") == 0) {
            const bool single = argc > 5 && std::strcmp(argv[5], "single") == 0;
            if (argc > 5 && !single && std::strcmp(argv[5], "double") != 0) {
                return usage();
            }
            const bool pairsDouble = argc > 6 && std::strcmp(argv[6], "double") == 0;
            if (argc > 6 && !pairsDouble && std::strcmp(argv[6], "single") != 0) {
                return usage();
            }
            return runTank(std::atof(argv[2]), std::atof(argv[3]), single, !pairsDouble);
        }
    } catch (const std::exception& e) {
        std::cerr << "stepDriver: " << e.what() << "\n";
        return 1;
    }
    return usage();
}
