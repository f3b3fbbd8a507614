#pragma once
// No artificial stress.

#include "models/soil/ArtificialStress.h"

namespace tfsph {

class NoArtificialStress final : public ArtificialStress {
public:
    explicit NoArtificialStress(const Dictionary&) {}
    ArtificialStressCoefficients coefficients() const override { return {}; }
};

} // namespace tfsph
