#pragma once
// Symplectic position-Verlet predictor-corrector (Leimkuhler et al. 1996, as in
// DualSPHysics): second order, time-reversible, two rate evaluations per step; the density is
// corrected with rho^{n+1} = rho^n (2 - eps) / (2 + eps), eps = -(drho/dt / rho)^{n+1/2} dt.

#include "models/integrators/Integrator.h"

namespace tfsph {

template <int D> class SymplecticIntegrator final : public Integrator<D> {
public:
    explicit SymplecticIntegrator(const Dictionary&) {}
    void prepare(IntegrationSystem<D>& system) override;
    int rateEvaluationsPerStep() const override { return 2; }
    double advance(IntegrationSystem<D>& system, double dtMax) override;
};

} // namespace tfsph
