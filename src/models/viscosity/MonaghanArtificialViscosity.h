#pragma once
// Monaghan (1992) artificial viscosity with coefficients alpha (linear) and beta (quadratic).

#include "models/viscosity/ArtificialViscosity.h"

namespace tfsph {

class MonaghanArtificialViscosity final : public ArtificialViscosity {
public:
    explicit MonaghanArtificialViscosity(const Dictionary& dict);
    ArtificialViscosityCoefficients coefficients() const override { return c_; }

private:
    ArtificialViscosityCoefficients c_;
};

} // namespace tfsph
