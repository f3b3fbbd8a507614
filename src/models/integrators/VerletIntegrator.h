#pragma once
// Verlet scheme of Monaghan (1989) as used by DualSPHysics: one rate evaluation per step,
// v^{n+1} = v^{n-1} + 2 dt a^n, x^{n+1} = x^n + dt v^n + dt^2 a^n / 2,
// rho^{n+1} = rho^{n-1} + 2 dt drho^n, with an Euler step every `eulerEvery` steps to
// decouple the odd and even sequences (the first step is one of them).

#include "models/integrators/Integrator.h"

namespace tfsph {

template <int D> class VerletIntegrator final : public Integrator<D> {
public:
    explicit VerletIntegrator(const Dictionary& dict);
    void prepare(IntegrationSystem<D>& system) override;
    int rateEvaluationsPerStep() const override { return 1; }
    double advance(IntegrationSystem<D>& system, double dtMax) override;
    void saveState(CheckpointWriter& out) const override;
    void loadState(CheckpointReader& in) override;

private:
    int eulerEvery_;
    long step_ = 0;
};

} // namespace tfsph
