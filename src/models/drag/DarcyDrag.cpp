#include "models/drag/DarcyDrag.h"

#include "core/Dictionary.h"
#include "core/Registry.h"

namespace tfsph {

DarcyDrag::DarcyDrag(const Dictionary& dict)
    : conductivity_(dict.get<double>("hydraulicConductivity", allowed::positive())),
      gravity_(dict.get<double>("referenceGravity", allowed::positive())) {}

void DarcyDrag::coefficients(const double* phi, const double* rho, double* out,
                             std::size_t n) const {
    const double g = gravity_ / conductivity_;
    for (std::size_t i = 0; i < n; ++i) out[i] = phi[i] * phi[i] * rho[i] * g; // Eq. 4 with Darcy
}

std::string DarcyDrag::describe() const {
    return fmt::format("Darcy (hydraulic conductivity k {} m/s, C_d = phi_l^2 rho_l g / k, g {} "
                       "m/s^2)",
                       conductivity_, gravity_);
}

TFSPH_REGISTER(DragLaw, DarcyDrag, "Darcy",
               "Darcy drag from the hydraulic conductivity k: C_d = phi_l^2 rho_l g / k (Eq. 4)")

} // namespace tfsph
