#pragma once
// Drucker-Prager with the non-associated flow rule (seed paper Eqs. 16-17): the plastic
// potential g = sqrt(J2) + 3 sin(psi) I1 dilates only through the dilatancy angle: the law's own
// dilatancyAngle plus, where potentialFromClosure is set (the seed paper's choice), the closure's
// psi of Eq. 8; with both zero, plastic flow is isochoric.

#include "models/soil/DruckerPrager.h"

namespace tfsph {

class DruckerPragerNonAssociated final : public DruckerPrager {
public:
    /// Reads dilatancyAngle [deg] and potentialFromClosure besides the Drucker-Prager keys.
    explicit DruckerPragerNonAssociated(const Dictionary& dict);

protected:
    double potentialSlope(double psi) const override;
    std::string flowRule() const override;

private:
    double dilatancy_;
    bool fromClosure_;
};

} // namespace tfsph
