#include "boundaries/DynamicBoundary.h"

#include "core/Registry.h"

namespace tfsph {

DynamicBoundary::DynamicBoundary(const Dictionary& dict) {
    interaction_ = readWallInteraction(dict);
}

TFSPH_REGISTER(BoundaryCondition, DynamicBoundary, "dynamic",
               "dynamic boundary particles, Crespo et al. (2007)")

} // namespace tfsph
