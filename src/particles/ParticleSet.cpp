#include "particles/ParticleSet.hpp"

#include "core/Error.hpp"

#include <algorithm>

namespace wcsph {

const char* kindName(ParticleKind k) {
    switch (k) {
    case ParticleKind::fluid: return "fluid";
    case ParticleKind::wall: return "wall";
    case ParticleKind::inlet: return "inlet";
    case ParticleKind::outlet: return "outlet";
    }
    return "unknown";
}

void ParticleSet::resize(std::size_t n) {
    position.resize(n, Vector2::Zero());
    velocity.resize(n, Vector2::Zero());
    rho.resize(n, 0);
    p.resize(n, 0);
    mass.resize(n, 0);
    kind.resize(n, ParticleKind::fluid);
    id.resize(n, 0);
    mirror.resize(n, Vector2::Zero());
}

void ParticleSet::reserve(std::size_t n) {
    position.reserve(n);
    velocity.reserve(n);
    rho.reserve(n);
    p.reserve(n);
    mass.reserve(n);
    kind.reserve(n);
    id.reserve(n);
    mirror.reserve(n);
}

std::size_t ParticleSet::add(const Vector2& x, const Vector2& u, Scalar rho_, Scalar p_, Scalar m,
                             ParticleKind k, Label id_, const Vector2& mirror_) {
    position.push_back(x);
    velocity.push_back(u);
    rho.push_back(rho_);
    p.push_back(p_);
    mass.push_back(m);
    kind.push_back(k);
    id.push_back(id_);
    mirror.push_back(mirror_);
    return position.size() - 1;
}

namespace {
/// Gather field[order[i]] into the scratch buffer, then swap: the old buffer becomes the
/// scratch of the next call, so nothing is allocated once capacities have grown.
template <class T>
void permuteField(std::vector<T>& field, const std::vector<std::uint32_t>& order,
                  std::vector<T>& scratch) {
    const auto n = static_cast<std::ptrdiff_t>(order.size());
    scratch.resize(order.size());
    const T* in = field.data();
    T* out = scratch.data();
    const std::uint32_t* o = order.data();
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        out[i] = in[o[i]];
    }
    field.swap(scratch);
}

template <class T>
void compactField(std::vector<T>& field, const std::vector<std::uint8_t>& remove) {
    std::size_t w = 0;
    for (std::size_t r = 0; r < field.size(); ++r) {
        if (!remove[r]) {
            field[w++] = field[r];
        }
    }
    field.resize(w);
}
} // namespace

void ParticleSet::permute(const std::vector<std::uint32_t>& order) {
    permuteField(position, order, scratchVector_);
    permuteField(velocity, order, scratchVector_);
    permuteField(mirror, order, scratchVector_);
    permuteField(rho, order, scratchScalar_);
    permuteField(p, order, scratchScalar_);
    permuteField(mass, order, scratchScalar_);
    permuteField(kind, order, scratchKind_);
    permuteField(id, order, scratchLabel_);
}

void ParticleSet::removeIf(const std::vector<std::uint8_t>& remove) {
    compactField(position, remove);
    compactField(velocity, remove);
    compactField(rho, remove);
    compactField(p, remove);
    compactField(mass, remove);
    compactField(kind, remove);
    compactField(id, remove);
    compactField(mirror, remove);
}

std::size_t ParticleSet::count(ParticleKind k) const {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

Label ParticleSet::nextId() const {
    Label m = -1;
    for (Label i : id) {
        m = std::max(m, i);
    }
    return m + 1;
}

std::size_t ParticleSet::bytes() const {
    return position.capacity() * sizeof(Vector2) + velocity.capacity() * sizeof(Vector2) +
           rho.capacity() * sizeof(Scalar) + p.capacity() * sizeof(Scalar) +
           mass.capacity() * sizeof(Scalar) + kind.capacity() * sizeof(ParticleKind) +
           id.capacity() * sizeof(Label) + mirror.capacity() * sizeof(Vector2) +
           scratchVector_.capacity() * sizeof(Vector2) +
           scratchScalar_.capacity() * sizeof(Scalar) + scratchLabel_.capacity() * sizeof(Label) +
           scratchKind_.capacity() * sizeof(ParticleKind);
}

void ParticleSet::checkConsistent(const std::string& where) const {
    const std::size_t n = position.size();
    auto check = [&](std::size_t m, const char* name) {
        if (m != n) {
            throw Error(where + ": field '" + name + "' has " + std::to_string(m) +
                        " values but 'positions' has " + std::to_string(n));
        }
    };
    check(velocity.size(), "U");
    check(rho.size(), "rho");
    check(p.size(), "p");
    check(mass.size(), "mass");
    check(kind.size(), "kind");
    check(id.size(), "id");
    check(mirror.size(), "mirror");
}

void PairArrays::pack(const ParticleSet& ps) {
    const std::size_t n = ps.size();
    for (auto* v : {&x, &y, &ux, &uy, &rho, &p, &vol, &volFluid}) {
        v->resize(n + padding);
        std::fill(v->begin() + static_cast<std::ptrdiff_t>(n), v->end(), 0.0);
    }
    if (single) {
        for (auto* v : {&fux, &fuy, &fdrho, &fp, &fvol, &fvolFluid}) {
            v->resize(n + padding);
            std::fill(v->begin() + static_cast<std::ptrdiff_t>(n), v->end(), 0.0f);
        }
    }
    const auto sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (sn > 2048)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
        x[i] = ps.position[i].x();
        y[i] = ps.position[i].y();
        copyState(ps, static_cast<std::size_t>(i));
    }
    if (single) {
        packNonWall(ps);
    }
}

void PairArrays::packPositions(const ParticleSet& ps) {
    const std::size_t n = ps.size();
    if (n != size() || (single && fvol.size() != x.size())) {
        pack(ps);
        return;
    }
    const auto sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (sn > 2048)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
        x[i] = ps.position[i].x();
        y[i] = ps.position[i].y();
        // The same expressions as copyState, so the same values as a full pack.
        vol[i] = ps.mass[i] / ps.rho[i];
        if (single) {
            fvol[i] = static_cast<float>(vol[i]);
        }
    }
}

void PairArrays::packNonWall(const ParticleSet& ps) {
    const std::size_t n = ps.size();
    NonWall& w = nonWall;
    w.before.resize(n + 1);
    std::uint32_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        w.before[i] = count;
        count += ps.kind[i] != ParticleKind::wall;
    }
    w.before[n] = count;
    const std::size_t m = count + padding;
    for (auto* v : {&w.x, &w.y}) {
        v->resize(m);
        std::fill(v->begin() + count, v->end(), 0.0);
    }
    for (auto* v : {&w.ux, &w.uy, &w.drho, &w.p, &w.vol}) {
        v->resize(m);
        std::fill(v->begin() + count, v->end(), 0.0f);
    }
    const auto sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (sn > 4096)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
        if (ps.kind[i] == ParticleKind::wall) {
            continue;
        }
        const std::uint32_t k = w.before[i];
        w.x[k] = x[i];
        w.y[k] = y[i];
        w.ux[k] = fux[i];
        w.uy[k] = fuy[i];
        w.drho[k] = fdrho[i];
        w.p[k] = fp[i];
        w.vol[k] = fvol[i];
    }
}

void PairArrays::repack(const ParticleSet& ps, const std::vector<std::uint32_t>& which,
                        const std::uint8_t* zeroVolume) {
    const auto sn = static_cast<std::ptrdiff_t>(which.size());
#pragma omp parallel for schedule(static) if (sn > 2048)
    for (std::ptrdiff_t w = 0; w < sn; ++w) {
        const std::uint32_t i = which[w];
        copyState(ps, i);
        if (zeroVolume && zeroVolume[w]) {
            vol[i] = 0;
            volFluid[i] = 0;
            if (single) {
                fvol[i] = 0;
                fvolFluid[i] = 0;
            }
        }
    }
}

void PairArrays::copyState(const ParticleSet& ps, std::size_t i) {
    ux[i] = ps.velocity[i].x();
    uy[i] = ps.velocity[i].y();
    rho[i] = ps.rho[i];
    p[i] = ps.p[i];
    vol[i] = ps.mass[i] / ps.rho[i];
    volFluid[i] = ps.kind[i] == ParticleKind::wall ? 0.0 : vol[i];
    if (single) {
        fux[i] = static_cast<float>(ux[i]);
        fuy[i] = static_cast<float>(uy[i]);
        fdrho[i] = static_cast<float>(rho[i] - rhoRef);
        fp[i] = static_cast<float>(p[i]);
        fvol[i] = static_cast<float>(vol[i]);
        fvolFluid[i] = static_cast<float>(volFluid[i]);
    }
}

} // namespace wcsph
