#include "models/densityDiffusion/FourtakasDiffusion.h"

#include "core/Registry.h"

namespace tfsph {

FourtakasDiffusion::FourtakasDiffusion(const Dictionary& dict)
    : delta_(dict.get<double>("delta", allowed::range(0.0, 1.0, true, false))) {}

TFSPH_REGISTER(DensityDiffusion, FourtakasDiffusion, "Fourtakas",
               "delta-SPH with hydrostatic correction, Fourtakas et al. (2019)")

} // namespace tfsph
