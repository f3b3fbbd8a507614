#pragma once
// No artificial viscosity: the fused pair loop is instantiated without the term.

#include "models/viscosity/ArtificialViscosity.h"

namespace tfsph {

class NoArtificialViscosity final : public ArtificialViscosity {
public:
    explicit NoArtificialViscosity(const Dictionary&) {}
    ArtificialViscosityCoefficients coefficients() const override { return {}; }
};

} // namespace tfsph
