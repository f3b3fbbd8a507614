#include "models/densityDiffusion/NoDensityDiffusion.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(DensityDiffusion, NoDensityDiffusion, "none", "no density diffusion")

} // namespace tfsph
