#pragma once
// An interaction between two phases of a scene (constant/phaseProperties interactions.<name>):
// the physics that couples them, such as the two-fluid water-soil mixture (seed paper Eqs. 4,
// 18-24). It adds its fields to both phases and the walls, starts them once the materials have
// started, adds its rates after the materials' own and gives its time-step limit. The scene
// calls it once per stage, never per pair; an interaction from a plugin registers like any
// model (TFSPH_REGISTER_DIM(Interaction, ...)).

#include "solvers/Material.h"

#include <string>
#include <vector>

namespace tfsph {

/// The two phases of an interaction and what its sums run against, for one stage of one step.
template <int D> struct CoupledState {
    ParticleSet<D>& fluid; ///< the first phase of the interaction (water)
    ParticleSet<D>& solid; ///< the second phase (soil)
    std::vector<ParticleSet<D>>& walls;
    const std::vector<WallInteraction>& wallInteraction; ///< with the phases each acts on
    const NeighbourLists<D>& lists;
    std::size_t fluidSet, solidSet; ///< the phases' sets in `lists` (and their phase indices)
    std::size_t firstWall;          ///< wall set w is set firstWall + w of `lists`
    PhaseTimes& times;
    /// The phases' image sets (mirrors), with their parents' indices ("imageParent"); the lists
    /// hold (other phase <- images) and (wall set <- images) for them.
    std::vector<ImageSource<D>> fluidImages, solidImages;
};

template <int D> class Interaction {
public:
    static const char* category() { return "interaction"; }
    virtual ~Interaction() = default;

    /// Reads the interaction's schemes (system/sphSchemes interactions.<name>) and checks that
    /// the materials of its phases are what it couples (`fluidName`, `solidName` for messages).
    virtual void configure(const Dictionary& schemes, const SceneFacts<D>& scene,
                           Material<D>& fluid, const std::string& fluidName, Material<D>& solid,
                           const std::string& solidName) = 0;
    /// The fields it adds to each phase and to every wall set (core/Field.h).
    virtual std::vector<FieldSpec> fluidFields() const = 0;
    virtual std::vector<FieldSpec> solidFields() const = 0;
    virtual std::vector<FieldSpec> wallFields() const = 0;
    /// Every material has started its phase: the interaction's initial state.
    virtual void start(CoupledState<D>& s) = 0;
    /// Before step `step` (0, 1, ...): state that changes once per step (a reinitialisation).
    virtual void beforeStep(CoupledState<D>& s, long step) = 0;
    /// After positions or densities changed, before the materials' own state change.
    virtual void stateChanged(CoupledState<D>& s) = 0;
    /// Adds its rates (accelerations, rates of its integrated fields) to those the materials
    /// computed at the current state.
    virtual void addRates(CoupledState<D>& s) = 0;
    /// The largest stable step for the rates last added, and its estimate before the run.
    virtual double stableTimeStep(const CoupledState<D>& s) const = 0;
    virtual double estimatedTimeStep() const = 0;
    /// Lines of the scene report for interaction `name`: its models and terms.
    virtual std::vector<std::string> describe(const std::string& name) const = 0;
    /// State outside the particle fields that outlives a step, as records under `prefix`.
    virtual void saveState(CheckpointWriter&, const std::string&) const {}
    virtual void loadState(CheckpointReader&, const std::string&) {}
};

} // namespace tfsph
