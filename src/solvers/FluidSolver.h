#pragma once
// Weakly compressible single-phase fluid (the seed paper's water phase, Eqs. 9 and 18 without
// the soil terms): continuity with delta-SPH diffusion, momentum with pressure, artificial and
// laminar viscosity and gravity, dynamic wall particles, periodic axes. Pair loops gather per
// particle (no atomics), instantiated for the active terms (a scene pays only for what it
// enables).

#include "boundaries/BoundaryCondition.h"
#include "core/CellList.h"
#include "io/Phases.h"
#include "io/shapes/Shape.h"
#include "models/densityDiffusion/DensityDiffusion.h"
#include "models/eos/EquationOfState.h"
#include "models/integrators/Integrator.h"
#include "models/kernels/KernelTable.h"
#include "models/viscosity/ArtificialViscosity.h"
#include "solvers/NeighbourLists.h"
#include "solvers/PairLoop.h"
#include "solvers/ParticleChecks.h"
#include "solvers/PhaseTimes.h"
#include "solvers/SceneSetup.h"
#include "solvers/Solver.h"

namespace tfsph {

template <int D> class FluidSolver final : public Solver, public IntegrationSystem<D> {
public:
    FluidSolver(const Case& c, const PhaseDefinition& phase);
    ~FluidSolver() override;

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

    ParticleSet<D>& fluid() { return fluid_; }
    const ParticleSet<D>& fluid() const { return fluid_; }
    std::vector<ParticleSet<D>>& walls() { return walls_; }
    const Grid<D>& grid() const { return grid_; }
    /// Time spent in each phase so far (neighbour search, pair loops, integration, output).
    const PhaseTimes& phaseTimes() const { return times_; }
    /// Call after replacing or reordering particles from outside (a restart): the neighbour
    /// lists notice moved fluid particles by themselves, not reordered or replaced walls.
    void invalidateNeighbourLists() { lists_.invalidate(); }
    double h() const { return kernel_.h(); }
    double dx() const { return dx_; }

private:
    void readPhase(const Dictionary& water);
    void readSchemes(const Dictionary& schemes, const Dictionary& phaseSchemes);
    struct FluidBlock {
        std::string name;
        std::size_t first, last; ///< particle range in the fluid set (before any sort)
        bool hydrostatic;
    };
    void buildParticles(const Dictionary& geometry, const Dictionary& bcs);
    std::vector<FluidBlock> buildFluidBlocks(const Dictionary& geometry, const ShapeContext& ctx);
    void buildWalls(const Dictionary& geometry, const Dictionary& bcs, const ShapeContext& ctx);
    void initialiseDensityAndMass(const std::vector<FluidBlock>& blocks);
    void addFields(ParticleSet<D>& set);
    void copyPairFields(const ParticleSet<D>& set, const char* lamVelocity, PairFields<D>& out);
    PairConstants<D> pairConstants() const;
    template <bool AV, bool LAM, bool DIFF> void fluidRates();
    template <bool AV, bool LAM, bool DIFF>
    void fluidParticleRates(std::size_t i, const PairConstants<D>& k, FluidSums<D>& sums) const;
    void wallRates(std::size_t w);
    void evaluateEos(ParticleSet<D>& set) const;
    void checkParticles() const;

    std::string phaseName_;
    ParticleChecks checks_;
    CommonSchemes<D> schemes_;
    std::string eosName_, avName_, viscName_, diffName_;
    KernelTable kernel_;
    std::unique_ptr<EquationOfState> eos_;
    ArtificialViscosityCoefficients av_;
    DensityDiffusionCoefficients diffusion_;
    double nu_ = 0.0;
    double dx_ = 0.0;
    Vec<D> gravity_ = Vec<D>::Zero();

    Grid<D> grid_;
    ParticleSet<D> fluid_;
    std::vector<ParticleSet<D>> walls_;
    std::vector<FluidBlock> fluidBlocks_;
    std::vector<WallInteraction> wallInteraction_;
    std::vector<std::string> wallBcNames_;
    Index nextId_ = 0;
    std::vector<double> maxMu_; ///< per fluid particle: max |h v.x/(r^2+eta^2)|, for the CFL
    /// Sets: 0 the fluid, 1 + w wall set w; pairs (0, 0), (0, 1 + w) and (1 + w, 0).
    NeighbourLists<D> lists_;
    PairFields<D> fluidPair_; ///< the pair loops' copies, refreshed at every rate evaluation
    std::vector<PairFields<D>> wallPair_;
    mutable PhaseTimes times_;
    long steps_ = 0;
};

} // namespace tfsph
