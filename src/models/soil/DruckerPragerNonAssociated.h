#pragma once
// Drucker-Prager with a non-associated flow rule: the plastic potential g = sqrt(J2) + beta I1
// dilates only through the dilatancy angle psi, the law's own dilatancyAngle plus the closure's
// (Eq. 8); with both zero, plastic flow is isochoric. The slope beta is
// - criticalState (the default): beta = tan(psi) / 6, so that the plastic dilation rate is
//   Eq. 7's, tr(eps dot^p) = tan(psi) |gamma dot^p| with |gamma dot| = sqrt(J2) of the strain
//   rate: lambda dg/dsigma has the trace 3 beta lambda and a deviator whose sqrt(J2) is
//   lambda / 2 (docs/validation.md derives it). A dense skeleton dilates and a loose one
//   compacts towards phi_eq at the closure's own rate, and stops there (psi = 0).
// - seedPaperEq16: beta = 3 sin(psi), the seed paper's Eqs. 16-17 as printed, for comparison:
//   it dilates at 18 cos(psi) times Eq. 7's rate.

#include "models/soil/DruckerPrager.h"

namespace tfsph {

class DruckerPragerNonAssociated final : public DruckerPrager {
public:
    /// Reads dilatancyAngle [deg] and plasticPotential besides the Drucker-Prager keys.
    explicit DruckerPragerNonAssociated(const Dictionary& dict);
    bool takesDilatancy() const override { return true; }

protected:
    double potentialSlope(double psi) const override;
    std::string flowRule() const override;

private:
    double dilatancy_;
    bool seedPaperEq16_;
};

} // namespace tfsph
