#include "io/shapes/Shape.h"

#include <array>
#include <cmath>

namespace tfsph {

template <int D> std::vector<Vec<D>> latticeIn(const Vec<D>& lo, const Vec<D>& hi, double dx) {
    std::array<long, D> n;
    long total = 1;
    for (int d = 0; d < D; ++d) {
        n[d] = std::max(0L, std::lround(std::floor((hi[d] - lo[d]) / dx + 1e-9)));
        total *= n[d];
    }
    std::vector<Vec<D>> out;
    out.reserve(static_cast<std::size_t>(total));
    for (long k = 0; k < total; ++k) {
        long rest = k;
        Vec<D> x;
        for (int d = 0; d < D; ++d) {
            x[d] = lo[d] + (static_cast<double>(rest % n[d]) + 0.5) * dx;
            rest /= n[d];
        }
        out.push_back(x);
    }
    return out;
}

template std::vector<Vec<2>> latticeIn<2>(const Vec<2>&, const Vec<2>&, double);
template std::vector<Vec<3>> latticeIn<3>(const Vec<3>&, const Vec<3>&, double);

} // namespace tfsph
