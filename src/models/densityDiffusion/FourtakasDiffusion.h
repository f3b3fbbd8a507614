#pragma once
// delta-SPH with the hydrostatic correction of Fourtakas et al. (2019, Comput. Fluids 190),
// following Antuono et al. (2012): the hydrostatic part of the density difference is removed
// so that a fluid at rest is not diffused towards uniform density.

#include "models/densityDiffusion/DensityDiffusion.h"

namespace tfsph {

class FourtakasDiffusion final : public DensityDiffusion {
public:
    explicit FourtakasDiffusion(const Dictionary& dict);
    DensityDiffusionCoefficients coefficients() const override { return {delta_, true}; }

private:
    double delta_;
};

} // namespace tfsph
