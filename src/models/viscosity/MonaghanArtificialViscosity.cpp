#include "models/viscosity/MonaghanArtificialViscosity.h"

#include "core/Registry.h"

namespace tfsph {

MonaghanArtificialViscosity::MonaghanArtificialViscosity(const Dictionary& dict) {
    c_.alpha = dict.get<double>("alpha", allowed::range(0.0, 10.0, false, false));
    c_.beta = dict.get<double>("beta", allowed::range(0.0, 10.0, false, false));
    c_.walls = dict.get<bool>("walls");
}

TFSPH_REGISTER(ArtificialViscosity, MonaghanArtificialViscosity, "Monaghan",
               "Monaghan (1992) artificial viscosity, seed paper Eq. 18")

} // namespace tfsph
