#pragma once
/// \file CellList.hpp
/// \brief Cell-linked list over a fixed box, cells of one support width, built in O(N) by a
/// stable counting sort.
///
/// Cells are numbered row-major with x fastest: c = iy*nx + ix. After the particles are
/// permuted with order() (ParticleSet::permute), the particles of cell c are the index
/// range [cellStart(c), cellStart(c+1)). Three neighbouring cells of one row are contiguous,
/// so the 3x3 neighbourhood of a particle is three contiguous index ranges (rowRanges()).
/// One ghost ring of empty cells surrounds the box, so no bounds checks are needed. With
/// xSplit > 1 the cells are xSplit columns per cell size wide (the ring too), and a row
/// range spans the 2 xSplit + 1 columns around the particle's own.

#include "core/Types.hpp"

#include <cstdint>
#include <vector>

namespace wcsph {

class CellList {
public:
    CellList() = default;
    /// Box [lo, hi]; cell size >= support radius. With xSplit > 1 every cell is cut into
    /// xSplit columns (width cellSize / xSplit): a row range then spans 2 xSplit + 1 columns,
    /// (2 + 1/xSplit) cell sizes instead of 3, so a pair loop scans fewer candidates
    /// (xSplit = 4: 25% fewer). Rows keep the full cell size, so there are still three ranges.
    CellList(const Vector2& lo, const Vector2& hi, double cellSize, int xSplit = 1);

    /// Bin positions: fills order() (new index -> old index, stable within a cell) and the
    /// cell ranges *for the sorted order*. Returns the number of particles outside the box
    /// (they are put in the nearest border cell so that nothing is lost; the caller decides
    /// whether that is an error).
    std::size_t build(const std::vector<Vector2>& position);
    /// Order the particles of each cell of the last build() by 'key' (ascending; the keys of
    /// one cell must differ): the sorted order then depends on the positions and keys only,
    /// not on the order the particles came in. With the particle ids as keys, a processor
    /// holding part of the particles orders each cell as the serial run does. An insertion
    /// sort per cell: a stable sort of the last step's order is nearly sorted already.
    void orderCellsBy(const std::vector<Label>& key);
    /// Permutation from the last build(): sorted index -> original index.
    const std::vector<std::uint32_t>& order() const { return order_; }

    int nx() const { return nx_; }
    int xSplit() const { return xSplit_; }
    int ny() const { return ny_; }
    double cellSize() const { return cellSize_; }
    const Vector2& lo() const { return lo_; }
    const Vector2& hi() const { return hi_; }

    /// Cell index of a point (clamped into the box).
    /// Clamped in floating point before the conversion, so that far-away or NaN positions
    /// are well defined (NaN lands in the first cell; the solver's checks report it).
    int cellOf(const Vector2& x) const {
        double fx = (x.x() - lo_.x()) * invColumn_ + minX_;
        double fy = (x.y() - lo_.y()) * invCell_ + 1.0;
        fx = fx >= minX_ ? (fx < maxX_ ? fx : maxX_) : minX_; // NaN compares false -> min
        fy = fy >= 1.0 ? (fy < maxY_ ? fy : maxY_) : 1.0;
        return static_cast<int>(fy) * nx_ + static_cast<int>(fx);
    }
    std::uint32_t cellStart(int c) const { return start_[c]; }
    /// The centre of cell c (a reference point that depends on the grid only).
    Vector2 cellCentre(int c) const {
        const int ix = c % nx_, iy = c / nx_;
        return {lo_.x() + (ix - xSplit_ + 0.5) / invColumn_, lo_.y() + (iy - 1 + 0.5) / invCell_};
    }

    /// Call f(begin, end) for the three contiguous index ranges (rows iy-1, iy, iy+1) that
    /// hold every particle within one cell size of x.
    template <class F> void forEachRowRange(const Vector2& x, F&& f) const {
        const int c = cellOf(x);
        for (int dy = -1; dy <= 1; ++dy) {
            const int r = c + dy * nx_;
            f(start_[r - xSplit_], start_[r + xSplit_ + 1]);
        }
    }

    /// The same three ranges as forEachRowRange, as arrays: loops over them need no lambda,
    /// so that they stay inside the caller (which may be an instruction-set clone).
    void rowRanges(const Vector2& x, std::uint32_t (&begin)[3], std::uint32_t (&end)[3]) const {
        const int c = cellOf(x);
        for (int dy = -1; dy <= 1; ++dy) {
            const int r = c + dy * nx_;
            begin[dy + 1] = start_[r - xSplit_];
            end[dy + 1] = start_[r + xSplit_ + 1];
        }
    }

private:
    Vector2 lo_ = Vector2::Zero();
    Vector2 hi_ = Vector2::Zero();
    double cellSize_ = 1;
    double invCell_ = 1;
    double invColumn_ = 1; // xSplit / cellSize
    double minX_ = 1;      // xSplit, the first inner column, as a double
    double maxX_ = 1;      // nx - 1 - xSplit, the last inner column, as a double
    double maxY_ = 1;
    int xSplit_ = 1;
    int nx_ = 0; // columns, including the ghost ring (xSplit columns each side)
    int ny_ = 0;
    std::vector<std::uint32_t> start_; // nx*ny + 1
    std::vector<std::uint32_t> order_;
    std::vector<std::uint32_t> cellOfParticle_;
    std::vector<std::uint32_t> cursor_;
};

} // namespace wcsph
