#pragma once
// A solver assembled from a case: advances the particles and writes them. The interface hides
// the dimension so that applications stay thin.

#include "io/Case.h"

#include <memory>
#include <string>
#include <vector>

namespace tfsph {

class CheckpointReader;
class CheckpointWriter;
class PvdCollection;

struct BlockCount {
    std::string name, kind; ///< kind: the phase ("water") or "wall"
    std::size_t particles;
};

class Solver {
public:
    virtual ~Solver() = default;
    /// Advances one time step of at most dtMax [s]; returns the step taken.
    virtual double advance(double dtMax) = 0;
    /// Writes every set as .vtp under the collection's directory and lists them in the .pvd.
    virtual void write(PvdCollection& pvd, double time, int index) const = 0;
    virtual std::size_t particleCount() const = 0;
    virtual std::vector<BlockCount> blocks() const = 0;
    /// Lines describing the scene: phases, models, active terms, h, dx.
    virtual std::vector<std::string> describe() const = 0;
    /// Estimated stable time step of the initial state, from c0, gravity and viscosity.
    virtual double estimatedTimeStep() const = 0;
    /// Pair-loop passes per time step (2 for the symplectic scheme).
    virtual int rateEvaluationsPerStep() const = 0;

    /// Everything a bitwise-identical continuation needs (docs/architecture.md, "Checkpoint/
    /// restart and diagnosis"): every particle set with `out.set(s)` (ids and all fields; the
    /// count may have changed since the start) and every other piece of state that outlives a
    /// step (next id, integrator state) as named records.
    virtual void saveState(CheckpointWriter& out) const = 0;
    /// Restores what saveState wrote into a solver freshly built from the same case.
    virtual void loadState(CheckpointReader& in) = 0;
    /// For a collapsed time step: the particles that limit it, named as in the run's errors.
    virtual std::string timeStepLimit() const = 0;
};

/// Builds the solver for the case's dimension; reads every dictionary key it needs.
std::unique_ptr<Solver> makeSolver(const Case& c);

} // namespace tfsph
