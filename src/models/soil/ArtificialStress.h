#pragma once
// Artificial stress against the tensile instability of SPH (Monaghan 2000; Gray, Monaghan &
// Swift 2001): each particle carries R = -epsilon sigma'/rho^2 on its tensile principal
// stresses, and a pair adds (R_i + R_j) f^n to the momentum sum, f = W(r) / W(dx). A model
// supplies the coefficients; the soil pair loop evaluates the term.

namespace tfsph {

class Dictionary;

struct ArtificialStressCoefficients {
    double epsilon = 0.0; ///< fraction of the tensile stress [-]
    int exponent = 4;     ///< n of f^n
    bool active() const { return epsilon > 0.0; }
};

class ArtificialStress {
public:
    static const char* category() { return "artificialStress"; }
    virtual ~ArtificialStress() = default;
    virtual ArtificialStressCoefficients coefficients() const = 0;
};

} // namespace tfsph
