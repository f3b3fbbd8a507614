#pragma once
// delta-SPH term of Molteni & Colagrossi (2009), without hydrostatic correction.

#include "models/densityDiffusion/DensityDiffusion.h"

namespace tfsph {

class MolteniColagrossiDiffusion final : public DensityDiffusion {
public:
    explicit MolteniColagrossiDiffusion(const Dictionary& dict);
    DensityDiffusionCoefficients coefficients() const override { return {delta_, false}; }

private:
    double delta_;
};

} // namespace tfsph
