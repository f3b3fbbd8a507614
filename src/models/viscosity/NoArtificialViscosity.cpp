#include "models/viscosity/NoArtificialViscosity.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(ArtificialViscosity, NoArtificialViscosity, "none", "no artificial viscosity")

} // namespace tfsph
