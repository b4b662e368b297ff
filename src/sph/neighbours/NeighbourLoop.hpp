#pragma once
/// \file NeighbourLoop.hpp
/// \brief The one parallel loop of the pair evaluations: blocks of particles handed out by
/// OpenMP, each block run by the Body at this machine's instruction set (SimdDispatch.hpp).
///
/// A Body provides
///   using Result = ...;                       reduced over blocks with Result::merge
///   static constexpr bool hasScalar;          whether run<1> exists (SimdDispatch.hpp)
///   static constexpr std::ptrdiff_t blockSize;
///   template <int W> void run(begin, end, Result&) const   (always inline)
/// and writes only the items [begin, end) of its own output (gather form), so threads never
/// race. Blocks are handed out dynamically, which balances fluid against cheap wall
/// particles and survives a core taken by another process; each item's result is computed
/// the same way whoever takes its block, and the reductions (max, integer sums) do not
/// depend on the order: results do not depend on the thread count.

#include "sph/neighbours/SimdDispatch.hpp"

#include <algorithm>
#include <cstddef>

namespace wcsph::sph {

/// A Result for bodies that reduce nothing.
struct NoResult {
    void merge(const NoResult&) {}
};

template <class Body> class NeighbourLoop {
public:
    using Result = typename Body::Result;

    explicit NeighbourLoop(int width = simdWidth())
        : block_(selectBlock<Body>(width)), width_(width) {}

    /// Run 'body' over the items [0, n); serial below 4 blocks.
    Result operator()(const Body& body, std::ptrdiff_t n) const {
        constexpr std::ptrdiff_t size = Body::blockSize;
        Result total;
#pragma omp parallel if (n > 4 * size)
        {
            Result local;
#pragma omp for schedule(dynamic) nowait
            for (std::ptrdiff_t i = 0; i < n; i += size) {
                block_(body, i, std::min(n, i + size), local);
            }
#pragma omp critical(wcsphNeighbourLoop)
            total.merge(local);
        }
        return total;
    }

    int width() const { return width_; }

private:
    BlockFunction<Body> block_;
    int width_;
};

} // namespace wcsph::sph
