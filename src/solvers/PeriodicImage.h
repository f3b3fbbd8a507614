#pragma once
// The nearest periodic image of x_j seen from x_i, as x_i - (x_j + shift) with the shift of the
// cell search (+-L along a periodic axis where the pair is farther apart than L/2), so a pair
// gives the same bits as through CellList::forCandidates. Compiled out (PER = false) in a domain
// without periodic axes.

#include "core/CellList.h"

#include <array>
#include <limits>

namespace tfsph {

template <int D, bool PER> struct PeriodicImage {
    std::array<double, D> period{}, half{};
    explicit PeriodicImage(const Grid<D>& g) {
        for (int d = 0; d < D; ++d) {
            period[d] = g.periodic(d) ? g.length(d) : 0.0;
            half[d] = g.periodic(d) ? 0.5 * g.length(d) : std::numeric_limits<double>::infinity();
        }
    }
    /// Component d of the image's x_i - x_j.
    double component(double xi, double xj, int d) const {
        if constexpr (!PER) {
            return xi - xj;
        } else {
            const double e = xi - xj;
            const double shift = e > half[d] ? period[d] : (e < -half[d] ? -period[d] : 0.0);
            return xi - (xj + shift);
        }
    }
    Vec<D> operator()(const Vec<D>& xi, const Vec<D>& xj) const {
        if constexpr (!PER) {
            return xi - xj;
        } else {
            Vec<D> shift;
            for (int d = 0; d < D; ++d) {
                const double e = xi[d] - xj[d];
                shift[d] = e > half[d] ? period[d] : (e < -half[d] ? -period[d] : 0.0);
            }
            return xi - (xj + shift);
        }
    }
};

} // namespace tfsph
