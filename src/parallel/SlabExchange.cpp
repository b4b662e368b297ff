#include "parallel/SlabExchange.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <sstream>

namespace wcsph::parallel {

namespace {

/// The bytes of one particle in a message: every field (the halo and migration) or the
/// state that a step changes (the refresh).
constexpr std::size_t wholeBytes = 10 * sizeof(double);
constexpr std::size_t stateBytes = 6 * sizeof(double);

void putDouble(char*& at, double v) {
    std::memcpy(at, &v, sizeof v);
    at += sizeof v;
}
double getDouble(const char*& at) {
    double v;
    std::memcpy(&v, at, sizeof v);
    at += sizeof v;
    return v;
}

void packWhole(const ParticleSet& ps, const std::vector<std::uint32_t>& which,
               std::vector<char>& out) {
    out.resize(which.size() * wholeBytes);
    char* at = out.data();
    for (const std::uint32_t i : which) {
        putDouble(at, ps.position[i].x());
        putDouble(at, ps.position[i].y());
        putDouble(at, ps.velocity[i].x());
        putDouble(at, ps.velocity[i].y());
        putDouble(at, ps.rho[i]);
        putDouble(at, ps.p[i]);
        putDouble(at, ps.mass[i]);
        putDouble(at, ps.mirror[i].x());
        putDouble(at, ps.mirror[i].y());
        const std::int64_t tag = static_cast<std::int64_t>(ps.id[i]) * 8 +
                                 static_cast<std::int64_t>(ps.kind[i]);
        std::memcpy(at, &tag, sizeof tag);
        at += sizeof tag;
    }
}

/// Appends the particles of a whole-particle message; returns how many.
std::size_t unpackWhole(const std::vector<char>& in, ParticleSet& ps) {
    if (in.size() % wholeBytes != 0) {
        std::ostringstream m;
        m << "parallel exchange: a particle message of " << in.size()
          << " bytes is not a whole number of particles";
        throw Error(m.str());
    }
    const std::size_t n = in.size() / wholeBytes;
    const char* at = in.data();
    for (std::size_t k = 0; k < n; ++k) {
        const double x = getDouble(at), y = getDouble(at);
        const double ux = getDouble(at), uy = getDouble(at);
        const double rho = getDouble(at), p = getDouble(at), m = getDouble(at);
        const double mx = getDouble(at), my = getDouble(at);
        std::int64_t tag;
        std::memcpy(&tag, at, sizeof tag);
        at += sizeof tag;
        ps.add(Vector2(x, y), Vector2(ux, uy), rho, p, m, static_cast<ParticleKind>(tag & 7),
               static_cast<Label>(tag >> 3), Vector2(mx, my));
    }
    return n;
}

void packState(const ParticleSet& ps, const std::vector<std::uint32_t>& which,
               std::vector<char>& out) {
    out.resize(which.size() * stateBytes);
    char* at = out.data();
    for (const std::uint32_t i : which) {
        putDouble(at, ps.position[i].x());
        putDouble(at, ps.position[i].y());
        putDouble(at, ps.velocity[i].x());
        putDouble(at, ps.velocity[i].y());
        putDouble(at, ps.rho[i]);
        putDouble(at, ps.p[i]);
    }
}

void unpackState(const std::vector<char>& in, const std::vector<std::uint32_t>& slots,
                 ParticleSet& ps, const char* side) {
    if (in.size() != slots.size() * stateBytes) {
        std::ostringstream m;
        m << "parallel exchange: the halo refresh from the " << side << " holds "
          << in.size() / stateBytes << " particles for " << slots.size() << " halo copies";
        throw Error(m.str());
    }
    const char* at = in.data();
    for (const std::uint32_t i : slots) {
        const double x = getDouble(at), y = getDouble(at);
        const double ux = getDouble(at), uy = getDouble(at);
        ps.position[i] = Vector2(x, y);
        ps.velocity[i] = Vector2(ux, uy);
        ps.rho[i] = getDouble(at);
        ps.p[i] = getDouble(at);
    }
}

/// A timer over a scope, added to 'total'.
struct Clock {
    double& total;
    double start = omp_get_wtime();
    ~Clock() { total += omp_get_wtime() - start; }
};

} // namespace

SlabExchange::SlabExchange(Communicator& comm, Decomposition d, Scalar haloWidth)
    : comm_(comm), d_(std::move(d)), width_(haloWidth), rank_(comm.rank()) {
    if (comm.size() != d_.processors) {
        std::ostringstream m;
        m << "the decomposition has " << d_.processors << " subdomains, the run "
          << comm.size() << " processes (mpirun -np " << d_.processors << ")";
        throw Error(m.str());
    }
    lo_ = d_.lo(rank_);
    hi_ = d_.hi(rank_);
    for (int r = 1; r + 1 < d_.processors; ++r) {
        const Scalar w = d_.hi(r) - d_.lo(r);
        if (w < width_) {
            std::ostringstream m;
            m << "processor" << r << "'s slab is " << w << " m wide, less than the halo width "
              << width_ << " m (five cells of the support plus the skin): decompose with fewer "
              << "subdomains";
            throw Error(m.str());
        }
    }
}

void SlabExchange::exchange(const std::vector<char>& toLeft, const std::vector<char>& toRight,
                            std::vector<char>& fromLeft, std::vector<char>& fromRight) {
    comm_.exchange(toLeft, toRight, fromLeft, fromRight);
    bytes_ += static_cast<double>((rank_ > 0 ? toLeft.size() : 0) +
                                  (rank_ + 1 < d_.processors ? toRight.size() : 0));
}

void SlabExchange::beginStep(ParticleSet& ps) {
    const Clock clock{seconds_};
    if (!halo_.empty()) {
        throw Error("SlabExchange::beginStep: the halo of the last step is still there");
    }
    if (rebalanceInterval_ > 0 && beginCalls_ % static_cast<std::uint64_t>(rebalanceInterval_) == 0 &&
        beginCalls_ > 0) {
        rebalance(ps);
    }
    ++beginCalls_;
    migrate(ps);
    // The halo: copies of the owned particles within the halo width of each cut.
    sendLeft_.clear();
    sendRight_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Scalar x = ps.position[i].x();
        if (rank_ > 0 && x < lo_ + width_) {
            sendLeft_.push_back(static_cast<std::uint32_t>(i));
        }
        if (rank_ + 1 < d_.processors && x >= hi_ - width_) {
            sendRight_.push_back(static_cast<std::uint32_t>(i));
        }
    }
    packWhole(ps, sendLeft_, outL_);
    packWhole(ps, sendRight_, outR_);
    exchange(outL_, outR_, inL_, inR_);
    const std::size_t owned = ps.size();
    const std::size_t nl = unpackWhole(inL_, ps);
    const std::size_t nr = unpackWhole(inR_, ps);
    fromLeft_.resize(nl);
    fromRight_.resize(nr);
    for (std::size_t k = 0; k < nl; ++k) {
        fromLeft_[k] = static_cast<std::uint32_t>(owned + k);
    }
    for (std::size_t k = 0; k < nr; ++k) {
        fromRight_[k] = static_cast<std::uint32_t>(owned + nl + k);
    }
    lastHalo_ = nl + nr;
    ++steps_;
    halo_.assign(ps.size(), 0);
    std::fill(halo_.begin() + static_cast<std::ptrdiff_t>(owned), halo_.end(), 1);
}

void SlabExchange::migrate(ParticleSet& ps) {
    // Every particle outside the slab goes to the neighbour on its side; one that lands
    // outside that neighbour's slab too (after a re-balancing, or a restart from other
    // cuts) is passed on in the next round, until no processor holds a foreign particle.
    // A step moves a particle less than the cell skin, so one round is the rule. NaN
    // positions stay where they are, for the state checks to name them.
    std::vector<std::uint32_t> left, right;
    std::vector<std::uint8_t> gone;
    for (int round = 0;; ++round) {
        left.clear();
        right.clear();
        gone.assign(ps.size(), 0);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            const Scalar x = ps.position[i].x();
            if (!std::isfinite(x) || (x >= lo_ && x < hi_)) {
                continue;
            }
            (x < lo_ ? left : right).push_back(static_cast<std::uint32_t>(i));
            gone[i] = 1;
        }
        double foreign = static_cast<double>(left.size() + right.size());
        if (round > 0) {
            comm_.maxAll(&foreign, 1);
            if (foreign == 0) {
                return;
            }
        }
        packWhole(ps, left, outL_);
        packWhole(ps, right, outR_);
        exchange(outL_, outR_, inL_, inR_);
        if (!left.empty() || !right.empty()) {
            ps.removeIf(gone);
        }
        migratedOut_ += left.size() + right.size();
        migratedIn_ += unpackWhole(inL_, ps) + unpackWhole(inR_, ps);
        if (round == 0) {
            // The common case ends here: nothing received lies outside this slab anywhere.
            double stray = 0;
            for (std::size_t i = ps.size() - (inL_.size() + inR_.size()) / 10 / sizeof(double);
                 i < ps.size(); ++i) {
                const Scalar x = ps.position[i].x();
                stray += std::isfinite(x) && !(x >= lo_ && x < hi_);
            }
            comm_.maxAll(&stray, 1);
            if (stray == 0) {
                return;
            }
        }
        if (round > d_.processors) {
            std::ostringstream m;
            m << "parallel exchange: particles still migrating after " << round << " rounds";
            throw Error(m.str());
        }
    }
}

void SlabExchange::setRebalancing(int interval, Scalar imbalance, Scalar minCut,
                                  Scalar maxCut) {
    rebalanceInterval_ = interval;
    imbalance_ = imbalance;
    minCut_ = minCut;
    maxCut_ = maxCut;
}

void SlabExchange::rebalance(const ParticleSet& ps) {
    // The counts per processor: re-cut only when the largest exceeds the mean by more than
    // the allowed imbalance.
    std::vector<double> counts(static_cast<std::size_t>(d_.processors), 0.0);
    counts[static_cast<std::size_t>(rank_)] = static_cast<double>(ps.size());
    comm_.sumAll(counts.data(), d_.processors);
    double total = 0, largest = 0;
    for (const double c : counts) {
        total += c;
        largest = std::max(largest, c);
    }
    lastImbalance_ = total > 0 ? largest / (total / d_.processors) - 1 : 0;
    if (!(lastImbalance_ > imbalance_)) {
        return;
    }
    // Equal counts from a histogram of x over all processors (bins of 1/64 of the mean
    // slab): the cuts move to bin edges, close enough for the balance.
    double range[2] = {std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Scalar x = ps.position[i].x();
        if (std::isfinite(x)) {
            range[0] = std::min(range[0], x);
            range[1] = std::min(range[1], -x);
        }
    }
    comm_.minAll(range, 2);
    const double x0 = range[0], x1 = -range[1];
    if (!(x1 > x0)) {
        return;
    }
    const int bins = 64 * d_.processors;
    std::vector<double> hist(static_cast<std::size_t>(bins), 0.0);
    const double w = (x1 - x0) / bins;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Scalar x = ps.position[i].x();
        if (std::isfinite(x)) {
            const int b = std::clamp(static_cast<int>((x - x0) / w), 0, bins - 1);
            hist[static_cast<std::size_t>(b)] += 1;
        }
    }
    comm_.sumAll(hist.data(), bins);
    Decomposition next = d_;
    double cum = 0;
    int k = 1;
    for (int b = 0; b < bins && k < d_.processors; ++b) {
        cum += hist[static_cast<std::size_t>(b)];
        while (k < d_.processors && cum >= total * k / d_.processors) {
            next.cuts[static_cast<std::size_t>(k - 1)] = x0 + (b + 1) * w;
            ++k;
        }
    }
    // The constraints of decomposePar: buffers whole at the ends, slabs a halo wide.
    fitCuts(next.cuts, minCut_, maxCut_, width_);
    try {
        checkCuts(next, minCut_, maxCut_, width_);
    } catch (const Error&) {
        return; // no legal re-cut: keep the slabs
    }
    d_.cuts = next.cuts;
    lo_ = d_.lo(rank_);
    hi_ = d_.hi(rank_);
    ++rebalances_;
}

void SlabExchange::permuted(const std::vector<std::uint32_t>& order) {
    if (halo_.empty()) {
        return; // nothing to follow: between steps
    }
    if (order.size() != halo_.size()) {
        std::ostringstream m;
        m << "SlabExchange::permuted: a permutation of " << order.size() << " for "
          << halo_.size() << " particles";
        throw Error(m.str());
    }
    inverse_.resize(order.size());
    halo2_.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        inverse_[order[k]] = static_cast<std::uint32_t>(k);
        halo2_[k] = halo_[order[k]];
    }
    halo_.swap(halo2_);
    for (auto* list : {&sendLeft_, &sendRight_, &fromLeft_, &fromRight_}) {
        for (auto& i : *list) {
            i = inverse_[i];
        }
    }
}

void SlabExchange::refreshHalo(ParticleSet& ps) {
    const Clock clock{seconds_};
    packState(ps, sendLeft_, outL_);
    packState(ps, sendRight_, outR_);
    exchange(outL_, outR_, inL_, inR_);
    unpackState(inL_, fromLeft_, ps, "left");
    unpackState(inR_, fromRight_, ps, "right");
}

void SlabExchange::dropHalo(ParticleSet& ps) {
    if (halo_.empty()) {
        return;
    }
    ps.removeIf(halo_);
    halo_.clear();
    sendLeft_.clear();
    sendRight_.clear();
    fromLeft_.clear();
    fromRight_.clear();
}

void SlabExchange::maxAll(double* v, int n) {
    const Clock clock{seconds_};
    comm_.maxAll(v, n);
}
void SlabExchange::minAll(double* v, int n) {
    const Clock clock{seconds_};
    comm_.minAll(v, n);
}
void SlabExchange::sumAll(double* v, int n) {
    const Clock clock{seconds_};
    comm_.sumAll(v, n);
}

} // namespace wcsph::parallel
