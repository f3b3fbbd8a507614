#include "models/shifting/XuShifting.h"

#include "core/Dictionary.h"
#include "core/Registry.h"

#include <fmt/format.h>

namespace tfsph {

XuShifting::XuShifting(const Dictionary& dict)
    : chi_(dict.get<double>("chi", allowed::nonNegative())) {}

void XuShifting::displacements(const ShiftingSums* sums, const double*, std::size_t n,
                               const ShiftingContext& c, double* out) const {
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        const ShiftingSums& s = sums[i];
        const double r0 = s.count > 0 ? s.distance / s.count : 0.0;
        // Eq. 26, times the step: the displacement of Eq. 25's shifting velocity.
        const double scale = s.mass > 0 ? chi_ / s.mass * r0 * r0 * c.maxSpeed * c.dt : 0.0;
        for (int d = 0; d < c.dimension; ++d) out[c.dimension * i + d] = scale * s.inverseSquare[d];
    }
}

std::string XuShifting::describe() const {
    return fmt::format("Xu et al. (2009), chi = {} (Eqs. 25-26)", chi_);
}

TFSPH_REGISTER(Shifting, XuShifting, "Xu",
               "particle shifting of Xu, Stansby & Laurence (2009), seed paper Eqs. 25-26")

} // namespace tfsph
