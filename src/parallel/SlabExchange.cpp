#include "parallel/SlabExchange.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <cmath>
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
        throw Error("parallel exchange: a particle message of " + std::to_string(in.size()) +
                    " bytes is not a whole number of particles");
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
        throw Error(std::string("parallel exchange: the halo refresh from the ") + side +
                    " holds " + std::to_string(in.size() / stateBytes) + " particles for " +
                    std::to_string(slots.size()) + " halo copies");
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
        throw Error("the decomposition has " + std::to_string(d_.processors) +
                    " subdomains, the run " + std::to_string(comm.size()) +
                    " processes (mpirun -np " + std::to_string(d_.processors) + ")");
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
    // Migration: every particle outside the slab goes to the neighbour on its side. A step
    // moves a particle by less than the cell skin, so a neighbour is always where it goes;
    // one farther away (a diverging run) is kept and named by the state checks.
    std::vector<std::uint32_t> left, right;
    std::vector<std::uint8_t> gone(ps.size(), 0);
    bool farAway = false;
    Label farId = 0;
    Scalar farX = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Scalar x = ps.position[i].x();
        if (!std::isfinite(x) || (x >= lo_ && x < hi_)) {
            continue;
        }
        const int o = d_.owner(x);
        if (o == rank_ - 1) {
            left.push_back(static_cast<std::uint32_t>(i));
        } else if (o == rank_ + 1) {
            right.push_back(static_cast<std::uint32_t>(i));
        } else {
            farAway = true;
            farId = ps.id[i];
            farX = x;
            continue;
        }
        gone[i] = 1;
    }
    packWhole(ps, left, outL_);
    packWhole(ps, right, outR_);
    exchange(outL_, outR_, inL_, inR_);
    if (!left.empty() || !right.empty()) {
        ps.removeIf(gone);
    }
    migratedOut_ += left.size() + right.size();
    migratedIn_ += unpackWhole(inL_, ps) + unpackWhole(inR_, ps);
    double far = farAway ? 1.0 : 0.0;
    comm_.maxAll(&far, 1);
    if (far > 0.5) {
        std::ostringstream m;
        if (farAway) {
            m << "particle " << farId << " of processor" << rank_ << " is at x = " << farX
              << " m, past the neighbouring slab: it moved farther than a slab in one step";
        } else {
            m << "a particle on another processor moved farther than a slab in one step";
        }
        throw DivergenceError(m.str());
    }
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

void SlabExchange::permuted(const std::vector<std::uint32_t>& order) {
    if (halo_.empty()) {
        return; // nothing to follow: between steps
    }
    if (order.size() != halo_.size()) {
        throw Error("SlabExchange::permuted: a permutation of " + std::to_string(order.size()) +
                    " for " + std::to_string(halo_.size()) + " particles");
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
