#include "models/dilatancy/NoDilatancy.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(Dilatancy, NoDilatancy, "none", "no dilatancy closure: phi_s constant, psi = 0")

} // namespace tfsph
