#include "models/wallFriction/NoWallFriction.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(WallFriction, NoWallFriction, "none",
               "the soil's stress extrapolated onto the wall (no-slip or free slip)")

} // namespace tfsph
