#include "models/viscosity/NoLaminarViscosity.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(LaminarViscosity, NoLaminarViscosity, "none", "inviscid")

} // namespace tfsph
