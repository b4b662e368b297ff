#pragma once
/// \file ParticleSet.hpp
/// \brief All particles of a case as a structure of arrays.
///
/// One contiguous buffer per field. Kinds:
///   fluid  - integrated by the momentum and continuity equations;
///   wall   - fixed ghost particles; values mirrored from the fluid at 'mirror';
///   inlet  - inflow-buffer particles moving with the imposed velocity;
///   outlet - outflow-buffer particles moving with the imposed velocity.
/// 'mirror' is the interpolation node of a wall particle (its image across the wall);
/// for other kinds it is unused and kept at (0, 0).

#include "core/Types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wcsph {

enum class ParticleKind : std::int8_t { fluid = 0, wall = 1, inlet = 2, outlet = 3 };

const char* kindName(ParticleKind k);

class ParticleSet {
public:
    std::vector<Vector2> position; ///< [m]
    std::vector<Vector2> velocity; ///< U [m/s]
    std::vector<Scalar> rho;       ///< density [kg/m3]
    std::vector<Scalar> p;         ///< pressure [Pa]
    std::vector<Scalar> mass;      ///< mass per unit width [kg/m]
    std::vector<ParticleKind> kind;
    std::vector<Label> id;         ///< persistent id, unique
    std::vector<Vector2> mirror;   ///< wall interpolation node [m]

    std::size_t size() const { return position.size(); }
    bool empty() const { return position.empty(); }
    void resize(std::size_t n);
    void reserve(std::size_t n);
    void clear() { resize(0); }

    /// Append one particle; returns its index.
    std::size_t add(const Vector2& x, const Vector2& u, Scalar rho_, Scalar p_, Scalar m,
                    ParticleKind k, Label id_, const Vector2& mirror_ = Vector2::Zero());

    /// Apply a permutation: new index i holds old index order[i] (order.size() == size()).
    /// Fields not in the list are untouched; scratch is reused between calls.
    void permute(const std::vector<std::uint32_t>& order);

    /// Remove the particles with remove[i] != 0, keeping the others in order.
    void removeIf(const std::vector<std::uint8_t>& remove);

    /// Count of particles of one kind.
    std::size_t count(ParticleKind k) const;
    /// Largest id + 1 (0 when empty): the next free id.
    Label nextId() const;

    /// Bytes held by the field buffers (capacity), for the memory report.
    std::size_t bytes() const;

    /// Throws wcsph::Error naming the field if the arrays differ in length.
    void checkConsistent(const std::string& where) const;

private:
    // Scratch buffers of permute(), kept so that sorting every step allocates nothing.
    std::vector<Vector2> scratchVector_;
    std::vector<Scalar> scratchScalar_;
    std::vector<Label> scratchLabel_;
    std::vector<ParticleKind> scratchKind_;
};

/// Flat copies of the particle state for the pair loops: one contiguous array per component
/// (x and y apart), plus the volume V = m / rho, so that a loop over a contiguous neighbour
/// range loads whole vectors of each quantity and the compiler vectorises it. Refreshed with
/// pack() before each force evaluation (and again after the walls are updated); its
/// buffers are reused, so packing allocates nothing once they have grown.
/// Each array holds padding = 8 values past the last particle (zero: finite, with zero
/// volume), so that a vector loop may load whole vectors past the end of a range; the loop
/// masks those lanes.
struct PairArrays {
    static constexpr std::size_t padding = 8;
    std::vector<double> x, y;      ///< position [m]
    std::vector<double> ux, uy;    ///< velocity [m/s]
    std::vector<double> rho, p;    ///< density [kg/m3], pressure [Pa]
    std::vector<double> vol;       ///< m / rho [m2]
    std::vector<double> volFluid;  ///< m / rho, 0 for wall particles (wall interpolation)

    /// Single-precision copies for the float pair loops (sphSchemes pairPrecision single),
    /// filled only when 'single' is set. The density is held as rho - rhoRef (rhoRef = rho0):
    /// the pair terms need differences of density of 1e-3 rho0 and less, which float holds
    /// to 6e-8 of the deviation but only to 6e-8 of rho0 (6e-5 kg/m3) of the density itself.
    bool single = false;
    double rhoRef = 1000;
    std::vector<float> fux, fuy;       ///< velocity [m/s]
    std::vector<float> fdrho, fp;      ///< rho - rhoRef [kg/m3], pressure [Pa]
    std::vector<float> fvol, fvolFluid; ///< as vol and volFluid [m2]
    /// The non-wall particles alone, in the same order (with 'single'): what the float wall
    /// loop sums over, so that the ghosts (a third to a half of the candidates of a node
    /// next to the bed) are not even loaded. nonWallBefore[i]: non-wall particles before i
    /// (size() + 1 entries); sph::NonWallParticles maps the cell list's ranges with it.
    struct NonWall {
        std::vector<std::uint32_t> before;
        std::vector<double> x, y;        ///< position [m]
        std::vector<float> ux, uy;       ///< velocity [m/s]
        std::vector<float> drho, p, vol; ///< rho - rhoRef [kg/m3], pressure [Pa], m / rho [m2]
    } nonWall;

    std::size_t size() const { return x.empty() ? 0 : x.size() - padding; }
    /// Copy every particle of 'ps' (parallel over particles).
    void pack(const ParticleSet& ps);
    /// Positions and volumes only (x, y, vol and, with 'single', fvol), as pack() fills them;
    /// the other fields keep the last pack's values. For passes that read nothing else
    /// (particle shifting). A particle count that differs from the last pack's packs all.
    void packPositions(const ParticleSet& ps);
    /// Copy u, rho, p and the volumes of the listed particles only (after a wall update);
    /// where zeroVolume[w] is set (walls with separation whose node is dry: GhostWalls.hpp)
    /// particle which[w] gets no volume, so that no pair loop sees it.
    void repack(const ParticleSet& ps, const std::vector<std::uint32_t>& which,
                const std::uint8_t* zeroVolume = nullptr);
    std::size_t bytes() const {
        return 8 * x.capacity() * sizeof(double) + 6 * fux.capacity() * sizeof(float) +
               nonWall.before.capacity() * sizeof(std::uint32_t) +
               2 * nonWall.x.capacity() * sizeof(double) + 5 * nonWall.ux.capacity() * sizeof(float);
    }

private:
    /// Everything but the position of particle i.
    void copyState(const ParticleSet& ps, std::size_t i);
    /// The non-wall copies (after the full arrays are packed).
    void packNonWall(const ParticleSet& ps);
};

} // namespace wcsph
