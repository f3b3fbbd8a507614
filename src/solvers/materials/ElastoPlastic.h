#pragma once
// Soil as an elasto-plastic continuum (the seed paper's solid phase without water: Eq. 22 first
// sum, Eqs. 10-17 and 27-28; Bui et al. 2008): continuity, momentum with the stress divergence,
// the Jaumann stress rate of a registered soil law with its plastic return, an optional
// dilatancy closure (Eqs. 7-8: psi from the skeleton's own phi_s = phi0 rho / rho0, which the
// law's plastic potential moves at Eq. 7's rate), artificial viscosity, artificial stress and
// stress diffusion, against dynamic wall particles that carry the Adami stress and a mirrored
// velocity. Its pair loop is fused from the terms of src/terms/soil, assembled from the case's
// selection, and gathers over the scene's neighbour lists in double precision (the stresses span
// orders of magnitude).

#include "models/densityDiffusion/DensityDiffusion.h"
#include "models/dilatancy/Dilatancy.h"
#include "models/soil/ArtificialStress.h"
#include "models/soil/SoilLaw.h"
#include "models/viscosity/ArtificialViscosity.h"
#include "solvers/Material.h"
#include "solvers/materials/NonlocalSolidFraction.h"

#include <array>
#include <memory>

namespace tfsph {

/// The stored components of the stress field "stress" (core/Field.h): xx, yy, zz, xy in 2D
/// (plane strain keeps zz), and xz, yz besides in 3D.
template <int D> struct StressLayout : SymmetricTensorLayout<D> {
    static constexpr std::array<const char*, 6> names = {"stress_xx", "stress_yy", "stress_zz",
                                                         "stress_xy", "stress_xz", "stress_yz"};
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

/// The stress tensor of particle i of an elastoPlastic phase (tension positive).
template <int D> Tensor3 soilStress(const ParticleSet<D>& set, std::size_t i);

template <int D> class ElastoPlastic final : public Material<D> {
public:
    using Mat = Eigen::Matrix<double, D, D>;
    explicit ElastoPlastic(const Dictionary& properties);

    void configure(const Dictionary& schemes, const SceneFacts<D>& scene) override;
    std::vector<FieldSpec> fields() const override;
    std::vector<FieldSpec> wallFields() const override;
    void startBlock(ParticleSet<D>& phase, const Dictionary& block, std::size_t first,
                    std::size_t last) override;
    void start(ParticleSet<D>& phase, std::vector<ParticleSet<D>>& walls) override;
    void immerse(double fluidDensity, double fluidModulus) override;
    bool integratesWallDensity() const override { return false; }
    void stateChanged(PhaseState<D>& s) override;
    void computeRates(PhaseState<D>& s) override;
    void constrainRates(PhaseState<D>& s) override;
    double stableTimeStep(const PhaseState<D>& s) const override;
    double estimatedTimeStep() const override;
    double requestedTimeStep() const override { return requestedTimeStep_; }
    double referenceDensity() const override { return rho0_; }
    double soundSpeed() const override { return soundSpeed_; }
    std::vector<std::string> describe(const std::string& name) const override;
    std::string timeStepLimit(const ParticleSet<D>& phase) const override;

private:
    const KernelTable& kernel() const { return *scene_.kernel; }
    void checkDilatancy(const Dictionary& law, const Dictionary& closure) const;
    void initialStress(ParticleSet<D>& phase, const Dictionary& block, std::size_t first,
                       std::size_t last);
    void addGeostaticStress(ParticleSet<D>& phase, const Dictionary& geostatic, std::size_t first,
                            std::size_t last);
    void resolveWallFriction(const PhaseState<D>& s);
    std::vector<Vec<D>> wallNormals(const ParticleSet<D>& wall) const;
    /// sigma / rho^2 and the artificial stress of every particle of `set` (the phase or an
    /// image set of it).
    void prepareParticleTerms(const ParticleSet<D>& set, std::vector<Mat>& stressOverRho2,
                              std::vector<Mat>& artificialStress) const;
    template <bool PER> void wallStress(PhaseState<D>& s, std::size_t w);
    template <bool PER, class Selection> void soilRates(PhaseState<D>& s);
    void constitutiveRates(PhaseState<D>& s);
    bool damping(double time) const;
    bool nonlocal() const { return dilatancy_->active() && dilatancy_->nonlocalLength() > 0; }
    /// Whether psi reads the viscous number (phi_eq(J)), and so the shear rate.
    bool viscous() const { return dilatancy_->active() && dilatancy_->fluidViscosity() > 0; }
    void averageSolidFraction(PhaseState<D>& s);

    std::string dilatancyName_, avName_, stressName_, stressDiffusionName_;
    std::unique_ptr<SoilLaw> law_;
    std::unique_ptr<Dilatancy> dilatancy_;
    ArtificialViscosityCoefficients av_;
    ArtificialStressCoefficients artificialStress_;
    DensityDiffusionCoefficients stressDiffusion_;
    double rho0_ = 0.0, soundSpeed_ = 0.0, phi0_ = 0.0;
    double poreFluidDensity_ = 0.0; ///< rho~ of the water it is immersed in; 0: dry
    bool hasVolumeFraction_ = false;
    double dampingCoefficient_ = 0.0, dampingEndTime_ = 0.0;
    double requestedTimeStep_ = 0.0; ///< phases.<name>.timeStep of sphSchemes; 0: adaptive
    ShepardPasses passes_;           ///< of the non-local phi_s, where the closure has a length
    std::vector<double> volumeScratch_, averageScratch_;
    /// The velocity gradient times the inverse kernel moment, and the density rate from it.
    bool kernelGradientCorrection_ = false;
    SceneFacts<D> scene_{};

    // Per-particle terms of the current rate evaluation, computed once and read by every pair.
    std::vector<Mat> stressOverRho2_, artificialStressTerm_, velocityGradient_;
    std::vector<Tensor3> stressDiffusionRate_;
    std::vector<std::vector<Mat>> wallStressOverRho2_;
    /// The image sets' (mirrors) sigma / rho^2 and artificial stress.
    std::vector<std::vector<Mat>> imageStressOverRho2_, imageArtificialStress_;
    std::vector<double> maxMu_;
    std::vector<double> wallFriction_;            ///< mu = tan(delta) per wall set; -1: not Coulomb
    std::vector<std::vector<Vec<D>>> wallNormal_; ///< of a Coulomb wall set, into the soil
    std::vector<std::vector<Vec<D>>> geometricNormal_; ///< of a Coulomb wall set, from its shape
    /// What a particle's Coulomb walls gave in the last rate evaluation (term::CoulombWallStress)
    /// for their friction, which acts once every rate is in (constrainRates).
    struct WallContact {
        Vec<D> push;  ///< the walls' normal push
        double bound; ///< mu |push|
    };
    std::vector<WallContact> wallContact_; ///< per particle; empty without Coulomb walls
};

} // namespace tfsph
