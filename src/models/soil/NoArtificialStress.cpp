#include "models/soil/NoArtificialStress.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(ArtificialStress, NoArtificialStress, "none", "no artificial stress")

} // namespace tfsph
