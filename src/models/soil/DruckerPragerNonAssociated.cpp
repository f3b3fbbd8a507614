#include "models/soil/DruckerPragerNonAssociated.h"

#include "core/Registry.h"

#include <cmath>

namespace tfsph {

DruckerPragerNonAssociated::DruckerPragerNonAssociated(const Dictionary& dict)
    : DruckerPrager(dict),
      dilatancy_(dict.get<double>("dilatancyAngle", allowed::range(-45.0, 45.0, false, false)) *
                 M_PI / 180.0),
      seedPaperEq16_(dict.get<std::string>("plasticPotential",
                                           allowed::oneOf({"criticalState", "seedPaperEq16"})) ==
                     "seedPaperEq16") {
    if (dict.has("potentialFromClosure"))
        dict.fail("potentialFromClosure",
                  "removed: the closure's psi is always in the potential (otherwise phi_s would "
                  "not move towards phi_eq); plasticPotential selects its slope: criticalState "
                  "(tan(psi) / 6, Eq. 7) or seedPaperEq16 (3 sin psi)");
}

double DruckerPragerNonAssociated::potentialSlope(double psi) const {
    const double angle = dilatancy_ + psi;
    return seedPaperEq16_ ? 3.0 * std::sin(angle)  // Eq. 16
                          : std::tan(angle) / 6.0; // Eq. 7's dilation rate
}

std::string DruckerPragerNonAssociated::flowRule() const {
    return fmt::format("non-associated, {} potential (dilatancy angle {:.4g} deg + the closure's "
                       "psi)",
                       seedPaperEq16_ ? "seedPaperEq16" : "criticalState",
                       dilatancy_ * 180.0 / M_PI);
}

TFSPH_REGISTER(SoilLaw, DruckerPragerNonAssociated, "DruckerPragerNonAssociated",
               "elastic-perfectly plastic Drucker-Prager, non-associated flow (Eqs. 7, 16-17)")

} // namespace tfsph
