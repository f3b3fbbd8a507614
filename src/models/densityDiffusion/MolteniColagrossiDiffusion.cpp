#include "models/densityDiffusion/MolteniColagrossiDiffusion.h"

#include "core/Registry.h"

namespace tfsph {

MolteniColagrossiDiffusion::MolteniColagrossiDiffusion(const Dictionary& dict)
    : delta_(dict.get<double>("delta", allowed::range(0.0, 1.0, true, false))) {}

TFSPH_REGISTER(DensityDiffusion, MolteniColagrossiDiffusion, "MolteniColagrossi",
               "delta-SPH, Molteni & Colagrossi (2009)")

} // namespace tfsph
