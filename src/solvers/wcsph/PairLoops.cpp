#include "solvers/wcsph/PairLoops.hpp"

#include "boundaries/walls/GhostWalls.hpp"
#include "core/Error.hpp"
#include "solvers/wcsph/ParticleShifting.hpp"
#include "solvers/wcsph/SummationDensity.hpp"
#include "solvers/wcsph/SymmetricForces.hpp"
#include "sph/neighbours/NeighbourLoop.hpp"

#include <cstdlib>
#include <omp.h>
#include <string_view>

namespace wcsph::solvers {

namespace {

sph::FluidPairParams<double> fluidPairParams(const SchemeParams& p, Scalar support2) {
    sph::FluidPairParams<double> c;
    c.s2 = support2;
    c.eta2 = 0.01 * p.h * p.h;
    c.viscCoeff = p.alpha * p.h * p.eos.c0 * p.eos.rho0;
    c.diffCoeff = p.diffusion == sph::DensityDiffusion::none ? 0.0 : 2.0 * p.delta * p.h * p.eos.c0;
    if (p.diffusion == sph::DensityDiffusion::fourtakas) {
        const Scalar hydroCoeff = p.eos.rho0 / (p.eos.c0 * p.eos.c0);
        c.hgx = hydroCoeff * p.g.x();
        c.hgy = hydroCoeff * p.g.y();
    }
    c.gx = p.g.x();
    c.gy = p.g.y();
    c.h = p.h;
    return c;
}

/// The float force loop in two passes (pack the neighbours, then the pairs) when
/// WCSPH_FLOAT_LOOP=packed: faster on StepBench's full channel (1.12 to 1.17 times), slower on
/// the fullJump tutorial at 2 threads (doc/performance.md), so the one-pass masked loop is the
/// default. A switch for benchmarks and comparisons (bench/README.md), read once per solver.
/// It is a form of the gather loop: with pairLoop symmetric (the default) it is not used.
bool compactedFloatLoops() {
    const char* env = std::getenv("WCSPH_FLOAT_LOOP");
    return env && std::string_view(env) == "packed";
}

template <class Kernel, bool single> class KernelPairLoops final : public PairLoops {
public:
    explicit KernelPairLoops(const SchemeParams& p)
        : K_(p.h), fc_(fluidPairParams(p, K_.support2())), wp_{p.eos, p.g, p.slip, 0.1, p.wallSeparation, 0.5625 * p.dx * p.dx},
          shifting_(p.shifting), h_(p.h), c0_(p.eos.c0), dx_(p.dx),
          compacted_(compactedFloatLoops()), invLattice_(1.0 / latticeKernelSum(K_, p.dx)),
          symmetric_(single && p.symmetricPairs && WCSPH_SYMMETRIC_PAIRS && sph::simdWidth() == 4) {}

    ForceMax forces(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                    sph::ParticleRates& rates) const override {
        requireFloatCopies(a);
#if WCSPH_SYMMETRIC_PAIRS
        if (symmetric_) {
            return symmetricForces(a, cells, kind, rates);
        }
#endif
        const FluidForces<Kernel, single> body{a,   cells, kind, K_, fc_, rates.acceleration.data(),
                                               rates.densityRate.data(), compacted_};
        return force_(body, static_cast<std::ptrdiff_t>(a.size()));
    }

#if WCSPH_SYMMETRIC_PAIRS
    /// SymmetricForces.hpp: the j sums zeroed, the chunks of one colour, then of the other
    /// (a barrier between: chunks of different colours write the same sums), then the rates.
    /// Each thread takes one contiguous run of a colour's chunks, cut at equal particle
    /// counts: neighbouring chunks of one colour write sums a few particles apart, and taken
    /// by two threads at once they would share cache lines (a dynamic schedule ran the
    /// fullJump tutorial 1.2 times slower at 2 threads than the gather form). Which thread
    /// runs a chunk does not change the result.
    ForceMax symmetricForces(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                             sph::ParticleRates& rates) const {
        const auto n = static_cast<std::ptrdiff_t>(a.size());
        symmetricSums_.resize(a.size());
        const SymmetricForces<Kernel> body{a,   cells, kind, K_, fc_, rates.acceleration.data(),
                                           rates.densityRate.data(), symmetricSums_};
        body.preparePadding();
        const int chunks = body.chunks();
        // The particles before each chunk of its colour (chunk k is the (k / 2)-th of colour k % 2).
        chunkBefore_.assign(static_cast<std::size_t>(chunks), 0);
        std::uint64_t colourTotal[2] = {0, 0};
        for (int k = 0; k < chunks; ++k) {
            chunkBefore_[static_cast<std::size_t>(k)] = colourTotal[k % 2];
            colourTotal[k % 2] += body.chunkParticles(k);
        }
        constexpr std::ptrdiff_t block = 1024;
        ForceMax total;
#pragma omp parallel if (n > 4 * block)
        {
            ForceMax local;
#pragma omp for schedule(static)
            for (std::ptrdiff_t b = 0; b < n; b += block) {
                body.prepare(b, std::min(n, b + block));
            }
            const auto threads = static_cast<std::uint64_t>(omp_get_num_threads());
            const auto t = static_cast<std::uint64_t>(omp_get_thread_num());
            for (int colour = 0; colour < 2; ++colour) {
                // The chunks of this colour whose first particle lies in thread t's share.
                const std::uint64_t all = colourTotal[colour];
                for (int k = colour; k < chunks; k += 2) {
                    const std::uint64_t at = chunkBefore_[static_cast<std::size_t>(k)];
                    if (at * threads >= t * all && (at * threads < (t + 1) * all ||
                                                    (t + 1 == threads))) {
                        body.runChunk(k, local);
                    }
                }
#pragma omp barrier
            }
#pragma omp for schedule(static)
            for (std::ptrdiff_t b = 0; b < n; b += block) {
                body.finish(b, std::min(n, b + block), local);
            }
#pragma omp critical(wcsphSymmetricForces)
            total.merge(local);
        }
        return total;
    }
#endif

    void walls(ParticleSet& ps, const PairArrays& a, const CellList& cells,
               const std::vector<std::uint32_t>& walls, std::uint8_t* dry) const override {
        requireFloatCopies(a);
        const boundaries::GhostWallUpdate<Kernel, single> body{ps,      a,           cells, K_,
                                                               wp_,     walls.data(), dry};
        wall_(body, static_cast<std::ptrdiff_t>(walls.size()));
    }

    void shifts(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                Scalar maxSpeed, std::vector<Vector2>& shift,
                std::vector<Scalar>& divergence) const override {
        requireFloatCopies(a);
        const auto n = static_cast<std::ptrdiff_t>(a.size());
        shift.resize(a.size());
        shiftSums_.resize(a.size());
        // With a wall band, pass 2 reads the sums of the band and of the particles within
        // the surface band of it only: the rest of the water is skipped (1 % margin on the
        // triangle inequality), as long as that reach lies within the support.
        const Scalar reachDistance = (shifting_.wallBand + shifting_.surfaceBand) * dx_ * 1.01;
        const Scalar sumBand2 = shifting_.wallBand > 0 && reachDistance * reachDistance <= K_.support2()
                                    ? reachDistance * reachDistance
                                    : 0.0;
        const bool wallBand = shifting_.wallBand > 0;
        const Scalar wallBand2 = shifting_.wallBand * dx_ * shifting_.wallBand * dx_;
        const Scalar band = shifting_.surfaceBand * dx_;
        if (wallBand) {
            walls_.build(a, a.size(), [&](std::size_t i) { return kind[i] == ParticleKind::wall; });
            wallDistance2_.resize(a.size());
            wallDistanceLoop_(WallDistances{a, cells, kind, walls_, wallDistance2_.data()}, n);
            bandBefore_.resize(a.size() + 1);
            bandBefore_[0] = 0;
            for (std::size_t i = 0; i < a.size(); ++i) {
                bandBefore_[i + 1] = bandBefore_[i] + (wallDistance2_[i] < wallBand2 ? 1u : 0u);
            }
        }
        const BandReach reach{a,         cells,    kind, wallDistance2_.data(), bandBefore_.data(),
                              wallBand2, sumBand2, band * band};
        const ParticleShifting<Kernel, single> sums{a,
                                            cells,
                                            kind,
                                            K_,
                                            shifting_.antiClumping,
                                            1.0 / K_.W(dx_ * dx_),
                                            shiftSums_.data(),
                                            sumBand2 > 0 ? &reach : nullptr};
        shiftSumLoop_(sums, n);
        const Scalar Ma = maxSpeed / c0_;
        const SurfaceBandShift body{a,
                                    cells,
                                    kind,
                                    shiftSums_.data(),
                                    shifting_,
                                    shifting_.coefficient * Ma * 4 * h_ * h_,
                                    shifting_.maxShift * dx_,
                                    band * band,
                                    shift.data(),
                                    wallBand2,
                                    wallDistance2_.data()};
        shiftBand_(body, n);
        if (!shifting_.correctDensity) {
            divergence.clear();
            return;
        }
        // The shift as two padded arrays for the vector loads of the divergence pass (and in
        // float for the float lanes).
        shiftX_.assign(a.size() + PairArrays::padding, 0.0);
        shiftY_.assign(a.size() + PairArrays::padding, 0.0);
        if constexpr (single) {
            shiftXf_.assign(a.size() + PairArrays::padding, 0.0f);
            shiftYf_.assign(a.size() + PairArrays::padding, 0.0f);
        }
        for (std::size_t i = 0; i < a.size(); ++i) {
            shiftX_[i] = shift[i].x();
            shiftY_[i] = shift[i].y();
            if constexpr (single) {
                shiftXf_[i] = static_cast<float>(shiftX_[i]);
                shiftYf_[i] = static_cast<float>(shiftY_[i]);
            }
        }
        shifted_.build(a, a.size(), [&](std::size_t i) { return shiftX_[i] != 0 || shiftY_[i] != 0; });
        if constexpr (single) {
            const std::size_t m = shifted_.index.size();
            shiftedDx_.assign(m + CompactSubset::padding, 0.0f);
            shiftedDy_.assign(m + CompactSubset::padding, 0.0f);
            shiftedV_.assign(m + CompactSubset::padding, 0.0f);
            for (std::size_t k = 0; k < m; ++k) {
                const std::uint32_t j = shifted_.index[k];
                shiftedDx_[k] = shiftXf_[j];
                shiftedDy_[k] = shiftYf_[j];
                shiftedV_[k] = a.fvol[j];
            }
        }
        divergence.resize(a.size());
        const ShiftDivergence<Kernel, single> div{a,
                                          cells,
                                          kind,
                                          K_,
                                          shiftX_.data(),
                                          shiftY_.data(),
                                          shifting_.maxVolumeChange,
                                          divergence.data(),
                                          shifted_,
                                          shiftXf_.data(),
                                          shiftYf_.data(),
                                          shiftedDx_.data(),
                                          shiftedDy_.data(),
                                          shiftedV_.data()};
        shiftDiv_(div, n);
    }

    void wallForces(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                    const std::vector<std::uint32_t>& walls, const std::vector<int>& patchOfWall,
                    std::vector<PatchForce>& out) const override {
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const Scalar s2 = K_.support2();
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const int patch = patchOfWall[w];
            if (patch < 0) {
                continue;
            }
            const std::uint32_t k = walls[w];
            const Vector2 xk(a.x[k], a.y[k]);
            const Vector2 uk(a.ux[k], a.uy[k]);
            Vector2 fp = Vector2::Zero(), fv = Vector2::Zero();
            sph::forEachCandidate<double, false>(
                cells, xk, xk.x(), xk.y(), pos, s2,
                [&](std::uint32_t j, double, double, double, kernels::simd::AllLanes) {
                    if (kind[j] != ParticleKind::fluid) {
                        return;
                    }
                    // r_j - r_k: grad_j W_jk = rJK F; the force on fluid j from ghost k is
                    // -V_j V_k (p_j + p_k) grad_j W + V_j V_k visc pi_jk grad_j W.
                    const Vector2 r(a.x[j] - xk.x(), a.y[j] - xk.y());
                    const Scalar r2 = r.squaredNorm();
                    if (!(r2 < s2)) {
                        return;
                    }
                    const Scalar VV = a.vol[j] * a.vol[k] * K_.F(r2);
                    const Vector2 u(a.ux[j] - uk.x(), a.uy[j] - uk.y());
                    const Scalar pi = u.dot(r) / (r2 + fc_.eta2);
                    // With separation the fluid's negative pressure is not on its wall
                    // pairs (removeWallTension): the reaction leaves it out too.
                    const Scalar pj = wp_.separation ? std::max<Scalar>(0, a.p[j]) : a.p[j];
                    fp += (pj + a.p[k]) * VV * r;               // minus the force on j
                    fv -= fc_.viscCoeff * pi * VV * r;
                });
            out[static_cast<std::size_t>(patch)].pressure += fp;
            out[static_cast<std::size_t>(patch)].viscous += fv;
        }
    }

    // Few particles have a negative pressure (a corner the flow turns round, a splash), so
    // a scalar pass over those after the force loop costs less than a mask in it. Each
    // particle's sum is its own: the result does not depend on the schedule.
    void removeWallTension(const PairArrays& a, const CellList& cells, const ParticleKind* own,
                           const ParticleKind* kind, sph::ParticleRates& rates) const override {
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const Scalar s2 = K_.support2();
        const auto n = static_cast<std::ptrdiff_t>(a.size());
#pragma omp parallel for schedule(dynamic, 256)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (own[i] != ParticleKind::fluid || !(a.p[i] < 0)) {
                continue;
            }
            const Vector2 xi(a.x[i], a.y[i]);
            Vector2 g = Vector2::Zero();   // SUM_wall grad_i W_ij V_j
            Vector2 all = Vector2::Zero(); // SUM_j grad_i W_ij V_j over every neighbour
            sph::forEachCandidate<double, true>(
                cells, xi, xi.x(), xi.y(), pos, s2,
                [&](std::uint32_t j, double, double, double, kernels::simd::AllLanes) {
                    const Vector2 r(xi.x() - a.x[j], xi.y() - a.y[j]);
                    const Scalar r2 = r.squaredNorm();
                    if (!(r2 < s2) || !(r2 > 0)) {
                        return;
                    }
                    const Vector2 gw = K_.F(r2) * a.vol[j] * r;
                    all += gw;
                    if (kind[j] == ParticleKind::wall) {
                        g += gw;
                    }
                });
            // Only where air is within the support (the first moment of the neighbours
            // h |SUM grad W V| above that of the third row under a flat surface): water
            // under tension inside a full support (an acoustic transient in a submerged
            // wake) has no air to separate into, and the wall holds it as the paper's does.
            if (h_ * all.norm() > edgeSeparation_) {
                rates.acceleration[static_cast<std::size_t>(i)] += (a.p[i] / a.rho[i]) * g;
            }
        }
    }

    void summationDensity(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                          std::vector<Scalar>& rhoSum, std::vector<Scalar>& edge) const override {
        rhoSum.resize(a.size());
        edge.resize(a.size());
        const SummationDensity<Kernel> body{a,           cells,           kind,          K_,
                                            invLattice_, h_ * dx_ * dx_, rhoSum.data(), edge.data()};
        summation_(body, static_cast<std::ptrdiff_t>(a.size()));
    }

    Scalar support() const override { return K_.support(); }
    Scalar support2() const override { return K_.support2(); }

private:
    /// The float loops read PairArrays' float copies: packed only with PairArrays::single.
    static void requireFloatCopies(const PairArrays& a) {
        if (single && !a.single && a.size() > 0) {
            throw Error("pair loops: pairPrecision single needs the float copies (PairArrays "
                        "packed with single = true)");
        }
    }

    Kernel K_;
    sph::FluidPairParams<double> fc_;
    boundaries::WallParams wp_;
    Scalar edgeSeparation_ = 0.03;
    sph::NeighbourLoop<FluidForces<Kernel, single>> force_;
    sph::NeighbourLoop<boundaries::GhostWallUpdate<Kernel, single>> wall_;
    sph::ShiftingParams shifting_;
    Scalar h_, c0_, dx_;
    bool compacted_; ///< the float force loop packs the neighbours first (CompactedCandidates.hpp)
    sph::NeighbourLoop<WallDistances> wallDistanceLoop_;
    sph::NeighbourLoop<ParticleShifting<Kernel, single>> shiftSumLoop_;
    sph::NeighbourLoop<SurfaceBandShift> shiftBand_;
    sph::NeighbourLoop<ShiftDivergence<Kernel, single>> shiftDiv_;
    sph::NeighbourLoop<SummationDensity<Kernel>> summation_;
    Scalar invLattice_; ///< 1 / latticeKernelSum
    bool symmetric_; ///< the force loop in symmetric form (SymmetricForces.hpp)
#if WCSPH_SYMMETRIC_PAIRS
    mutable SymmetricSums symmetricSums_;
    mutable std::vector<std::uint64_t> chunkBefore_; ///< particles before a chunk, per colour
#endif
    /// Scratch of the shifting passes (per particle, reused between steps).
    mutable std::vector<sph::ShiftingSums<Scalar>> shiftSums_;
    mutable std::vector<double> shiftX_, shiftY_;
    mutable std::vector<float> shiftXf_, shiftYf_; ///< the shift in float (single)
    mutable std::vector<float> shiftedDx_, shiftedDy_, shiftedV_; ///< of the shifted ones
    mutable CompactSubset walls_, shifted_;  ///< the wall and the shifted particles
    mutable std::vector<std::uint32_t> bandBefore_; ///< band particles before each index
    mutable std::vector<double> wallDistance2_; ///< nearestWall2 of the fluid particles
};

template <class Kernel> std::unique_ptr<PairLoops> makeLoops(const SchemeParams& params) {
    if (params.singlePairs) {
        return std::make_unique<KernelPairLoops<Kernel, true>>(params);
    }
    return std::make_unique<KernelPairLoops<Kernel, false>>(params);
}

} // namespace

std::unique_ptr<PairLoops> makePairLoops(const SchemeParams& params) {
    switch (params.kernel) {
    case kernels::KernelType::wendlandC2:
        return makeLoops<kernels::WendlandC2>(params);
    case kernels::KernelType::renormalisedGaussian:
        break;
    }
    return makeLoops<kernels::RenormalisedGaussian>(params);
}

} // namespace wcsph::solvers
