#pragma once
// Dry soil as an elasto-plastic continuum (the seed paper's solid phase without water: Eq. 22
// first sum, Eqs. 10-17 and 27-28; Bui et al. 2008): continuity, momentum with the stress
// divergence, the Jaumann stress rate of a registered soil law with its plastic return, an
// optional dilatancy closure (Eqs. 7-8), artificial viscosity and artificial stress, gravity and
// dynamic wall particles. No water arrays and no water loops: a soil-only scene pays only for
// the soil.

#include "boundaries/BoundaryCondition.h"
#include "core/CellList.h"
#include "io/Phases.h"
#include "io/shapes/Shape.h"
#include "models/densityDiffusion/DensityDiffusion.h"
#include "models/dilatancy/Dilatancy.h"
#include "models/integrators/Integrator.h"
#include "models/kernels/KernelTable.h"
#include "models/soil/ArtificialStress.h"
#include "models/soil/SoilLaw.h"
#include "models/viscosity/ArtificialViscosity.h"
#include "solvers/NeighbourLists.h"
#include "solvers/ParticleChecks.h"
#include "solvers/PhaseTimes.h"
#include "solvers/SceneSetup.h"
#include "solvers/Solver.h"

#include <array>

namespace tfsph {

/// Names of the stored components of a symmetric stress tensor: xx, yy, zz, xy in 2D (plane
/// strain keeps zz), and xz, yz besides in 3D.
template <int D> struct StressLayout {
    static constexpr int count = D == 2 ? 4 : 6;
    static constexpr std::array<const char*, 6> names = {"stress_xx", "stress_yy", "stress_zz",
                                                         "stress_xy", "stress_xz", "stress_yz"};
    static constexpr std::array<int, 6> row = {0, 1, 2, 0, 0, 1};
    static constexpr std::array<int, 6> col = {0, 1, 2, 1, 2, 2};
};

/// The stress component arrays of a set (or their rates), looked up once per loop.
template <int D, class Set> auto stressColumns(Set& set, bool rates = false) {
    std::array<decltype(set.scalar("").data()), 6> c{};
    for (int k = 0; k < StressLayout<D>::count; ++k) {
        const std::string name = StressLayout<D>::names[k];
        c[k] = set.scalar(rates ? name + "Rate" : name).data();
    }
    return c;
}

template <int D, class P> Tensor3 loadTensor(const std::array<P, 6>& c, std::size_t i) {
    using L = StressLayout<D>;
    Tensor3 t = Tensor3::Zero();
    for (int k = 0; k < L::count; ++k) {
        t(L::row[k], L::col[k]) = c[k][i];
        t(L::col[k], L::row[k]) = c[k][i];
    }
    return t;
}

template <int D>
void storeTensor(const std::array<double*, 6>& c, std::size_t i, const Tensor3& t) {
    using L = StressLayout<D>;
    for (int k = 0; k < L::count; ++k) c[k][i] = t(L::row[k], L::col[k]);
}

template <int D> class SoilSolver final : public Solver, public IntegrationSystem<D> {
public:
    using Mat = Eigen::Matrix<double, D, D>;
    SoilSolver(const Case& c, const PhaseDefinition& phase);
    ~SoilSolver() override;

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

    ParticleSet<D>& soil() { return soil_; }
    const ParticleSet<D>& soil() const { return soil_; }
    double h() const { return kernel_.h(); }
    double dx() const { return dx_; }
    /// Time spent in each phase so far (neighbour lists, wall loop, soil loop, law, integration,
    /// output).
    const PhaseTimes& phaseTimes() const { return times_; }
    /// Call after replacing or reordering particles from outside (see FluidSolver).
    void invalidateNeighbourLists() { lists_.invalidate(); }
    /// Steps shorter than a requested fixed time step because it exceeded the stable one.
    long reducedSteps() const { return reducedSteps_; }

    /// The stress tensor of particle i of `set` (tension positive).
    static Tensor3 stress(const ParticleSet<D>& set, std::size_t i);

private:
    struct SoilBlock {
        std::string name;
        std::size_t particles;
    };
    void readPhase(const Dictionary& soil);
    void readSchemes(const Dictionary& schemes, const Dictionary& soil);
    void buildParticles(const Dictionary& geometry, const Dictionary& bcs);
    void buildSoilBlocks(const Dictionary& geometry, const ShapeContext& ctx);
    void initialStress(const Dictionary& block, std::size_t first, std::size_t last);
    void addGeostaticStress(const Dictionary& geostatic, std::size_t first, std::size_t last);
    void addStressFields(ParticleSet<D>& set, bool rates);
    void prepareParticleTerms();
    template <bool PER> void wallStress(std::size_t w);
    template <bool PER> void soilRates();
    void constitutiveRates();
    void checkParticles() const;
    bool damping() const;
    void reportReducedStep(double dt, double dtMax);

    std::string phaseName_;
    ParticleChecks checks_;
    CommonSchemes<D> schemes_;
    std::string dilatancyName_, avName_, stressName_, stressDiffusionName_;
    KernelTable kernel_;
    std::unique_ptr<SoilLaw> law_;
    std::unique_ptr<Dilatancy> dilatancy_;
    ArtificialViscosityCoefficients av_;
    ArtificialStressCoefficients artificialStress_;
    DensityDiffusionCoefficients stressDiffusion_;
    double rho0_ = 0.0, soundSpeed_ = 0.0, phi0_ = 0.0;
    bool hasVolumeFraction_ = false;
    double dampingCoefficient_ = 0.0, dampingEndTime_ = 0.0;
    double dx_ = 0.0;
    double requestedTimeStep_ = 0.0; ///< sphSchemes soil.timeStep; 0: adaptive
    long reducedSteps_ = 0;          ///< steps taken shorter than the requested time step
    Vec<D> gravity_ = Vec<D>::Zero();
    double time_ = 0.0, lastDt_ = 0.0;

    Grid<D> grid_;
    ParticleSet<D> soil_;
    std::vector<ParticleSet<D>> walls_;
    std::vector<WallInteraction> wallInteraction_;
    std::vector<std::string> wallBcNames_;
    std::vector<SoilBlock> blocks_;
    /// Sets: 0 the soil, 1 + w wall set w; pairs (0, 0) without self pairs, (0, 1 + w) and
    /// (1 + w, 0).
    NeighbourLists<D> lists_;
    Index nextId_ = 0;

    // Per-particle terms of the current rate evaluation, computed once and read by every pair.
    std::vector<Mat> stressOverRho2_, artificialStressTerm_, velocityGradient_;
    std::vector<Tensor3> stressDiffusionRate_;
    std::vector<std::vector<Mat>> wallStressOverRho2_;
    std::vector<double> maxMu_;
    mutable PhaseTimes times_;
    long steps_ = 0;
};

} // namespace tfsph
