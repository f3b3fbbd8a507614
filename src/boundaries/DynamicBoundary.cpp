#include "boundaries/DynamicBoundary.h"

#include "core/Registry.h"

namespace tfsph {

DynamicBoundary::DynamicBoundary(const Dictionary& dict) {
    interaction_.clampDensity = dict.get<bool>("clampDensity");
    interaction_.noSlip = dict.get<bool>("noSlip");
    interaction_.friction =
        Registry<WallFriction>::instance().create(dict.sub("wallFriction"))->coefficients();
}

TFSPH_REGISTER(BoundaryCondition, DynamicBoundary, "dynamic",
               "dynamic boundary particles, Crespo et al. (2007)")

} // namespace tfsph
