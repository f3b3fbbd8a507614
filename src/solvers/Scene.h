#pragma once
// The scene: one solver for every case. It holds the named phases of constant/phaseProperties,
// each a particle set with its material (Material.h), the wall sets with their boundary
// conditions, one cell grid, one set of neighbour lists for every ordered pair of sets that a
// sum runs over (one skin, one rebuild rule), one clock and one time step: the smallest limit of
// any phase. The integrator advances every set together, so that every phase's rates are
// evaluated on the same state.

#include "io/Phases.h"
#include "io/shapes/Shape.h"
#include "models/integrators/Integrator.h"
#include "solvers/Interaction.h"
#include "solvers/Material.h"
#include "solvers/ParticleChecks.h"
#include "solvers/SceneSetup.h"
#include "solvers/Solver.h"

#include <memory>

namespace tfsph {

template <int D> class Scene final : public Solver, public IntegrationSystem<D> {
public:
    explicit Scene(const Case& c);
    ~Scene() override;

    double advance(double dtMax) override;
    void write(PvdCollection& pvd, double time, int index) const override;
    std::size_t particleCount() const override;
    std::vector<BlockCount> blocks() const override;
    std::vector<std::string> describe() const override;
    double estimatedTimeStep() const override;
    int rateEvaluationsPerStep() const override {
        return schemes_.integrator->rateEvaluationsPerStep();
    }
    void saveState(CheckpointWriter& out) const override;
    void loadState(CheckpointReader& in) override;
    std::string timeStepLimit() const override;

    std::vector<IntegratedSet<D>> integratedSets() override;
    void computeRates() override;
    double stableTimeStep() const override;
    void stateChanged() override;

    std::size_t phaseCount() const { return phases_.size(); }
    ParticleSet<D>& phase(std::size_t k = 0) { return phases_[k].set; }
    const ParticleSet<D>& phase(std::size_t k = 0) const { return phases_[k].set; }
    std::vector<ParticleSet<D>>& walls() { return walls_; }
    const std::vector<ParticleSet<D>>& walls() const { return walls_; }
    /// The boundary condition of wall set w.
    const BoundaryCondition& condition(std::size_t w) const { return *conditions_[w]; }
    const Grid<D>& grid() const { return grid_; }
    /// Time spent in each stage so far (neighbour lists, pair loops, integration, output).
    const PhaseTimes& phaseTimes() const { return times_; }
    /// Call after replacing or reordering particles from outside: the neighbour lists notice
    /// moved or removed phase particles by themselves, not reordered or replaced walls.
    void invalidateNeighbourLists() { lists_.invalidate(); }
    double h() const { return kernel_.h(); }
    double dx() const { return dx_; }
    double time() const { return time_; }
    /// Steps shorter than a phase's requested fixed time step because it exceeded the stable one.
    long reducedSteps() const { return reducedSteps_; }

private:
    struct Block {
        std::string name;
        std::size_t first, last; ///< particle range in its phase (before any sort)
    };
    struct ScenePhase {
        std::string name, materialName;
        ParticleSet<D> set;
        std::unique_ptr<Material<D>> material;
        std::vector<Block> blocks;
    };
    struct SceneInteraction {
        std::string name, type;
        std::size_t fluid, solid; ///< the phases it couples
        std::unique_ptr<Interaction<D>> model;
    };
    void readPhases(const Case& c);
    void readInteractions(const Case& c, const std::vector<PhaseDefinition>& definitions);
    void startInteractions();
    CoupledState<D> coupled(std::size_t k) const;
    std::vector<std::string> phaseNames() const;
    std::string actsOnList(const WallInteraction& wall) const;
    void buildParticles(const Case& c);
    void buildBlocks(const Dictionary& geometry, const ShapeContext& ctx);
    void buildWalls(const Dictionary& geometry, const Dictionary& bcs, const ShapeContext& ctx);
    PhaseState<D> state(std::size_t k) const;
    double requestedTimeStep() const;
    void reportReducedStep(double dt, double requested);
    void checkParticles() const;
    bool boundariesBeforeStep();
    template <class F> void forEachConditionStep(F&& f);
    void startConditions();
    void shiftParticles(double dt);
    void buildImages();
    void checkImagePlanes() const;
    bool coupledPhases(std::size_t a, std::size_t b) const;
    std::vector<ImageSource<D>> imagesOf(std::size_t k) const;
    void checkNoneBeyond(std::size_t condition, const ParticleSet<D>& phase) const;
    void remakeImages(double radius);
    void refreshImages();

    ParticleChecks checks_;
    VtkFormat vtkFormat_;
    CommonSchemes<D> schemes_;
    KernelTable kernel_;
    double dx_ = 0.0;
    Vec<D> gravity_ = Vec<D>::Zero();
    Grid<D> grid_;
    std::vector<ScenePhase> phases_;
    std::vector<SceneInteraction> interactions_;
    std::vector<ParticleSet<D>> walls_;
    std::vector<WallInteraction> wallInteraction_;
    std::vector<std::string> wallBcNames_;
    std::vector<std::unique_ptr<BoundaryCondition>> conditions_; ///< one per wall set
    /// The image particles of phase `phase` made by image condition `condition`.
    struct SceneImages {
        std::size_t condition, phase;
        ParticleSet<D> set;
        ImageMap<D> map;
    };
    std::vector<std::unique_ptr<BoundaryCondition>> imageConditions_;
    std::vector<std::string> imageNames_;
    std::vector<std::vector<bool>> imageActsOn_;
    std::vector<SceneImages> images_;
    /// Sets: the phases 0 .. P-1, then wall set w as P + w, then image set m as P + W + m.
    NeighbourLists<D> lists_;
    Index nextId_ = 0;
    double time_ = 0.0, lastDt_ = 0.0;
    long reducedSteps_ = 0;
    long steps_ = 0; ///< steps of this run (the stage timers' report)
    long step_ = 0;  ///< steps since t = 0 (restart continues it): the interactions' schedule
    mutable PhaseTimes times_;
};

} // namespace tfsph
