#include "models/soil/DruckerPragerNonAssociated.h"

#include "core/Registry.h"

#include <cmath>

namespace tfsph {

DruckerPragerNonAssociated::DruckerPragerNonAssociated(const Dictionary& dict)
    : DruckerPrager(dict),
      dilatancy_(dict.get<double>("dilatancyAngle", allowed::range(-45.0, 45.0, false, false)) *
                 M_PI / 180.0),
      fromClosure_(dict.get<bool>("potentialFromClosure")) {}

double DruckerPragerNonAssociated::potentialSlope(double psi) const {
    return 3.0 * std::sin(dilatancy_ + (fromClosure_ ? psi : 0.0));
}

std::string DruckerPragerNonAssociated::flowRule() const {
    return fmt::format("non-associated (dilatancy angle {:.4g} deg{})", dilatancy_ * 180.0 / M_PI,
                       fromClosure_ ? " + the closure's psi" : "");
}

TFSPH_REGISTER(SoilLaw, DruckerPragerNonAssociated, "DruckerPragerNonAssociated",
               "elastic-perfectly plastic Drucker-Prager, non-associated flow (Eqs. 16-17)")

} // namespace tfsph
