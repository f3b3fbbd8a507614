#include "models/soil/MonaghanGrayArtificialStress.h"

#include "core/Registry.h"

namespace tfsph {

MonaghanGrayArtificialStress::MonaghanGrayArtificialStress(const Dictionary& dict) {
    c_.epsilon = dict.get<double>("epsilon", allowed::range(0.0, 1.0, true, false));
    c_.exponent = dict.get<int>("exponent", allowed::atLeast(1));
}

TFSPH_REGISTER(ArtificialStress, MonaghanGrayArtificialStress, "MonaghanGray",
               "artificial stress of Gray, Monaghan & Swift (2001) against tensile instability")

} // namespace tfsph
