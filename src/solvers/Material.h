#pragma once
// The material of a phase (constant/phaseProperties phases.<name>.material): what its particles
// are and the physics among them and against the walls: water is `weaklyCompressible` (Eqs. 9,
// 18), soil `elastoPlastic` (Eqs. 10-17, 22). The scene (Scene.h) owns the particles, the wall
// sets, the grid, the neighbour lists, the clock and the integrator; a material adds its fields
// to its phase and to the walls, starts its blocks, evaluates its rates over the scene's lists
// and gives its time-step limit. The scene calls it once per phase and stage, never per particle
// or pair; a material from a plugin registers like any model (TFSPH_REGISTER_DIM(Material, ...)).

#include "boundaries/BoundaryCondition.h"
#include "core/CellList.h"
#include "core/Dictionary.h"
#include "core/Field.h"
#include "core/ParticleSet.h"
#include "models/kernels/KernelTable.h"
#include "solvers/NeighbourLists.h"
#include "solvers/PhaseTimes.h"

#include <string>
#include <vector>

namespace tfsph {

class CheckpointReader;
class CheckpointWriter;

/// The fixed facts of a scene that a material reads once, after the scene has built them.
template <int D> struct SceneFacts {
    const KernelTable* kernel;
    const Grid<D>* grid;
    Vec<D> gravity;
    double dx, cfl;
};

/// Image particles of a phase (a mirror, BoundaryCondition::images): a set holding every field
/// of the phase, set `list` of the scene's lists, that the phase's own pair terms and its wall
/// sets' sums run over besides the phase itself.
template <int D> struct ImageSource {
    const ParticleSet<D>* set;
    std::size_t list;
    /// The map's R: an image's vector is R times its parent's (a field the set does not hold).
    Eigen::Matrix<double, D, D> rotation = Eigen::Matrix<double, D, D>::Identity();
};

/// One phase and what its sums run against, for one stage of one step.
template <int D> struct PhaseState {
    ParticleSet<D>& set;
    std::vector<ParticleSet<D>>& walls;
    const std::vector<WallInteraction>& wallInteraction;
    const NeighbourLists<D>& lists;
    std::size_t self;      ///< the phase's set in `lists`
    std::size_t firstWall; ///< wall set w is set firstWall + w of `lists`
    PhaseTimes& times;
    double time;   ///< the scene's clock [s]
    double lastDt; ///< the step before this one [s] (the estimate before the first step)
    std::vector<ImageSource<D>> images; ///< the phase's image sets
};

template <int D> class Material {
public:
    static const char* category() { return "material"; }
    virtual ~Material() = default;

    /// Reads the phase's own schemes (system/sphSchemes phases.<name>, with the defaults of the
    /// material) once the scene's kernel, grid and spacing exist.
    virtual void configure(const Dictionary& schemes, const SceneFacts<D>& scene) = 0;
    /// The fields of the phase and those every wall set carries for it, each declared once
    /// with its unit and whether it is integrated, checkpointed and written (core/Field.h).
    /// The integrator advances "density" and the positions and velocities itself; the other
    /// integrated fields by their rates.
    virtual std::vector<FieldSpec> fields() const = 0;
    virtual std::vector<FieldSpec> wallFields() const = 0;
    /// A geometry block of this phase became particles [first, last) of the phase: reads the
    /// block's keys of this material (initial stress, hydrostatic start, ...).
    virtual void startBlock(ParticleSet<D>& phase, const Dictionary& block, std::size_t first,
                            std::size_t last) = 0;
    /// Every block and wall set exists: initial densities and masses.
    virtual void start(ParticleSet<D>& phase, std::vector<ParticleSet<D>>& walls) = 0;

    /// The phase is the skeleton of a mixture, immersed in a pore fluid of intrinsic density
    /// `fluidDensity` [kg/m^3] and bulk modulus `fluidModulus` [Pa] (rho0 c0^2 of a weakly
    /// compressible water): what stands for its weight at rest (a geostatic start, the stress
    /// extrapolated onto walls) is the submerged weight. Called before any block starts.
    virtual void immerse(double /*fluidDensity*/, double /*fluidModulus*/) {}

    /// Whether the walls' density evolves by the continuity equation of this phase.
    virtual bool integratesWallDensity() const = 0;

    /// After positions or densities changed: the per-particle state (EOS, plastic return).
    virtual void stateChanged(PhaseState<D>& s) = 0;
    /// "acceleration", "densityRate" and the rates of integratedScalars() at the current state.
    virtual void computeRates(PhaseState<D>& s) = 0;
    /// After every phase's rates and every interaction's: the forces that the particle's whole
    /// acceleration bounds (a wall's static friction) act on it.
    virtual void constrainRates(PhaseState<D>& /*s*/) {}
    /// Whether the phase shifts its particles after each step (a shifting model), and the
    /// shift itself after a step of dt, on lists and images that hold the phase as it now is.
    virtual bool shifts() const { return false; }
    virtual void shift(PhaseState<D>& /*s*/, double /*dt*/) {}
    /// The largest stable step for the rates last computed, and its estimate before the run.
    virtual double stableTimeStep(const PhaseState<D>& s) const = 0;
    virtual double estimatedTimeStep() const = 0;
    /// A fixed time step the phase asks for (0: adaptive), and the key that asks for it.
    virtual double requestedTimeStep() const { return 0.0; }
    /// The reference density rho0 (the collapse check's scale) and the sound speed in the step
    /// limit, for messages.
    virtual double referenceDensity() const = 0;
    virtual double soundSpeed() const = 0;

    /// Lines of the scene report for phase `name`: its models and active terms.
    virtual std::vector<std::string> describe(const std::string& name) const = 0;
    /// For a collapsed time step: the particles that limit it.
    virtual std::string timeStepLimit(const ParticleSet<D>& phase) const = 0;
    /// State outside the particle fields that outlives a step, as records under `prefix`.
    virtual void saveState(CheckpointWriter&, const std::string&) const {}
    virtual void loadState(CheckpointReader&, const std::string&) {}
};

} // namespace tfsph
