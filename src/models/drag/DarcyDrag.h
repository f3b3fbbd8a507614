#pragma once
// Darcy's law with a hydraulic conductivity k [m/s] (seed paper Table 1, Wang et al. 2017b):
// the Darcy flux phi_l (v_l - v_s) = k i under the hydraulic gradient i = -grad(p)/(rho~_l g)
// balances phi_l grad(p) = -C_d (v_l - v_s), so C_d = phi_l^2 rho~_l g / k. k is defined for
// the standard gravity g_ref (referenceGravity), not for the scene's: a gravity-free scene keeps
// its drag.

#include "models/drag/DragLaw.h"

namespace tfsph {

class DarcyDrag final : public DragLaw {
public:
    /// Reads hydraulicConductivity k [m/s] and referenceGravity [m/s^2].
    explicit DarcyDrag(const Dictionary& dict);
    void coefficients(const double* liquidFraction, const double* intrinsicDensity, double* out,
                      std::size_t n) const override;
    std::string describe() const override;

private:
    double conductivity_, gravity_;
};

} // namespace tfsph
