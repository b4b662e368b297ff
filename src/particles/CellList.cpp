#include "particles/CellList.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace wcsph {

CellList::CellList(const Vector2& lo, const Vector2& hi, double cellSize, int xSplit)
    : lo_(lo), hi_(hi), cellSize_(cellSize), invCell_(1.0 / cellSize), xSplit_(xSplit) {
    if (!(cellSize > 0) || !(hi.x() > lo.x()) || !(hi.y() > lo.y())) {
        throw Error("CellList: empty box or non-positive cell size");
    }
    if (xSplit < 1 || xSplit > 16) {
        throw Error("CellList: xSplit must be in 1..16");
    }
    invColumn_ = xSplit * invCell_;
    // +1 so that x == hi still falls inside, + the ghost ring (xSplit columns each side).
    nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) * invColumn_)) + 1 + 2 * xSplit;
    ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) * invCell_)) + 1 + 2;
    const double cells = static_cast<double>(nx_) * ny_;
    if (cells > 4.0e8) {
        throw Error("CellList: " + std::to_string(cells) + " cells is too many; domain box too "
                    "large for the smoothing length");
    }
    minX_ = xSplit;
    maxX_ = nx_ - 1 - xSplit;
    maxY_ = ny_ - 2;
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

std::size_t CellList::build(const std::vector<Vector2>& position) {
    const std::size_t n = position.size();
    const std::size_t nCells = static_cast<std::size_t>(nx_) * ny_;
    cellOfParticle_.resize(n);
    order_.resize(n);
    std::fill(start_.begin(), start_.end(), 0u);
    std::size_t outside = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& x = position[i];
        if (!(x.x() >= lo_.x() && x.x() <= hi_.x() && x.y() >= lo_.y() && x.y() <= hi_.y())) {
            ++outside;
        }
        const int c = cellOf(x);
        cellOfParticle_[i] = static_cast<std::uint32_t>(c);
        ++start_[c + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) {
        start_[c + 1] += start_[c];
    }
    // Stable scatter: a running cursor per cell.
    cursor_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        order_[cursor_[cellOfParticle_[i]]++] = static_cast<std::uint32_t>(i);
    }
    return outside;
}

void CellList::orderCellsBy(const std::vector<Label>& key) {
    if (key.size() != order_.size()) {
        throw Error("CellList::orderCellsBy: " + std::to_string(key.size()) + " keys for " +
                    std::to_string(order_.size()) + " particles");
    }
    const std::size_t nCells = static_cast<std::size_t>(nx_) * ny_;
    const auto sortRange = [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t k = b + 1; k < e; ++k) {
            const std::uint32_t v = order_[k];
            const Label kv = key[v];
            std::uint32_t m = k;
            while (m > b && key[order_[m - 1]] > kv) {
                order_[m] = order_[m - 1];
                --m;
            }
            order_[m] = v;
        }
    };
    const auto n = static_cast<std::ptrdiff_t>(nCells);
#pragma omp parallel for schedule(static) if (order_.size() > 20000)
    for (std::ptrdiff_t c = 0; c < n; ++c) {
        sortRange(start_[c], start_[c + 1]);
    }
}

} // namespace wcsph
