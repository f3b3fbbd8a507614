#pragma once
// The fused gather loop of a TermList (Term.h): one pass over particle i's neighbour list of
// one source set. Geometry computes what every term of a pair shares (x_ij of the nearest image,
// r^2, the kernel, v_ij) once; then the terms add their parts to i's accumulator, inlined, in the
// list's order. List entries in the skin, beyond the support, have a kernel of exactly zero, so
// they add nothing: no branch per pair.

#include <cstddef>
#include <cstdint>

namespace tfsph {

template <class Terms, class Geometry, class I, class N, class K, class A>
inline void gather(const I& i, const N& n, const std::uint32_t* js, std::size_t m, const K& k,
                   A& acc) {
    for (std::size_t t = 0; t < m; ++t) {
        const std::uint32_t j = js[t];
        const auto pair = Geometry::of(i, n, j, k);
        Terms::add(i, n, j, pair, k, acc);
    }
}

} // namespace tfsph
