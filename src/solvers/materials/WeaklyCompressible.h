#pragma once
// Water as a weakly compressible fluid (the seed paper's water phase without the soil terms,
// Eqs. 9 and 18): continuity with delta-SPH diffusion, momentum with pressure, artificial and
// laminar viscosity and gravity, against dynamic wall particles. Its pair loops are fused from
// the terms of src/terms/water (one struct per term), assembled from the case's selection once
// per set pair, and gather per particle over the scene's neighbour lists (a scene pays only for
// what it enables).

#include "models/densityDiffusion/DensityDiffusion.h"
#include "models/eos/EquationOfState.h"
#include "models/shifting/Shifting.h"
#include "models/viscosity/ArtificialViscosity.h"
#include "solvers/Material.h"
#include "terms/water/WaterPair.h"

#include <memory>

namespace tfsph {

template <int D> class WeaklyCompressible final : public Material<D> {
public:
    explicit WeaklyCompressible(const Dictionary& properties);

    void configure(const Dictionary& schemes, const SceneFacts<D>& scene) override;
    std::vector<FieldSpec> fields() const override;
    std::vector<FieldSpec> wallFields() const override;
    void startBlock(ParticleSet<D>& phase, const Dictionary& block, std::size_t first,
                    std::size_t last) override;
    void start(ParticleSet<D>& phase, std::vector<ParticleSet<D>>& walls) override;
    bool integratesWallDensity() const override { return true; }
    void stateChanged(PhaseState<D>& s) override;
    void computeRates(PhaseState<D>& s) override;
    bool shifts() const override { return shifting_->active(); }
    void shift(PhaseState<D>& s, double dt) override;
    double stableTimeStep(const PhaseState<D>& s) const override;
    double estimatedTimeStep() const override;
    double referenceDensity() const override { return eos_->rho0(); }
    double soundSpeed() const override { return eos_->c0(); }
    std::vector<std::string> describe(const std::string& name) const override;
    std::string timeStepLimit(const ParticleSet<D>& phase) const override;

private:
    struct Block {
        std::size_t first, last;
        bool hydrostatic;
    };
    void copyPairFields(const ParticleSet<D>& set, const char* lamVelocity, unsigned columns,
                        PairFields<D>& out) const;
    PairConstants<D> pairConstants() const;
    template <class Selection> void fluidRates(PhaseState<D>& s);
    template <class Selection, bool IMAGES>
    void particleRates(const PhaseState<D>& s, std::size_t i, const PairConstants<D>& k,
                       FluidSums<D>& sums) const;
    void wallRates(PhaseState<D>& s, std::size_t w);
    template <bool PER> void extrapolatePressure(PhaseState<D>& s, std::size_t w);
    void evaluateEos(ParticleSet<D>& set);
    void clampDensity(ParticleSet<D>& wall) const;
    static const double* liquidFraction(const ParticleSet<D>& set);

    std::string eosName_, avName_, viscName_, diffName_, shiftingName_;
    std::unique_ptr<EquationOfState> eos_;
    ArtificialViscosityCoefficients av_;
    DensityDiffusionCoefficients diffusion_;
    std::unique_ptr<Shifting> shifting_;
    std::vector<ShiftingSums> shiftingSums_; ///< per particle, the last shift's
    std::vector<double> shiftingSpeed_, shiftingDisplacement_;
    double nu_ = 0.0;
    SceneFacts<D> scene_{};
    std::vector<Block> blocks_;
    std::vector<double> maxMu_; ///< per particle: max |h v.x/(r^2+eta^2)|, for the CFL
    PairFields<D> fluidPair_;   ///< the pair loops' copies, refreshed at every rate evaluation
    std::vector<PairFields<D>> wallPair_;
    std::vector<PairFields<D>> imagePair_; ///< of the phase's image sets (mirrors)
    std::vector<double> intrinsic_;        ///< rho / phi_l of a mixture's set, for its EOS
};

} // namespace tfsph
