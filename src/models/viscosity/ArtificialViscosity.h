#pragma once
// Artificial viscosity of the Monaghan form (Monaghan 1992), the seed paper's Pi_ab in
// Eq. (18): Pi_ab = (-alpha cbar mu_ab + beta mu_ab^2) / rhobar for v_ab . x_ab < 0,
// mu_ab = h v_ab . x_ab / (r^2 + 0.01 h^2). A model supplies the coefficients; the fused pair
// loop evaluates the term.

namespace tfsph {

class Dictionary;

struct ArtificialViscosityCoefficients {
    double alpha = 0.0;
    double beta = 0.0;
    bool walls = true; ///< also between the phase and wall particles
    bool active() const { return alpha > 0.0 || beta > 0.0; }
};

class ArtificialViscosity {
public:
    static const char* category() { return "artificialViscosity"; }
    virtual ~ArtificialViscosity() = default;
    virtual ArtificialViscosityCoefficients coefficients() const = 0;
};

} // namespace tfsph
