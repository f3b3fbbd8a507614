#include "models/shifting/NoShifting.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(Shifting, NoShifting, "none", "no particle shifting")

} // namespace tfsph
