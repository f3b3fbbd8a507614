#include "boundaries/AdamiWall.h"

#include "core/Registry.h"

namespace tfsph {

AdamiWall::AdamiWall(const Dictionary& dict) {
    interaction_ = readWallInteraction(dict);
    interaction_.extrapolatePressure = true;
}

TFSPH_REGISTER(BoundaryCondition, AdamiWall, "adami",
               "wall particles carrying the fluid's extrapolated pressure, Adami et al. (2012)")

} // namespace tfsph
