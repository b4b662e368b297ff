#pragma once
/// \file SimdDispatch.hpp
/// \brief One loop body compiled once per instruction set, one picked at run time.
///
/// A Body has `template <int W> void run(begin, end, Result&) const` (always inline; W = 1
/// is the scalar branchy loop, 2 and 4 the masked loops over simd::Vd<W>). selectBlock()
/// returns a plain function pointer to the body at the vector width of this machine: with
/// 2-double vectors for the baseline x86-64 (SSE2) and with 4-double vectors for x86-64-v3
/// (AVX2 + FMA), so that a portable build runs AVX2 loops where the machine has them.
/// AVX-512 machines use the AVX2 loops too: GCC 12 lowered the 8-wide mask arithmetic lane
/// by lane with branches, and 8-wide was slower than 4-wide (doc/performance.md). Results
/// differ between the two builds in the last bits (FMA contraction, lane count of the
/// partial sums), never between thread counts or runs. Without AVX2 a body with a scalar
/// form (Body::hasScalar) runs it, others the 2-wide one. WCSPH_SIMD_WIDTH=1 or 2 in the
/// environment forces those paths (2: the 2-wide masked loops, for comparisons). The OpenMP
/// regions stay outside these functions (NeighbourLoop.hpp): an outlined parallel body
/// would not inherit the target attribute.

#include <cstddef>
#include <cstdlib>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__)
#define WCSPH_X86_DISPATCH 1
#else
#define WCSPH_X86_DISPATCH 0
#endif

namespace wcsph::sph {

/// Vector width of the pair loops on this machine: 4 doubles (AVX2), or 1 (the branchy
/// scalar loops, 2-wide where a loop has no scalar form) on CPUs without AVX2.
/// WCSPH_SIMD_WIDTH = 1, 2 or 4 forces a narrower path (2: the 2-wide masked loops).
inline int simdWidth() {
    int best = 1;
#if WCSPH_X86_DISPATCH
    if (__builtin_cpu_supports("x86-64-v3")) {
        best = 4;
    }
#elif defined(__AVX2__)
    best = 4;
#endif
    if (const char* env = std::getenv("WCSPH_SIMD_WIDTH")) {
        const int w = std::atoi(env);
        if ((w == 1 || w == 2 || w == 4) && (w <= best || w == 2)) {
            return w;
        }
    }
    return best;
}

template <class Body>
using BlockFunction = void (*)(const Body&, std::ptrdiff_t, std::ptrdiff_t,
                               typename Body::Result&);

template <int W, class Body>
void runBlock(const Body& body, std::ptrdiff_t begin, std::ptrdiff_t end,
              typename Body::Result& result) {
    body.template run<W>(begin, end, result);
}
#if WCSPH_X86_DISPATCH
template <class Body>
__attribute__((target("arch=x86-64-v3"))) void
runBlockAvx2(const Body& body, std::ptrdiff_t begin, std::ptrdiff_t end,
             typename Body::Result& result) {
    body.template run<4>(begin, end, result);
}
#endif

/// The body at 'width' (simdWidth()).
template <class Body> BlockFunction<Body> selectBlock(int width) {
    if (width == 4) {
#if WCSPH_X86_DISPATCH
        return &runBlockAvx2<Body>;
#else
        return &runBlock<4, Body>;
#endif
    }
    if (width == 1 && Body::hasScalar) {
        return &runBlock<1, Body>;
    }
    return &runBlock<2, Body>;
}

} // namespace wcsph::sph
