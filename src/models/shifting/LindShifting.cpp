#include "models/shifting/LindShifting.h"

#include "core/Dictionary.h"
#include "core/Registry.h"

#include <fmt/format.h>

#include <cmath>

namespace tfsph {

LindShifting::LindShifting(const Dictionary& dict)
    : coefficient_(dict.get<double>("A", allowed::nonNegative())),
      surfaceConcentration_(
          dict.get<double>("surfaceConcentration", allowed::range(0.0, 1.0, false, false))),
      maxDisplacement_(dict.get<double>("maxDisplacement", allowed::positive())) {}

void LindShifting::displacements(const ShiftingSums* sums, const double* speed, std::size_t n,
                                 const ShiftingContext& c, double* out) const {
    const int D = c.dimension;
    const double cap = maxDisplacement_ * c.h;
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        const ShiftingSums& s = sums[i];
        const double diffusion = coefficient_ * c.h * speed[i] * c.dt;
        double dr[3] = {0, 0, 0}, g2 = 0.0;
        for (int d = 0; d < D; ++d) {
            dr[d] = -diffusion * s.gradC[d];
            g2 += s.gradC[d] * s.gradC[d];
        }
        if (s.concentration < surfaceConcentration_ && g2 > 0) {
            // The surface's normal is along grad C: keep the tangential part.
            double along = 0.0;
            for (int d = 0; d < D; ++d) along += dr[d] * s.gradC[d];
            for (int d = 0; d < D; ++d) dr[d] -= along * s.gradC[d] / g2;
        }
        double norm = 0.0;
        for (int d = 0; d < D; ++d) norm += dr[d] * dr[d];
        norm = std::sqrt(norm);
        const double limit = norm > cap ? cap / norm : 1.0;
        for (int d = 0; d < D; ++d) out[D * i + d] = limit * dr[d];
    }
}

std::string LindShifting::describe() const {
    return fmt::format("Lind et al. (2012), Fickian, D = {} h |v| dt, free surface below C = {}, "
                       "at most {} h",
                       coefficient_, surfaceConcentration_, maxDisplacement_);
}

TFSPH_REGISTER(Shifting, LindShifting, "Lind",
               "Fickian particle shifting of Lind et al. (2012) with its free-surface correction")

} // namespace tfsph
