#include "models/viscosity/MorrisLaminarViscosity.h"

#include "core/Registry.h"

namespace tfsph {

MorrisLaminarViscosity::MorrisLaminarViscosity(const Dictionary& dict)
    : nu_(dict.get<double>("nu", allowed::positive())) {}

TFSPH_REGISTER(LaminarViscosity, MorrisLaminarViscosity, "MorrisLaminar",
               "laminar viscosity, Morris, Fox & Zhu (1997)")

} // namespace tfsph
