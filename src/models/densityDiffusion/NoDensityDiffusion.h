#pragma once
// No density diffusion: the continuity equation alone.

#include "models/densityDiffusion/DensityDiffusion.h"

namespace tfsph {

class NoDensityDiffusion final : public DensityDiffusion {
public:
    explicit NoDensityDiffusion(const Dictionary&) {}
    DensityDiffusionCoefficients coefficients() const override { return {}; }
};

} // namespace tfsph
