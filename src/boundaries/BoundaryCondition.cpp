#include "boundaries/BoundaryCondition.h"

#include "core/Dictionary.h"
#include "core/Registry.h"

namespace tfsph {

WallInteraction readWallInteraction(const Dictionary& dict) {
    WallInteraction out;
    out.clampDensity = dict.get<bool>("clampDensity");
    out.noSlip = dict.get<bool>("noSlip");
    out.friction =
        Registry<WallFriction>::instance().create(dict.sub("wallFriction"))->coefficients();
    return out;
}

} // namespace tfsph
