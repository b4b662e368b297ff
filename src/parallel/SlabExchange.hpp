#pragma once
/// \file SlabExchange.hpp
/// \brief solvers::DomainExchange for slabs along x (Decomposition.hpp): migration of the
/// particles that cross a cut, halo copies of the neighbours' particles within the halo
/// width of the cuts, and their refresh, as messages between neighbouring processors only
/// (a slab is at least a halo wide, so a halo never reaches past the next processor).
///
/// A halo copy is the whole particle (position, velocity, density, pressure, mass, kind,
/// id, mirror node: 80 bytes); a refresh sends the state that changes (position, velocity,
/// density, pressure: 48 bytes) in the order of the first message, which both sides keep
/// through the sorts (permuted()).

#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "solvers/wcsph/DomainExchange.hpp"

#include <cstdint>
#include <vector>

namespace wcsph::parallel {

class SlabExchange final : public solvers::DomainExchange {
public:
    /// haloWidth: solvers::WcsphScheme::haloWidth(params); every slab must be at least that wide
    /// (Error otherwise, naming the slab).
    SlabExchange(Communicator& comm, Decomposition d, Scalar haloWidth);

    void beginStep(ParticleSet& ps) override;
    void permuted(const std::vector<std::uint32_t>& order) override;
    void refreshHalo(ParticleSet& ps) override;
    void dropHalo(ParticleSet& ps) override;
    const std::vector<std::uint8_t>& halo() const override { return halo_; }

    void maxAll(double* v, int n) override;
    void minAll(double* v, int n) override;
    void sumAll(double* v, int n) override;
    using solvers::DomainExchange::maxAll;
    using solvers::DomainExchange::minAll;

    /// Halo copies received at the last beginStep (the halo itself is dropped each step).
    std::size_t haloSize() const override { return lastHalo_; }
    /// beginStep calls (steps, plus the wall checks before writes).
    std::uint64_t steps() const { return steps_; }
    double bytesSent() const override { return bytes_; }
    double seconds() const override { return seconds_; }
    int processors() const override { return d_.processors; }
    int processor() const override { return rank_; }

    const Decomposition& decomposition() const { return d_; }
    /// Re-balancing: every 'interval' steps (0: never) the particle counts of the processors
    /// are compared; when the largest exceeds the mean by more than 'imbalance' (a fraction),
    /// the cuts move to equal counts again, within [minCut, maxCut] and a halo apart (the
    /// constraints of decomposePar), and the particles migrate to their new owners.
    void setRebalancing(int interval, Scalar imbalance, Scalar minCut, Scalar maxCut);
    /// Times the cuts were moved; the last imbalance measured (largest / mean - 1).
    int rebalances() const { return rebalances_; }
    Scalar lastImbalance() const { return lastImbalance_; }
    /// Particles that came in and went out by migration since the start.
    std::uint64_t migratedIn() const { return migratedIn_; }
    std::uint64_t migratedOut() const { return migratedOut_; }

private:
    void migrate(ParticleSet& ps);
    void rebalance(const ParticleSet& ps);
    void exchange(const std::vector<char>& toLeft, const std::vector<char>& toRight,
                  std::vector<char>& fromLeft, std::vector<char>& fromRight);

    Communicator& comm_;
    Decomposition d_;
    Scalar width_;
    int rank_;
    Scalar lo_, hi_;
    std::vector<std::uint8_t> halo_;
    std::vector<std::uint32_t> sendLeft_, sendRight_; ///< owned particles copied out
    std::vector<std::uint32_t> fromLeft_, fromRight_; ///< halo copies, in message order
    std::vector<std::uint32_t> inverse_;
    std::vector<std::uint8_t> halo2_;
    std::vector<char> outL_, outR_, inL_, inR_;
    double bytes_ = 0;
    double seconds_ = 0;
    std::uint64_t migratedIn_ = 0, migratedOut_ = 0;
    std::size_t lastHalo_ = 0;
    int rebalanceInterval_ = 0;
    Scalar imbalance_ = 0.05;
    Scalar minCut_ = -1e300, maxCut_ = 1e300;
    std::uint64_t beginCalls_ = 0;
    int rebalances_ = 0;
    Scalar lastImbalance_ = 0;
    std::uint64_t steps_ = 0;
};

} // namespace wcsph::parallel
