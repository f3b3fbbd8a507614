#pragma once
// Artificial stress of Gray, Monaghan & Swift (2001) with coefficients epsilon and n.

#include "models/soil/ArtificialStress.h"

namespace tfsph {

class MonaghanGrayArtificialStress final : public ArtificialStress {
public:
    explicit MonaghanGrayArtificialStress(const Dictionary& dict);
    ArtificialStressCoefficients coefficients() const override { return c_; }

private:
    ArtificialStressCoefficients c_;
};

} // namespace tfsph
