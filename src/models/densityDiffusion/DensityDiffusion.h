#pragma once
// delta-SPH density diffusion (Molteni & Colagrossi 2009), added to the continuity equation:
//   drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,
//   psi_ij = 2 [(rho_j - rho_i) - rho^H_ji] (x_j - x_i) / r_ij^2,
// where rho^H_ji = rho0 g . (x_j - x_i) / c0^2 is the hydrostatic density difference that the
// Fourtakas et al. (2019) / Antuono et al. (2012) correction removes (zero for Molteni).
// Applied between particles of the same fluid phase only.

namespace tfsph {

class Dictionary;

struct DensityDiffusionCoefficients {
    double delta = 0.0;
    bool hydrostaticCorrection = false;
    bool active() const { return delta > 0.0; }
};

class DensityDiffusion {
public:
    static const char* category() { return "densityDiffusion"; }
    virtual ~DensityDiffusion() = default;
    virtual DensityDiffusionCoefficients coefficients() const = 0;
};

} // namespace tfsph
