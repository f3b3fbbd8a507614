#include "solvers/materials/ElastoPlastic.h"

#include "core/CellList.h"
#include "core/Log.h"
#include "core/Registry.h"
#include "solvers/ParticleChecks.h"
#include "solvers/PeriodicImage.h"
#include "solvers/SceneSetup.h"
#include "terms/soil/ArtificialStress.h"
#include "terms/soil/CoulombWallStress.h"
#include "terms/soil/KernelMoment.h"
#include "terms/soil/SoilArtificialViscosity.h"
#include "terms/soil/SoilContinuity.h"
#include "terms/soil/StressDiffusion.h"
#include "terms/soil/StressDivergence.h"
#include "terms/soil/VelocityGradient.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

namespace tfsph {

namespace {
constexpr const char* kPlasticStrain = "plasticStrain";
constexpr const char* kVolumeFraction = "solidFraction";           // phi_s
constexpr const char* kNonlocalFraction = "nonlocalSolidFraction"; // phi_s averaged over l
constexpr const char* kMeanStress = "meanStress";                  // -tr(sigma) / 3
constexpr const char* kShearRate = "shearRate"; // 2 |gamma dot| of Eq. 7, for phi_eq(J)
/// The pore water's compressibility phi_l / Kw over the skeleton's m_v beyond which a mixture
/// warns (immerse).
constexpr double kWaterCompressibilityRatio = 1.0;

template <int D> Eigen::Matrix<double, D, D> inPlane(const Tensor3& t) {
    return t.template topLeftCorner<D, D>();
}

template <int D> DeformationRate deformation(const Eigen::Matrix<double, D, D>& gradV) {
    DeformationRate d;
    d.strain.template topLeftCorner<D, D>() = 0.5 * (gradV + gradV.transpose());
    d.spin.template topLeftCorner<D, D>() = 0.5 * (gradV - gradV.transpose());
    return d;
}

} // namespace

template <int D> Tensor3 soilStress(const ParticleSet<D>& set, std::size_t i) {
    return loadTensor<D>(stressColumns<D>(set), i);
}

template Tensor3 soilStress<2>(const ParticleSet<2>&, std::size_t);
template Tensor3 soilStress<3>(const ParticleSet<3>&, std::size_t);

template <int D> ElastoPlastic<D>::ElastoPlastic(const Dictionary& soil) {
    rho0_ = soil.get<double>("rho0", allowed::positive());
    Dictionary lawDict = soil.sub("law");
    law_ = Registry<SoilLaw>::instance().create(lawDict);
    law_->setDimension(D);
    soundSpeed_ = std::sqrt(law_->youngsModulus() / rho0_);
    Dictionary dilatancyDict = soil.sub("dilatancy");
    dilatancy_ = Registry<Dilatancy>::instance().create(dilatancyDict);
    dilatancyName_ = dilatancyDict.get<std::string>("type");
    // phi0 is required where the closure sets psi from phi_s, and optional (output only)
    // otherwise.
    hasVolumeFraction_ = dilatancy_->active() || soil.has("phi0");
    if (law_->needsSolidFraction() && !hasVolumeFraction_)
        lawDict.fail("cohesionConvention",
                     "intrinsicStress scales the cohesion by the particle's phi_s = rho / rho~_s, "
                     "which needs the soil's phi0 (rho~_s = rho0 / phi0): give phi0, or allowed "
                     "effectiveStress");
    if (hasVolumeFraction_) phi0_ = soil.get<double>("phi0", allowed::range(0.0, 1.0, true, true));
    if (dilatancy_->active()) checkDilatancy(lawDict, dilatancyDict);
    dampingCoefficient_ = soil.get<double>("dampingCoefficient", allowed::nonNegative());
    dampingEndTime_ = soil.get<double>("dampingEndTime", allowed::nonNegative());
}

/// A closure needs a law whose plastic flow takes its angle, and the angle of the initial packing
/// must leave plastic flow stable: psi within 45 deg (Eq. 8 is a fit near phi_eq) and a positive
/// plastic modulus (a compacting potential too steep has none).
template <int D>
void ElastoPlastic<D>::checkDilatancy(const Dictionary& law, const Dictionary& closure) const {
    if (!law_->takesDilatancy())
        law.fail("type", fmt::format("'{}' has no plastic potential that takes the dilatancy "
                                     "closure's angle, so phi_s would not move towards phi_eq; "
                                     "allowed with a closure: DruckerPragerNonAssociated",
                                     law.get<std::string>("type")));
    const double psi = dilatancy_->angle(phi0_, 0.0, 0.0), limit = M_PI / 4.0;
    if (std::abs(psi) > limit)
        closure.fail("K3",
                     fmt::format("the initial packing phi0 = {} has the dilatancy angle {:.3g} "
                                 "deg by Eq. 8, beyond the limit of 45 deg: allowed "
                                 "K3 |phi0 - phiEq| <= 1",
                                 phi0_, psi * 180.0 / M_PI));
    if (law_->plasticModulus(psi) <= 0.0)
        closure.fail("K3", fmt::format("at the initial packing phi0 = {} (psi = {:.3g} deg by Eq. "
                                       "8) the compacting plastic potential leaves plastic flow "
                                       "no positive modulus ({:.3g} Pa): allowed a smaller "
                                       "K3 |phi0 - phiEq| or a smaller Poisson's ratio",
                                       phi0_, psi * 180.0 / M_PI, law_->plasticModulus(psi)));
}

template <int D>
void ElastoPlastic<D>::configure(const Dictionary& soil, const SceneFacts<D>& scene) {
    scene_ = scene;
    Dictionary avDict = soil.sub("artificialViscosity");
    av_ = Registry<ArtificialViscosity>::instance().create(avDict)->coefficients();
    avName_ = avDict.get<std::string>("type");
    Dictionary stressDict = soil.sub("artificialStress");
    artificialStress_ = Registry<ArtificialStress>::instance().create(stressDict)->coefficients();
    stressName_ = stressDict.get<std::string>("type");
    requestedTimeStep_ = soil.get<double>("timeStep", allowed::nonNegative());
    kernelGradientCorrection_ = soil.get<bool>("kernelGradientCorrection");
    Dictionary diffusionDict = soil.sub("stressDiffusion");
    stressDiffusion_ = Registry<DensityDiffusion>::instance().create(diffusionDict)->coefficients();
    stressDiffusionName_ = diffusionDict.get<std::string>("type");
    if (nonlocal())
        passes_ = shepardPasses(dilatancy_->nonlocalLength(), kernelSecondMoment(kernel(), D));
    if (stressDiffusion_.hydrostaticCorrection)
        diffusionDict.fail("type", fmt::format("'{}' corrects a hydrostatic density field and does "
                                               "not apply to stress; allowed: MolteniColagrossi, "
                                               "none",
                                               stressDiffusionName_));
}

// The solid volume fraction phi_s is a field only where it is known: the closure needs it or the
// case gives phi0. It is not integrated: the skeleton's density sets it (stateChanged).
template <int D> std::vector<FieldSpec> ElastoPlastic<D>::fields() const {
    using K = FieldKind;
    std::vector<FieldSpec> out = {{"density", K::scalar, "kg/m^3", true, true, true},
                                  {"stress", K::symmetricTensor, "Pa", true, true, true},
                                  {kMeanStress, K::scalar, "Pa", false, true, true},
                                  {kPlasticStrain, K::scalar, "-", true, true, true},
                                  {"psi", K::scalar, "rad", false, true, true},
                                  {"acceleration", K::vector, "m/s^2", false, false, false}};
    if (hasVolumeFraction_) out.push_back({kVolumeFraction, K::scalar, "-", false, true, true});
    if (nonlocal()) out.push_back({kNonlocalFraction, K::scalar, "-", false, true, true});
    // Checkpointed: where an inlet or overflow changes the sets before a step, the return runs
    // before the step's rate evaluation, on the rate of the step before.
    if (viscous()) out.push_back({kShearRate, K::scalar, "1/s", false, true, true});
    return out;
}

/// The walls carry the Adami stress and mirrored velocity that each rate evaluation
/// extrapolates onto them from the soil. Their mass and density are the water's where a scene
/// has water: the soil sees a wall particle as soil of density rho0 and volume dx^D.
template <int D> std::vector<FieldSpec> ElastoPlastic<D>::wallFields() const {
    using K = FieldKind;
    return {{"stress", K::symmetricTensor, "Pa", false, false, true},
            {"mirrorVelocity", K::vector, "m/s", false, false, false}};
}

template <int D>
void ElastoPlastic<D>::startBlock(ParticleSet<D>& phase, const Dictionary& block, std::size_t first,
                                  std::size_t last) {
    initialStress(phase, block, first, last);
}

/// Density rho0 and mass rho0 dx^D.
template <int D>
void ElastoPlastic<D>::start(ParticleSet<D>& phase, std::vector<ParticleSet<D>>& walls) {
    auto& rho = phase.scalar("density");
    auto& m = phase.scalar("mass");
    std::fill(rho.begin(), rho.end(), rho0_);
    std::fill(m.begin(), m.end(), rho0_ * std::pow(scene_.dx, D));
    if (hasVolumeFraction_) {
        auto& phi = phase.scalar(kVolumeFraction);
        std::fill(phi.begin(), phi.end(), phi0_);
    }
    wallStressOverRho2_.resize(walls.size());
    wallNormal_.resize(walls.size());
    geometricNormal_.assign(walls.size(), {});
}

/// The pore water's compressibility phi_l / Kw against the skeleton's m_v = 1 / (K + 4 G / 3)
/// sets the undrained response B = m_v / (m_v + phi_l / Kw) and the consolidation coefficient
/// c_v = k / (gamma_w (m_v + phi_l / Kw)). Past a ratio of 1 the water, not the soil, sets them
/// (B < 1/2, consolidation more than twice as slow as with real water): a warning says which
/// c0 would leave the skeleton in charge.
template <int D> void ElastoPlastic<D>::immerse(double fluidDensity, double fluidModulus) {
    if (!hasVolumeFraction_)
        runError("an immersed soil needs its solid volume fraction: give phi0");
    poreFluidDensity_ = fluidDensity;
    const double mv = 1.0 / (law_->bulkModulus() + 4.0 / 3.0 * law_->shearModulus());
    const double ratio = (1.0 - phi0_) / fluidModulus / mv;
    if (ratio > kWaterCompressibilityRatio)
        info("Warning: constant/phaseProperties: the pore water (bulk modulus rho0 c0^2 = {:.3g} "
             "Pa) is {:.3g} times as compressible as the skeleton (m_v = 1 / (K + 4G/3) = {:.3g} "
             "1/Pa) at phi_l = {:.3g}: the water, not the soil, sets the undrained response (B = "
             "{:.2f}) and the consolidation coefficient (B times real water's); the water's "
             "c0 >= {:.3g} m/s keeps the ratio below {}",
             fluidModulus, ratio, mv, 1.0 - phi0_, 1.0 / (1.0 + ratio),
             std::sqrt((1.0 - phi0_) / (mv * kWaterCompressibilityRatio * fluidDensity)),
             kWaterCompressibilityRatio);
}

template <int D>
void ElastoPlastic<D>::initialStress(ParticleSet<D>& phase, const Dictionary& block,
                                     std::size_t first, std::size_t last) {
    using L = StressLayout<D>;
    const auto values = block.get<std::vector<double>>("initialStress");
    if (!values.empty() && static_cast<int>(values.size()) != L::count)
        block.fail("initialStress",
                   fmt::format("expected {} components [{}] in Pa ({}D), found {}", L::count,
                               D == 2 ? "xx, yy, zz, xy" : "xx, yy, zz, xy, xz, yz", D,
                               values.size()));
    for (int k = 0; k < static_cast<int>(values.size()); ++k) {
        auto& f = phase.scalar(L::names[k]);
        std::fill(f.begin() + first, f.begin() + last, values[k]);
    }
    const Dictionary geostatic = block.sub("geostatic");
    if (geostatic.has("K0")) addGeostaticStress(phase, geostatic, first, last);
}

template <int D>
void ElastoPlastic<D>::addGeostaticStress(ParticleSet<D>& phase, const Dictionary& geostatic,
                                          std::size_t first, std::size_t last) {
    const double K0 = geostatic.get<double>("K0", allowed::positive());
    const double g = scene_.gravity.norm();
    if (g <= 0)
        geostatic.fail("K0", "a geostatic start needs gravity (constant/phaseProperties "
                             "gravity is zero)");
    // The block at rest behind its supports: below its surface s (half a spacing above its top
    // row, as the hydrostatic water start) the vertical stress carries the weight above,
    // sigma_v = -rho0 |g| (s - z), and every horizontal direction (sigma_zz of plane strain too)
    // K0 sigma_v. Immersed, the weight is the submerged one, (rho0 - phi0 rho~_w) |g|: the
    // effective stress of the skeleton under the hydrostatic pore pressure.
    const Vec<D> up = -scene_.gravity / g;
    const auto& x = phase.position();
    const double surface = blockSurface<D>(x, first, last, up, scene_.dx);
    Vec<3> up3 = Vec<3>::Zero();
    up3.template head<D>() = up;
    const Tensor3 direction =
        K0 * (Tensor3::Identity() - up3 * up3.transpose()) + up3 * up3.transpose();
    const auto comp = stressColumns<D>(phase);
    for (std::size_t i = first; i < last; ++i) {
        const double sigmaV = -(rho0_ - phi0_ * poreFluidDensity_) * g * (surface - x[i].dot(up));
        storeTensor<D>(comp, i, loadTensor<D>(comp, i) + sigmaV * direction);
    }
}

namespace {

/// The soil's terms, assembled from the case's selection: artificial viscosity (AV; against
/// walls AVW), artificial stress (AS) and stress diffusion (DIFF), the last two among soil
/// particles only, and the kernel gradient correction (KGC), whose corrected velocity gradient
/// gives the density rate in place of the continuity sum.
template <bool AV, bool AVW, bool AS, bool DIFF, bool KGC> struct SoilSelection {
    static constexpr bool corrected = KGC;
    using Own =
        TermList<Optional<!KGC, term::SoilContinuity>, term::VelocityGradient,
                 Optional<KGC, term::KernelMoment>, term::StressDivergence,
                 Optional<AV, term::SoilArtificialViscosity>, Optional<AS, term::ArtificialStress>,
                 Optional<DIFF, term::StressDiffusion>>;
    using Walls = TermList<Optional<!KGC, term::SoilContinuity>, term::VelocityGradient,
                           Optional<KGC, term::KernelMoment>, term::StressDivergence,
                           Optional<AVW, term::SoilArtificialViscosity>>;
    /// Against a wall set with Coulomb friction (its wallFriction), picked once per set.
    using CoulombWalls = TermList<Optional<!KGC, term::SoilContinuity>, term::VelocityGradient,
                                  Optional<KGC, term::KernelMoment>, term::CoulombWallStress,
                                  Optional<AVW, term::SoilArtificialViscosity>>;
};

/// Calls f(PER, SoilSelection<...>{}) for the case: the one dispatch from the selection to a
/// loop, once per rate evaluation, never per pair. (AVW without AV is not a case: av.walls only
/// matters where the viscosity is active.)
template <class F>
void withSoilTerms(bool periodic, bool av, bool avw, bool as, bool diff, bool kgc, F&& f) {
    withBool(periodic, [&](auto PER) {
        withBool(as, [&](auto AS) {
            withBool(diff, [&](auto DIFF) {
                withBool(kgc, [&](auto KGC) {
                    auto run = [&](auto AV, auto AVW) {
                        f(PER,
                          SoilSelection<AV.value, AVW.value, AS.value, DIFF.value, KGC.value>{});
                    };
                    if (!av)
                        run(std::false_type{}, std::false_type{});
                    else if (!avw)
                        run(std::true_type{}, std::false_type{});
                    else
                        run(std::true_type{}, std::true_type{});
                });
            });
        });
    });
}

} // namespace

template <int D> void ElastoPlastic<D>::computeRates(PhaseState<D>& s) {
    resolveWallFriction(s);
    const bool periodic = scene_.grid->anyPeriodic();
    {
        ScopedPhase t(s.times, Phase::wallLoop);
        for (std::size_t w = 0; w < s.walls.size(); ++w)
            periodic ? wallStress<true>(s, w) : wallStress<false>(s, w);
    }
    {
        ScopedPhase t(s.times, Phase::soilLoop);
        prepareParticleTerms(s.set, stressOverRho2_, artificialStressTerm_);
        imageStressOverRho2_.resize(s.images.size());
        imageArtificialStress_.resize(s.images.size());
        for (std::size_t m = 0; m < s.images.size(); ++m)
            prepareParticleTerms(*s.images[m].set, imageStressOverRho2_[m],
                                 imageArtificialStress_[m]);
        withSoilTerms(periodic, av_.active(), av_.active() && av_.walls, artificialStress_.active(),
                      stressDiffusion_.active(), kernelGradientCorrection_,
                      [&](auto per, auto selection) {
                          soilRates<decltype(per)::value, decltype(selection)>(s);
                      });
    }
    ScopedPhase t(s.times, Phase::soilLaw);
    constitutiveRates(s);
}

/// mu = tan(delta) of each Coulomb wall set (-1 for the others); delta defaults to the soil's
/// own friction angle.
template <int D> void ElastoPlastic<D>::resolveWallFriction(const PhaseState<D>& s) {
    wallFriction_.assign(s.walls.size(), -1.0);
    for (std::size_t w = 0; w < s.walls.size(); ++w) {
        const WallFrictionCoefficients& f = s.wallInteraction[w].friction;
        if (!f.coulomb) continue;
        const double delta = std::isnan(f.frictionAngle) ? law_->frictionAngle() : f.frictionAngle;
        if (std::isnan(delta))
            runError("constant/boundaryConditions: wall set '{}': wallFriction Coulomb without "
                     "frictionAngle takes the soil's friction angle, and the soil law ({}) has "
                     "none; give frictionAngle [deg] in [0, 90)",
                     s.walls[w].name(), law_->describe());
        wallFriction_[w] = std::tan(delta * M_PI / 180.0);
    }
}

template <int D>
void ElastoPlastic<D>::prepareParticleTerms(const ParticleSet<D>& set,
                                            std::vector<Mat>& stressOverRho2,
                                            std::vector<Mat>& artificialStress) const {
    const auto& rho = set.scalar("density");
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    stressOverRho2.resize(n);
    artificialStress.assign(n, Mat::Zero());
    const double eps = artificialStress_.epsilon;
    const auto sigma = stressColumns<D>(set);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Mat s = inPlane<D>(loadTensor<D>(sigma, i));
        const double inv = 1.0 / (rho[i] * rho[i]);
        stressOverRho2[i] = s * inv;
        if (!artificialStress_.active()) continue;
        // Gray, Monaghan & Swift (2001): -epsilon sigma'/rho^2 on each tensile principal stress.
        Eigen::SelfAdjointEigenSolver<Mat> eig(s);
        Vec<D> r = Vec<D>::Zero();
        for (int d = 0; d < D; ++d)
            if (eig.eigenvalues()[d] > 0) r[d] = -eps * eig.eigenvalues()[d] * inv;
        artificialStress[i] = eig.eigenvectors() * r.asDiagonal() * eig.eigenvectors().transpose();
    }
}

/// The outward normal of each particle of a fixed wall set, from the wall's own shape: the
/// kernel-weighted direction away from the other wall particles within the support (a floor's
/// top row: up). Unlike the direction towards the soil it does not tilt where the soil ends on
/// the wall (a block's free ends), where the contact's normal would push the soil along it.
template <int D>
std::vector<Vec<D>> ElastoPlastic<D>::wallNormals(const ParticleSet<D>& wall) const {
    ParticleSet<D> sorted = wall;
    CellList<D> cells;
    cells.build(*scene_.grid, sorted);
    std::unordered_map<Index, std::size_t> at;
    for (std::size_t k = 0; k < wall.size(); ++k) at[wall.id()[k]] = k;
    std::vector<Vec<D>> out(wall.size(), Vec<D>::Zero());
    const auto& xs = sorted.position();
    const double R2 = kernel().radius2();
    for (std::size_t k = 0; k < xs.size(); ++k) {
        Vec<D> away = Vec<D>::Zero();
        cells.forCandidates(xs[k], xs.data(), [&](std::size_t, const Vec<D>& dx, double r2) {
            if (r2 >= R2) return;
            double wk, F;
            kernel().eval(r2, wk, F);
            away += wk * dx;
        });
        const double norm = away.norm();
        out[at.at(sorted.id()[k])] = norm > 0 ? Vec<D>(away / norm) : away;
    }
    return out;
}

namespace {

/// The share of the soil's shear traction on the wall's plane that a Coulomb wall holds,
/// min(1, mu max(-n.t.n, 0) / |tau|), tau = t n - (n.t.n) n, for the soil's extrapolated stress t
/// at a wall particle whose normal n points into the soil: the slip the mirrored velocity, and so
/// the soil's velocity gradient, sees (the friction force itself is term::coulombFriction's).
template <int D> double heldShare(const Tensor3& t, const Vec<D>& n, double mu) {
    const Eigen::Matrix<double, D, D> s = t.template topLeftCorner<D, D>();
    const Vec<D> traction = s * n;
    const double normal = n.dot(traction);
    const double magnitude = (traction - normal * n).norm();
    const double bound = mu * std::max(-normal, 0.0);
    return magnitude <= bound ? 1.0 : bound / magnitude;
}

} // namespace

template <int D>
template <bool PER>
void ElastoPlastic<D>::wallStress(PhaseState<D>& s, std::size_t w) {
    auto& set = s.walls[w];
    const auto& x = set.position();
    const auto& v = set.vector("velocity");
    auto& vMirror = set.vector("mirrorVelocity");
    // The soil and its images (a mirror), which the wall meets beyond the plane.
    struct Source {
        const Vec<D>*x, *v;
        const double *rho, *phi;
        std::array<const double*, 6> sigma;
        const NeighbourList* list;
    };
    auto source = [&](const ParticleSet<D>& from, const NeighbourList& list) {
        return Source{from.position().data(),
                      from.vector("velocity").data(),
                      from.scalar("density").data(),
                      poreFluidDensity_ > 0 ? from.scalar(kVolumeFraction).data() : nullptr,
                      stressColumns<D>(from),
                      &list};
    };
    std::vector<Source> sources{source(s.set, s.lists(s.firstWall + w, s.self))};
    for (const auto& img : s.images)
        sources.push_back(source(*img.set, s.lists(s.firstWall + w, img.list)));
    const double rhoF = poreFluidDensity_;
    const auto wcomp = stressColumns<D>(set);
    auto& out = wallStressOverRho2_[w];
    auto& normals = wallNormal_[w];
    const bool noSlip = s.wallInteraction[w].noSlip;
    const double mu = wallFriction_[w];
    normals.resize(mu >= 0 ? x.size() : 0);
    if (mu >= 0 && geometricNormal_[w].size() != x.size()) geometricNormal_[w] = wallNormals(set);
    const auto& geometric = geometricNormal_[w];
    const double R2 = kernel().radius2(), rhoW2 = rho0_ * rho0_;
    const Vec<D> g = scene_.gravity;
    const PeriodicImage<D, PER> image(*scene_.grid);
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    out.resize(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        double wsum = 0.0, weight = 0.0;
        Tensor3 sigma = Tensor3::Zero();
        Vec<D> vsum = Vec<D>::Zero(), towardsSoil = Vec<D>::Zero();
        const Vec<D> xi = x[i];
        for (const Source& src : sources) {
            const std::uint32_t* js = src.list->begin(i);
            const std::size_t count = src.list->size(i);
            for (std::size_t t = 0; t < count; ++t) {
                // Entries in the skin, beyond the support, add exactly zero (no branch per pair).
                const std::uint32_t j = js[t];
                const Vec<D> dxv = image(xi, src.x[j]);
                const double r2 = dxv.squaredNorm(), in = r2 < R2 ? 1.0 : 0.0;
                double wk, F;
                kernel().eval(r2 < R2 ? r2 : 0.0, wk, F);
                wk *= in;
                wsum += wk;
                sigma += wk * loadTensor<D>(src.sigma, j);
                // Immersed: the submerged weight (the buoyancy carries phi_s rho~_w g).
                const double rhoj = src.phi ? src.rho[j] - src.phi[j] * rhoF : src.rho[j];
                weight += wk * rhoj * g.dot(dxv);
                vsum += wk * src.v[j];
                towardsSoil -= wk * dxv;
            }
        }
        Tensor3 t = Tensor3::Zero();
        Vec<D> u = Vec<D>::Zero(), normal = Vec<D>::Zero();
        if (wsum > 0) {
            // Adami et al. (2012) in tensor form: the Shepard average of the soil stress plus the
            // weight of the soil between it and the wall particle.
            normal = towardsSoil.normalized();
            // A Coulomb wall's contact acts along the wall's own normal where it faces the soil.
            if (mu >= 0 && geometric[i].dot(normal) > 0) normal = geometric[i];
            t = (sigma - weight * Tensor3::Identity()) / wsum;
            u = vsum / wsum - v[i];
        }
        Vec<D> mirrored = -u; // no-slip: the soil's velocity relative to the wall reversed
        if (mu >= 0) {
            const double held = heldShare<D>(t, normal, mu);
            // The share of the tangential velocity the wall holds: all of it while it sticks,
            // none on a frictionless wall (the mirror image).
            const Vec<D> un = u.dot(normal) * normal;
            mirrored = -un + (1.0 - 2.0 * held) * (u - un);
        } else if (!noSlip) {
            // Free slip: only the normal components reverse, so the wall adds no shear, and its
            // stress carries the normal traction n.sigma.n alone.
            mirrored = u - 2.0 * u.dot(normal) * normal;
            Tensor3 nn = Tensor3::Zero();
            nn.template topLeftCorner<D, D>() = normal * normal.transpose();
            t = t.cwiseProduct(nn).sum() * Tensor3::Identity();
        }
        storeTensor<D>(wcomp, i, t);
        if (mu >= 0) normals[i] = normal;
        out[i] = inPlane<D>(t) / rhoW2;
        vMirror[i] = v[i] + mirrored;
    }
}

template <int D>
template <bool PER, class Selection>
void ElastoPlastic<D>::soilRates(PhaseState<D>& s) {
    const auto& x = s.set.position();
    const auto& v = s.set.vector("velocity");
    const auto& rho = s.set.scalar("density");
    const auto& m = s.set.scalar("mass");
    auto& acc = s.set.vector("acceleration");
    auto& drho = s.set.scalar("densityRate");
    const double h = kernel().h();
    constexpr bool diffuse = (Selection::Own::writes & sum::stressRate) != 0;
    using L = StressLayout<D>;
    double w0 = 1.0, unusedF;
    kernel().eval(scene_.dx * scene_.dx, w0, unusedF);
    const SoilConstants<D, PER> k{&kernel(),
                                  PeriodicImage<D, PER>(*scene_.grid),
                                  kernel().radius2(),
                                  h,
                                  0.01 * h * h,
                                  av_.alpha,
                                  av_.beta,
                                  soundSpeed_,
                                  w0,
                                  artificialStress_.exponent,
                                  2.0 * stressDiffusion_.delta * h * soundSpeed_};
    const auto sigma = stressColumns<D>(std::as_const(s.set));
    const SoilNeighbours<D> soil{x.data(),
                                 v.data(),
                                 m.data(),
                                 rho.data(),
                                 stressOverRho2_.data(),
                                 artificialStressTerm_.data(),
                                 sigma,
                                 L::count};
    stressDiffusionRate_.assign(diffuse ? x.size() : 0, Tensor3::Zero());
    const Vec<D> g = scene_.gravity;
    const double damp = damping(s.time) ? dampingCoefficient_ : 0.0;
    std::vector<SoilNeighbours<D>> images;
    for (std::size_t m = 0; m < s.images.size(); ++m) {
        const ParticleSet<D>& img = *s.images[m].set;
        images.push_back({img.position().data(), img.vector("velocity").data(),
                          img.scalar("mass").data(), img.scalar("density").data(),
                          imageStressOverRho2_[m].data(), imageArtificialStress_[m].data(),
                          stressColumns<D>(img), L::count});
    }
    std::vector<WallNeighbours<D>> walls;
    for (std::size_t w = 0; w < s.walls.size(); ++w) {
        const auto& set = s.walls[w];
        walls.push_back({set.position().data(), set.vector("velocity").data(),
                         set.vector("mirrorVelocity").data(), wallStressOverRho2_[w].data(),
                         rho0_ * std::pow(scene_.dx, D), rho0_, wallNormal_[w].data(),
                         wallFriction_[w], s.wallInteraction[w].friction.normalDamping});
    }
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    velocityGradient_.resize(n);
    maxMu_.resize(n);
    const bool coulomb =
        std::any_of(wallFriction_.begin(), wallFriction_.end(), [](double mu) { return mu >= 0; });
    wallContact_.resize(coulomb ? n : 0);
    const NeighbourList& own = s.lists(s.self, s.self);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        SoilParticle<D> pi{x[i], v[i], rho[i], stressOverRho2_[i], artificialStressTerm_[i], {}};
        if constexpr (diffuse)
            for (int q = 0; q < L::count; ++q) pi.sigma[q] = sigma[q][i];
        SoilAccumulator<D> sums;
        soilNeighbours<D, PER, typename Selection::Own>(pi, soil, own.begin(i), own.size(i), k,
                                                        sums);
        for (std::size_t m = 0; m < images.size(); ++m) {
            const NeighbourList& list = s.lists(s.self, s.images[m].list);
            soilNeighbours<D, PER, typename Selection::Own>(pi, images[m], list.begin(i),
                                                            list.size(i), k, sums);
        }
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const NeighbourList& list = s.lists(s.self, s.firstWall + w);
            if (wallFriction_[w] >= 0)
                soilNeighbours<D, PER, typename Selection::CoulombWalls>(
                    pi, walls[w], list.begin(i), list.size(i), k, sums);
            else
                soilNeighbours<D, PER, typename Selection::Walls>(pi, walls[w], list.begin(i),
                                                                  list.size(i), k, sums);
        }
        for (int d = 0; d < D; ++d) acc[i][d] = (sums.a[d] + g[d]) - damp * v[i][d];
        Mat gradV;
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) gradV(a, b) = sums.gradV[a][b];
        if constexpr (Selection::corrected) {
            Mat B;
            for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b) B(a, b) = sums.moment[a][b];
            gradV = term::correctedGradient<D>(gradV, B);
            drho[i] = -rho[i] * gradV.trace(); // Eq. 1 with the corrected divergence
        } else {
            drho[i] = sums.drho;
        }
        velocityGradient_[i] = gradV;
        maxMu_[i] = sums.mu;
        if (coulomb)
            wallContact_[i] = {Eigen::Map<const Vec<D>>(sums.push.data()), sums.frictionBound};
        if constexpr (diffuse) {
            Tensor3& out = stressDiffusionRate_[i];
            for (int q = 0; q < L::count; ++q)
                out(L::row[q], L::col[q]) = out(L::col[q], L::row[q]) = sums.dsigma[q];
        }
    }
}

/// The Coulomb walls' friction (term::coulombFriction) from each particle's whole acceleration;
/// its slip relaxes within h / c while it sticks.
template <int D> void ElastoPlastic<D>::constrainRates(PhaseState<D>& s) {
    if (wallContact_.empty()) return;
    auto& acc = s.set.vector("acceleration");
    const auto& v = s.set.vector("velocity");
    const double rate = soundSpeed_ / kernel().h();
    const auto n = static_cast<std::ptrdiff_t>(acc.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const WallContact& c = wallContact_[i];
        acc[i] += term::coulombFriction<D>(acc[i], v[i], c.push, c.bound, rate);
    }
}

template <int D> void ElastoPlastic<D>::constitutiveRates(PhaseState<D>& s) {
    const auto sigma = stressColumns<D>(std::as_const(s.set));
    const auto rate = stressColumns<D>(s.set, true);
    auto& plasticRate = s.set.scalar(rateName(kPlasticStrain));
    const bool closure = dilatancy_->active();
    const double* phi = hasVolumeFraction_ ? s.set.scalar(kVolumeFraction).data() : nullptr;
    const double* phiPsi = nonlocal() ? s.set.scalar(kNonlocalFraction).data() : phi;
    double* rates = viscous() ? s.set.scalar(kShearRate).data() : nullptr;
    const double dt = s.lastDt;
    const bool diffuse = stressDiffusion_.active();
    const auto n = static_cast<std::ptrdiff_t>(s.set.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const DeformationRate d = deformation<D>(velocityGradient_[i]);
        const Tensor3 stress = loadTensor<D>(sigma, i);
        // The rate of simple shear, twice Eq. 7's |gamma dot|, as the viscous number takes it.
        const double shear = rates ? 2.0 * sqrtJ2(d.strain) : 0.0;
        if (rates) rates[i] = shear;
        const double psi =
            closure ? dilatancy_->angle(phiPsi[i], shear, -stress.trace() / 3.0) : 0.0;
        const StressRate r = law_->rate(stress, d, {psi, phi ? phi[i] : 1.0}, dt);
        storeTensor<D>(rate, i, diffuse ? Tensor3(r.rate + stressDiffusionRate_[i]) : r.rate);
        plasticRate[i] = r.plasticStrain;
    }
}

template <int D> double ElastoPlastic<D>::stableTimeStep(const PhaseState<D>& s) const {
    const auto& acc = s.set.vector("acceleration");
    const double h = kernel().h();
    double amax2 = 0.0, mumax = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(acc.size());
#pragma omp parallel for schedule(static) reduction(max : amax2, mumax)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        amax2 = std::max(amax2, acc[i].squaredNorm());
        mumax = std::max(mumax, maxMu_[i]);
    }
    // The acoustic (CFL) limit with the soil's sound speed sqrt(E / rho0) (seed paper Eq. 31,
    // Bui et al. 2008) and the force limit.
    const double dt =
        std::min(h / (soundSpeed_ + mumax), std::sqrt(h / std::sqrt(std::max(amax2, 1e-300))));
    return scene_.cfl * dt;
}

template <int D> double ElastoPlastic<D>::estimatedTimeStep() const {
    const double h = kernel().h();
    double dt = h / soundSpeed_;
    if (scene_.gravity.norm() > 0) dt = std::min(dt, std::sqrt(h / scene_.gravity.norm()));
    return scene_.cfl * dt;
}

template <int D> bool ElastoPlastic<D>::damping(double time) const {
    return dampingCoefficient_ > 0 && (dampingEndTime_ == 0 || time < dampingEndTime_);
}

template <int D> void ElastoPlastic<D>::stateChanged(PhaseState<D>& s) {
    const auto comp = stressColumns<D>(s.set);
    auto& plastic = s.set.scalar(kPlasticStrain);
    auto& meanStress = s.set.scalar(kMeanStress);
    auto& psiField = s.set.scalar("psi");
    const bool closure = dilatancy_->active();
    const double* rho = s.set.scalar("density").data();
    double* phi = hasVolumeFraction_ ? s.set.scalar(kVolumeFraction).data() : nullptr;
    // The grains keep their volume m / rho~_s (rho~_s = rho0 / phi0), so phi_s = rho / rho~_s:
    // bit for bit the fraction the mixture's Eq. 23 and pore pressure see (TwoFluidMixture.h).
    const double grainDensity = phi ? rho0_ / phi0_ : 0.0;
    const auto n = static_cast<std::ptrdiff_t>(s.set.size());
    if (phi) {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) phi[i] = rho[i] / grainDensity;
    }
    if (nonlocal()) averageSolidFraction(s);
    const double* phiPsi = nonlocal() ? s.set.scalar(kNonlocalFraction).data() : phi;
    const double* rates = viscous() ? s.set.scalar(kShearRate).data() : nullptr;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        Tensor3 sigma = loadTensor<D>(comp, i);
        const double shear = rates ? rates[i] : 0.0; // of the last rate evaluation
        const double psi =
            closure ? dilatancy_->angle(phiPsi[i], shear, -sigma.trace() / 3.0) : 0.0;
        plastic[i] += law_->returnToYieldSurface(sigma, {psi, phi ? phi[i] : 1.0});
        storeTensor<D>(comp, i, sigma);
        meanStress[i] = -sigma.trace() / 3.0;
        psiField[i] = psi;
    }
}

/// The (over-)non-local phi_s that psi reads (NonlocalSolidFraction.h), over the soil's own
/// lists.
template <int D> void ElastoPlastic<D>::averageSolidFraction(PhaseState<D>& s) {
    const auto& rho = s.set.scalar("density");
    const auto& m = s.set.scalar("mass");
    volumeScratch_.resize(rho.size());
    for (std::size_t i = 0; i < rho.size(); ++i) volumeScratch_[i] = m[i] / rho[i];
    const bool periodic = scene_.grid->anyPeriodic();
    withBool(periodic, [&](auto PER) {
        nonlocalAverage<D, PER.value>(
            kernel(), PeriodicImage<D, PER.value>(*scene_.grid), s.set.position().data(),
            volumeScratch_.data(), s.lists(s.self, s.self), passes_, s.set.scalar(kVolumeFraction),
            s.set.scalar(kNonlocalFraction), averageScratch_);
    });
    overNonlocal(dilatancy_->nonlocalWeight(), s.set.scalar(kVolumeFraction),
                 s.set.scalar(kNonlocalFraction));
}

template <int D>
std::vector<std::string> ElastoPlastic<D>::describe(const std::string& name) const {
    std::vector<std::string> out;
    out.push_back(fmt::format("  {}: law {}; rho0 {} kg/m^3, sound speed sqrt(E/rho0) = {:.4g} m/s",
                              name, law_->describe(), rho0_, soundSpeed_));
    out.push_back(fmt::format("  {} dilatancy closure {}{}{}{}", name, dilatancyName_,
                              hasVolumeFraction_ ? fmt::format(", phi0 {}", phi0_) : "",
                              nonlocal() ? fmt::format(", psi from phi_s averaged over {} m "
                                                       "({:.3g} Shepard passes of the kernel), "
                                                       "weight m = {}",
                                                       dilatancy_->nonlocalLength(),
                                                       passes_.whole + passes_.fraction,
                                                       dilatancy_->nonlocalWeight())
                                         : "",
                              viscous() ? fmt::format(", phi_eq(J) at the viscous number of "
                                                      "eta_f = {} Pa s",
                                                      dilatancy_->fluidViscosity())
                                        : ""));
    std::vector<std::string> terms = {kernelGradientCorrection_
                                          ? "continuity from the corrected velocity gradient"
                                          : "continuity",
                                      "stress divergence", "Jaumann stress rate"};
    if (law_->yields()) terms.push_back("plastic return (tension cracking, stress scaling)");
    if (dilatancy_->active())
        terms.push_back(nonlocal() ? "dilatancy (psi from the skeleton's non-local phi_s)"
                                   : "dilatancy (psi from the skeleton's phi_s)");
    if (av_.active())
        terms.push_back(fmt::format("artificial viscosity {} (alpha {}, beta {}{})", avName_,
                                    av_.alpha, av_.beta, av_.walls ? ", walls" : ""));
    if (stressDiffusion_.active())
        terms.push_back(fmt::format("stress diffusion {} (delta {})", stressDiffusionName_,
                                    stressDiffusion_.delta));
    if (artificialStress_.active())
        terms.push_back(fmt::format("artificial stress {} (epsilon {}, n {})", stressName_,
                                    artificialStress_.epsilon, artificialStress_.exponent));
    if (dampingCoefficient_ > 0)
        terms.push_back(fmt::format(
            "damping {} 1/s{}", dampingCoefficient_,
            dampingEndTime_ > 0 ? fmt::format(" until t = {} s", dampingEndTime_) : ""));
    if (scene_.gravity.norm() > 0) terms.push_back("gravity");
    out.push_back(fmt::format("  {} active terms: {}", name, fmt::join(terms, ", ")));
    withSoilTerms(false, av_.active(), av_.active() && av_.walls, artificialStress_.active(),
                  stressDiffusion_.active(), kernelGradientCorrection_, [&](auto, auto selection) {
                      using Select = decltype(selection);
                      out.push_back(fmt::format("  {0} pair loop ({0} <- {0}): {1}", name,
                                                fmt::join(Select::Own::names(), ", ")));
                      out.push_back(fmt::format("  {0} pair loop ({0} <- walls): {1}", name,
                                                fmt::join(Select::Walls::names(), ", ")));
                  });
    return out;
}

// The sets hold the stress and every integrator copy as fields; the rest of the state that
// outlives a step is the clock (damping ends at dampingEndTime), the last step (the
// constitutive rates use it), the once-only warning's counter, and the neighbour lists with the
// positions they were built at (rebuilding them on restart would re-sort the soil and change the
// order of the sums).
template <int D> std::string ElastoPlastic<D>::timeStepLimit(const ParticleSet<D>& phase) const {
    return largestMagnitude(phase, "acceleration", "phase");
}

template class ElastoPlastic<2>;
template class ElastoPlastic<3>;

TFSPH_REGISTER_DIM(Material, ElastoPlastic, "elastoPlastic",
                   "soil: elasto-plastic continuum with a soil law (Eqs. 10-17, 22)")

} // namespace tfsph
