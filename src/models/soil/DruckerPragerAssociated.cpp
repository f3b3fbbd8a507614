#include "models/soil/DruckerPragerAssociated.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(SoilLaw, DruckerPragerAssociated, "DruckerPragerAssociated",
               "elastic-perfectly plastic Drucker-Prager, associated flow (Eqs. 14-15)")

} // namespace tfsph
