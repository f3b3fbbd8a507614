#include "boundaries/AdamiWall.h"

#include "core/Registry.h"

namespace tfsph {

AdamiWall::AdamiWall(const Dictionary& dict) {
    interaction_.clampDensity = dict.get<bool>("clampDensity");
    interaction_.noSlip = dict.get<bool>("noSlip");
    interaction_.extrapolatePressure = true;
    interaction_.friction =
        Registry<WallFriction>::instance().create(dict.sub("wallFriction"))->coefficients();
}

TFSPH_REGISTER(BoundaryCondition, AdamiWall, "adami",
               "wall particles carrying the fluid's extrapolated pressure, Adami et al. (2012)")

} // namespace tfsph
