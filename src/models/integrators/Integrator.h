#pragma once
// Time integrators. A solver exposes its state as an IntegrationSystem: the particle sets with
// their "velocity", "density", "acceleration" and "densityRate" fields (plus any further
// scalar fields with their rates, such as the soil stress), a way to evaluate the rates at the
// current state, and the stable time step for them.

#include "core/ParticleSet.h"

#include <string>
#include <vector>

namespace tfsph {

class CheckpointReader;
class CheckpointWriter;
class Dictionary;

template <int D> struct IntegratedSet {
    ParticleSet<D>* set;
    bool moving; ///< false for fixed walls: only their density is integrated
    /// Further scalar fields integrated like density, each field `f` by its rate `f + "Rate"`.
    std::vector<std::string> scalars = {};
};

inline std::string rateName(const std::string& field) {
    return field + "Rate";
}

template <int D> class IntegrationSystem {
public:
    virtual ~IntegrationSystem() = default;
    virtual std::vector<IntegratedSet<D>> integratedSets() = 0;
    /// Evaluates "acceleration" and "densityRate" of every set at the current state.
    virtual void computeRates() = 0;
    /// The largest stable time step for the rates last computed.
    virtual double stableTimeStep() const = 0;
    /// Called after positions or densities changed (periodic wrap, EOS, wall clamps).
    virtual void stateChanged() = 0;
};

template <int D> class Integrator {
public:
    static const char* category() { return "timeIntegration"; }
    virtual ~Integrator() = default;
    /// Adds the fields the scheme keeps between steps.
    virtual void prepare(IntegrationSystem<D>& system) = 0;
    /// Rate evaluations (pair-loop passes) per step, for cost estimates.
    virtual int rateEvaluationsPerStep() const = 0;
    /// Advances one step of at most `dtMax`; returns the step taken.
    virtual double advance(IntegrationSystem<D>& system, double dtMax) = 0;
    /// State the scheme keeps outside the particle fields (a step counter) for checkpoints; a
    /// scheme whose state lives in particle fields only (Symplectic) has nothing to add.
    virtual void saveState(CheckpointWriter&) const {}
    virtual void loadState(CheckpointReader&) {}
};

} // namespace tfsph
