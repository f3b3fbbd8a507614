#pragma once
// The two-fluid water-soil mixture of the seed paper (Eqs. 1-8, 18-24): water particles and soil
// particles interpenetrate; the water's density is its partial density phi_l rho~_l, its
// pressure the EOS of the intrinsic density rho~_l = rho / phi_l, and phi_l at a water particle
// is 1 minus the solid volume there (Eq. 23; by default over the soil's own kernel sum inside
// the mixture, which removes the kernel's lattice error: VolumeFractionNormalisation.h), evolved
// by Eq. 24, its time derivative, and reinitialised by Eq. 23 every N steps at the water's
// intrinsic density (its partial density follows phi_l, so that its pressure does not jump).
// The water's share of the pressure gradient, -phi_l grad p (Eq. 18), is its
// material's pressure term; the soil's, -phi_s grad p, is the buoyancy of Eqs. 19-22,
// -phi_i V_i V_a (p_a - p'_i) grad_i W_ia per water neighbour, with p'_i the pore pressure
// interpolated at the soil particle (Eq. 20; the `absolute` form takes p'_i = 0). Neither is
// the exact reaction of the water's share, so the momentum of water plus soil drifts by the
// discretisation error; the `exchange` form moves the water's own pressure force instead: each
// water-soil pair carries V_a V_i phi_i W_ai grad p_a (grad p_a the water's pressure sum), whose
// sum over the soil is the water's phi_s grad p by Eq. 23, so momentum is conserved to round-off
// (the soil next to a wall misses the wall's share). The drag of
// Eqs. 4, 18, 22, V_i V_a C_d,a (v_a - v_i) W_ia with C_d from a drag law, acts on both
// particles of a pair with opposite signs, so it conserves the momentum of water plus soil.
// Wall particles stand for the mixture beyond the wall, so that no kernel sum is cut short
// there: for the soil they are water (their pressure, volume and drag), for the water soil of
// the solid fraction phi_s,w extrapolated from the soil (the soil's solid volume over the
// water's volume in the wall particle's kernel); the walls are fixed and take up the reaction.
// The pair loops are fused from the terms of src/terms/mixture, assembled from the case's
// pore-pressure form. The soil's phi_s here is rho_i / rho~_s (rho~_s = rho0 / phi0): its grains
// keep their volume, so compressing the skeleton squeezes the pore water. It is the soil's own
// `solidFraction` field (ElastoPlastic sets it from the density by the same division), the one
// the dilatancy closure's angle psi is evaluated from.

#include "models/drag/DragLaw.h"
#include "solvers/Interaction.h"
#include "terms/mixture/MixturePair.h"
#include "terms/mixture/VolumeFractionNormalisation.h"

#include <memory>

namespace tfsph {

template <int D> class TwoFluidMixture final : public Interaction<D> {
public:
    explicit TwoFluidMixture(const Dictionary& properties);

    void configure(const Dictionary& schemes, const SceneFacts<D>& scene, Material<D>& fluid,
                   const std::string& fluidName, Material<D>& solid,
                   const std::string& solidName) override;
    std::vector<FieldSpec> fluidFields() const override;
    std::vector<FieldSpec> solidFields() const override;
    std::vector<FieldSpec> wallFields() const override;
    void start(CoupledState<D>& s) override;
    void beforeStep(CoupledState<D>& s, long step) override;
    void stateChanged(CoupledState<D>& s) override;
    void addRates(CoupledState<D>& s) override;
    double stableTimeStep(const CoupledState<D>& s) const override;
    double estimatedTimeStep() const override { return estimatedTimeStep_; }
    std::vector<std::string> describe(const std::string& name) const override;
    void saveState(CheckpointWriter& out, const std::string& prefix) const override;
    void loadState(CheckpointReader& in, const std::string& prefix) override;

private:
    /// A set whose particles the soil sees as water: the water phase, or a wall set.
    struct WaterSource {
        MixtureWaterSource<D> fields;
        const NeighbourList* list; ///< the soil's neighbours in this set
    };
    /// A set whose particles the water sees as soil: the soil phase, or a wall set.
    struct SoilSource {
        MixtureSoilSource<D> fields;
        const NeighbourList* list; ///< the water's neighbours in this set
    };
    std::vector<WaterSource> waterSources(const CoupledState<D>& s) const;
    std::vector<SoilSource> soilSources(const CoupledState<D>& s) const;
    template <bool PER> void wallSolidFraction(CoupledState<D>& s, std::size_t w) const;
    template <bool PER, class Terms, class Out>
    void atWaterPositions(const CoupledState<D>& s, Out&& out) const;
    template <bool PER, bool NORM> void liquidFraction(const CoupledState<D>& s, double* out) const;
    void updateLiquidFraction(CoupledState<D>& s) const;
    void updateSoilFraction(const CoupledState<D>& s) const;
    template <bool PER> void porePressure(CoupledState<D>& s);
    template <bool PER> void waterSlip(const CoupledState<D>& s);
    template <bool PER> void exchangeNormaliser(const CoupledState<D>& s);
    void dragCoefficients(const ParticleSet<D>& set, std::vector<double>& out) const;
    template <bool PER, bool EX, bool NORM> void fluidRates(CoupledState<D>& s);
    template <bool PER, bool EX> void solidRates(CoupledState<D>& s);
    template <class F> void periodicOrNot(F&& f) const;
    static bool mixtureWall(const CoupledState<D>& s, std::size_t w);

    Dictionary properties_;
    std::unique_ptr<DragLaw> drag_;
    /// How the soil feels the pore pressure: Eq. 21's relative form, Eq. 19's absolute (naive)
    /// one, or the exchange of the water's own pressure force (conserves momentum).
    enum class PoreForce { relative, absolute, exchange };
    PoreForce poreForce_ = PoreForce::relative;
    /// Eq. 23 over the soil's kernel sum inside the mixture (`normalised`), or the paper's sum.
    bool normalised_ = true;
    /// The drag's slip: each pair's v_a - v_i, or the two particles' interpolated slips
    /// (term::DarcyDrag).
    bool interpolatedSlip_ = false;
    VolumeFractionNormalisation normalisation_{1.0};
    int reinitialiseEvery_ = 0;
    double dragNumber_ = 1.0, estimatedTimeStep_ = 0.0;
    SceneFacts<D> scene_{};
    // Per-particle terms of the current rate evaluation: C_d at the water and the wall
    // particles, the drag relaxation rates of both phases (for the time step).
    std::vector<double> dragCoefficient_, fluidRelaxation_, solidRelaxation_;
    std::vector<double> exchangeNormaliser_; ///< exchange form: 1 / N_a at the water (Eq. 23)
    std::vector<std::vector<double>> wallDrag_;
    mutable std::vector<double> intrinsicDensity_;
    std::vector<double> evolvedFraction_;      ///< phi_l by Eq. 24 before a reinitialisation
    mutable std::vector<double> soilFraction_; ///< phi_s = rho / rho~_s at the soil particles
    /// At the image particles (mirrors): the soil's phi_s, the water's C_d and 1 / N_a.
    mutable std::vector<std::vector<double>> imageSoilFraction_;
    std::vector<std::vector<double>> imageDrag_, imageNormaliser_;
    /// dragSlip interpolated: s at the water and soil particles and their images.
    std::vector<Vec<D>> fluidSlip_, solidSlip_;
    std::vector<std::vector<Vec<D>>> fluidImageSlip_, solidImageSlip_;
    /// Whether the slips are this rate evaluation's (the sources carry them only then: the
    /// images' count changes as they are remade).
    bool slipsCurrent_ = false;
    double grainDensity_ = 0.0; ///< rho~_s = rho0 / phi0 of the soil
};

} // namespace tfsph
