#include "solvers/SoilSolver.h"

#include "core/Checkpoint.h"
#include "core/Defaults.h"
#include "core/Log.h"
#include "core/Registry.h"
#include "io/VtkOutput.h"
#include "io/shapes/Shape.h"
#include "solvers/SceneSetup.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

namespace tfsph {

namespace {
constexpr const char* kPlasticStrain = "plasticStrain";
constexpr const char* kVolumeFraction = "phi";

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

template <int D> Tensor3 SoilSolver<D>::stress(const ParticleSet<D>& set, std::size_t i) {
    return loadTensor<D>(stressColumns<D>(set), i);
}

template <int D>
SoilSolver<D>::SoilSolver(const Case& c, const PhaseDefinition& phase)
    : phaseName_(phase.name), checks_(c.controlDict()), soil_(phase.name) {
    gravity_ = c.phaseProperties().getVec<D>("gravity");
    readPhase(phase.properties);
    readSchemes(c.sphSchemes(), phase.schemes);
    buildParticles(c.geometry(), c.boundaryConditions());
    schemes_.integrator->prepare(*this);
    lastDt_ = estimatedTimeStep();
    stateChanged();
}

template <int D> void SoilSolver<D>::readPhase(const Dictionary& soil) {
    rho0_ = soil.get<double>("rho0", allowed::positive());
    Dictionary lawDict = soil.sub("law");
    law_ = Registry<SoilLaw>::instance().create(lawDict);
    law_->setDimension(D);
    soundSpeed_ = std::sqrt(law_->youngsModulus() / rho0_);
    Dictionary dilatancyDict = soil.sub("dilatancy");
    dilatancy_ = Registry<Dilatancy>::instance().create(dilatancyDict);
    dilatancyName_ = dilatancyDict.get<std::string>("type");
    // phi0 is required where the closure evolves it, and optional (output only) otherwise.
    hasVolumeFraction_ = dilatancy_->evolves() || soil.has("phi0");
    if (hasVolumeFraction_) phi0_ = soil.get<double>("phi0", allowed::range(0.0, 1.0, true, true));
    dampingCoefficient_ = soil.get<double>("dampingCoefficient", allowed::nonNegative());
    dampingEndTime_ = soil.get<double>("dampingEndTime", allowed::nonNegative());
}

template <int D>
void SoilSolver<D>::readSchemes(const Dictionary& schemes, const Dictionary& soil) {
    schemes_ = readCommonSchemes<D>(schemes);
    Dictionary avDict = soil.sub("artificialViscosity");
    av_ = Registry<ArtificialViscosity>::instance().create(avDict)->coefficients();
    avName_ = avDict.get<std::string>("type");
    Dictionary stressDict = soil.sub("artificialStress");
    artificialStress_ = Registry<ArtificialStress>::instance().create(stressDict)->coefficients();
    stressName_ = stressDict.get<std::string>("type");
    requestedTimeStep_ = soil.get<double>("timeStep", allowed::nonNegative());
    Dictionary diffusionDict = soil.sub("stressDiffusion");
    stressDiffusion_ = Registry<DensityDiffusion>::instance().create(diffusionDict)->coefficients();
    stressDiffusionName_ = diffusionDict.get<std::string>("type");
    if (stressDiffusion_.hydrostaticCorrection)
        diffusionDict.fail("type", fmt::format("'{}' corrects a hydrostatic density field and does "
                                               "not apply to stress; allowed: MolteniColagrossi, "
                                               "none",
                                               stressDiffusionName_));
}

template <int D> void SoilSolver<D>::addStressFields(ParticleSet<D>& set, bool rates) {
    for (int k = 0; k < StressLayout<D>::count; ++k) {
        set.addScalar(StressLayout<D>::names[k]);
        if (rates) set.addScalar(rateName(StressLayout<D>::names[k]));
    }
}

template <int D>
void SoilSolver<D>::buildParticles(const Dictionary& geometry, const Dictionary& bcs) {
    dx_ = geometry.get<double>("particleSpacing", allowed::positive());
    kernel_ = KernelTable(*schemes_.kernel, schemes_.hdx * dx_, D);
    const int layers = static_cast<int>(std::ceil(kernel_.supportRadius() / dx_ - 1e-9));
    const ShapeContext ctx{dx_, layers};
    grid_ = buildGrid<D>(geometry.sub("domain"), bcs, kernel_.supportRadius());
    buildSoilBlocks(geometry, ctx);
    auto walls = buildWallSets<D>(geometry, bcs, ctx, grid_, {phaseName_}, nextId_);
    walls_ = std::move(walls.sets);
    wallInteraction_ = std::move(walls.interaction);
    wallBcNames_ = std::move(walls.bcNames);
    const double volume = std::pow(dx_, D);
    for (auto& w : walls_) {
        w.addScalar("density", rho0_);
        auto& m = w.scalar("mass");
        std::fill(m.begin(), m.end(), rho0_ * volume);
        w.addVector("mirrorVelocity");
        addStressFields(w, false);
    }
    checkParticles();
    checkOverlap<D>(grid_, soil_, walls_, dx_);
    // Walls are fixed: the lists sort them by cell once, here.
    wallStressOverRho2_.resize(walls_.size());
    std::vector<ParticleSet<D>*> fixed;
    for (auto& w : walls_) fixed.push_back(&w);
    lists_.attach(grid_, kernel_.supportRadius(), {&soil_}, fixed, false);
}

template <int D>
void SoilSolver<D>::buildSoilBlocks(const Dictionary& geometry, const ShapeContext& ctx) {
    for (const char* f : {"density", "densityRate", "pressure", "psi", kPlasticStrain})
        soil_.addScalar(f);
    soil_.addScalar(rateName(kPlasticStrain));
    if (hasVolumeFraction_) soil_.addScalar(kVolumeFraction);
    if (dilatancy_->evolves()) soil_.addScalar(rateName(kVolumeFraction));
    soil_.addVector("acceleration");
    addStressFields(soil_, true);
    const YAML::Node geometryDefaults = Defaults::dictionary("geometry");
    for (const auto& block : geometry.list("blocks", geometryDefaults["blockEntry"])) {
        const auto phase = block.get<std::string>("phase");
        if (phase != phaseName_)
            block.fail("phase", fmt::format("unknown phase '{}'; phases of this case: {}", phase,
                                            phaseName_));
        auto pts = Registry<Shape<D>>::instance().create(block, "shape")->generate(ctx);
        const auto name = block.get<std::string>("name");
        if (pts.empty())
            block.fail("name", fmt::format("block '{}' holds no particles (is it smaller than "
                                           "particleSpacing?)",
                                           name));
        checkInsideDomain(grid_, block, name, pts);
        const std::size_t first = soil_.size();
        soil_.append(pts, nextId_);
        nextId_ += static_cast<Index>(pts.size());
        initialStress(block, first, soil_.size());
        blocks_.push_back({name, pts.size()});
    }
    if (soil_.size() == 0)
        geometry.fail("blocks", "no soil particles: the list of blocks is empty");
    const double volume = std::pow(dx_, D);
    auto& rho = soil_.scalar("density");
    auto& m = soil_.scalar("mass");
    std::fill(rho.begin(), rho.end(), rho0_);
    std::fill(m.begin(), m.end(), rho0_ * volume);
    if (hasVolumeFraction_) {
        auto& phi = soil_.scalar(kVolumeFraction);
        std::fill(phi.begin(), phi.end(), phi0_);
    }
}

template <int D>
void SoilSolver<D>::initialStress(const Dictionary& block, std::size_t first, std::size_t last) {
    using L = StressLayout<D>;
    const auto values = block.get<std::vector<double>>("initialStress");
    if (!values.empty() && static_cast<int>(values.size()) != L::count)
        block.fail("initialStress",
                   fmt::format("expected {} components [{}] in Pa ({}D), found {}", L::count,
                               D == 2 ? "xx, yy, zz, xy" : "xx, yy, zz, xy, xz, yz", D,
                               values.size()));
    for (int k = 0; k < static_cast<int>(values.size()); ++k) {
        auto& f = soil_.scalar(L::names[k]);
        std::fill(f.begin() + first, f.begin() + last, values[k]);
    }
    const Dictionary geostatic = block.sub("geostatic");
    if (geostatic.has("K0")) addGeostaticStress(geostatic, first, last);
}

template <int D>
void SoilSolver<D>::addGeostaticStress(const Dictionary& geostatic, std::size_t first,
                                       std::size_t last) {
    const double K0 = geostatic.get<double>("K0", allowed::positive());
    const double g = gravity_.norm();
    if (g <= 0)
        geostatic.fail("K0", "a geostatic start needs gravity (constant/phaseProperties "
                             "gravity is zero)");
    // The block at rest behind its supports: below its surface s (half a spacing above its top
    // row, as the hydrostatic water start) the vertical stress carries the weight above,
    // sigma_v = -rho0 |g| (s - z), and every horizontal direction (sigma_zz of plane strain too)
    // K0 sigma_v.
    const Vec<D> up = -gravity_ / g;
    const auto& x = soil_.position();
    const double surface = blockSurface<D>(x, first, last, up, dx_);
    Vec<3> up3 = Vec<3>::Zero();
    up3.template head<D>() = up;
    const Tensor3 direction =
        K0 * (Tensor3::Identity() - up3 * up3.transpose()) + up3 * up3.transpose();
    const auto comp = stressColumns<D>(soil_);
    for (std::size_t i = first; i < last; ++i) {
        const double sigmaV = -rho0_ * g * (surface - x[i].dot(up));
        storeTensor<D>(comp, i, loadTensor<D>(comp, i) + sigmaV * direction);
    }
}

template <int D> std::vector<IntegratedSet<D>> SoilSolver<D>::integratedSets() {
    IntegratedSet<D> s{&soil_, true};
    for (int k = 0; k < StressLayout<D>::count; ++k) s.scalars.push_back(StressLayout<D>::names[k]);
    s.scalars.push_back(kPlasticStrain);
    if (dilatancy_->evolves()) s.scalars.push_back(kVolumeFraction);
    return {s};
}

template <int D> void SoilSolver<D>::computeRates() {
    bool periodic = false;
    for (int d = 0; d < D; ++d) periodic = periodic || grid_.periodic(d);
    {
        ScopedPhase t(times_, Phase::neighbours);
        lists_.update();
    }
    {
        ScopedPhase t(times_, Phase::wallLoop);
        for (std::size_t w = 0; w < walls_.size(); ++w)
            periodic ? wallStress<true>(w) : wallStress<false>(w);
    }
    {
        ScopedPhase t(times_, Phase::soilLoop);
        prepareParticleTerms();
        periodic ? soilRates<true>() : soilRates<false>();
    }
    ScopedPhase t(times_, Phase::soilLaw);
    constitutiveRates();
}

namespace {

/// The nearest periodic image of x_j seen from x_i, as x_i - (x_j + shift) with the shift of
/// the cell search (+-L along a periodic axis where the pair is farther apart than L/2), so a
/// pair gives the same bits as through CellList::forCandidates. Compiled out (PER = false) in a
/// domain without periodic axes.
template <int D, bool PER> struct PeriodicImage {
    std::array<double, D> period{}, half{};
    explicit PeriodicImage(const Grid<D>& g) {
        for (int d = 0; d < D; ++d) {
            period[d] = g.periodic(d) ? g.length(d) : 0.0;
            half[d] = g.periodic(d) ? 0.5 * g.length(d) : std::numeric_limits<double>::infinity();
        }
    }
    /// Component d of the image's x_i - x_j.
    double component(double xi, double xj, int d) const {
        if constexpr (!PER) {
            return xi - xj;
        } else {
            const double e = xi - xj;
            const double shift = e > half[d] ? period[d] : (e < -half[d] ? -period[d] : 0.0);
            return xi - (xj + shift);
        }
    }
    Vec<D> operator()(const Vec<D>& xi, const Vec<D>& xj) const {
        if constexpr (!PER) {
            return xi - xj;
        } else {
            Vec<D> shift;
            for (int d = 0; d < D; ++d) {
                const double e = xi[d] - xj[d];
                shift[d] = e > half[d] ? period[d] : (e < -half[d] ? -period[d] : 0.0);
            }
            return xi - (xj + shift);
        }
    }
};

} // namespace

template <int D> void SoilSolver<D>::prepareParticleTerms() {
    const auto& rho = soil_.scalar("density");
    const auto n = static_cast<std::ptrdiff_t>(soil_.size());
    stressOverRho2_.resize(n);
    artificialStressTerm_.assign(n, Mat::Zero());
    const double eps = artificialStress_.epsilon;
    const auto sigma = stressColumns<D>(std::as_const(soil_));
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Mat s = inPlane<D>(loadTensor<D>(sigma, i));
        const double inv = 1.0 / (rho[i] * rho[i]);
        stressOverRho2_[i] = s * inv;
        if (!artificialStress_.active()) continue;
        // Gray, Monaghan & Swift (2001): -epsilon sigma'/rho^2 on each tensile principal stress.
        Eigen::SelfAdjointEigenSolver<Mat> eig(s);
        Vec<D> r = Vec<D>::Zero();
        for (int d = 0; d < D; ++d)
            if (eig.eigenvalues()[d] > 0) r[d] = -eps * eig.eigenvalues()[d] * inv;
        artificialStressTerm_[i] =
            eig.eigenvectors() * r.asDiagonal() * eig.eigenvectors().transpose();
    }
}

template <int D> template <bool PER> void SoilSolver<D>::wallStress(std::size_t w) {
    auto& set = walls_[w];
    const auto& x = set.position();
    const auto& v = set.vector("velocity");
    auto& vMirror = set.vector("mirrorVelocity");
    const auto& sx = soil_.position();
    const auto& sv = soil_.vector("velocity");
    const auto& srho = soil_.scalar("density");
    const auto comp = stressColumns<D>(std::as_const(soil_));
    const auto wcomp = stressColumns<D>(set);
    auto& out = wallStressOverRho2_[w];
    const bool noSlip = wallInteraction_[w].noSlip;
    const double R2 = kernel_.radius2(), rhoW2 = rho0_ * rho0_;
    const Vec<D> g = gravity_;
    const NeighbourList& list = lists_(1 + w, 0);
    const PeriodicImage<D, PER> image(grid_);
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    out.resize(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        double wsum = 0.0, weight = 0.0;
        Tensor3 sigma = Tensor3::Zero();
        Vec<D> vsum = Vec<D>::Zero(), towardsSoil = Vec<D>::Zero();
        const Vec<D> xi = x[i];
        const std::uint32_t* js = list.begin(i);
        const std::size_t count = list.size(i);
        for (std::size_t t = 0; t < count; ++t) {
            // Entries in the skin, beyond the support, add exactly zero (no branch per pair).
            const std::uint32_t j = js[t];
            const Vec<D> dxv = image(xi, sx[j]);
            const double r2 = dxv.squaredNorm(), in = r2 < R2 ? 1.0 : 0.0;
            double wk, F;
            kernel_.eval(r2 < R2 ? r2 : 0.0, wk, F);
            wk *= in;
            wsum += wk;
            sigma += wk * loadTensor<D>(comp, j);
            weight += wk * srho[j] * g.dot(dxv);
            vsum += wk * sv[j];
            towardsSoil -= wk * dxv;
        }
        Tensor3 t = Tensor3::Zero();
        Vec<D> u = Vec<D>::Zero(), normal = Vec<D>::Zero();
        if (wsum > 0) {
            // Adami et al. (2012) in tensor form: the Shepard average of the soil stress plus the
            // weight of the soil between it and the wall particle.
            t = (sigma - weight * Tensor3::Identity()) / wsum;
            u = vsum / wsum - v[i];
            normal = towardsSoil.normalized();
        }
        Vec<D> mirrored = -u; // no-slip: the soil's velocity relative to the wall reversed
        if (!noSlip) {
            // Free slip: only the normal components reverse, so the wall adds no shear, and its
            // stress carries the normal traction n.sigma.n alone.
            mirrored = u - 2.0 * u.dot(normal) * normal;
            Tensor3 nn = Tensor3::Zero();
            nn.template topLeftCorner<D, D>() = normal * normal.transpose();
            t = t.cwiseProduct(nn).sum() * Tensor3::Identity();
        }
        storeTensor<D>(wcomp, i, t);
        out[i] = inPlane<D>(t) / rhoW2;
        vMirror[i] = v[i] + mirrored;
    }
}

template <int D> template <bool PER> void SoilSolver<D>::soilRates() {
    const auto& x = soil_.position();
    const auto& v = soil_.vector("velocity");
    const auto& rho = soil_.scalar("density");
    const auto& m = soil_.scalar("mass");
    auto& acc = soil_.vector("acceleration");
    auto& drho = soil_.scalar("densityRate");
    const double h = kernel_.h(), eta2 = 0.01 * h * h, R2 = kernel_.radius2();
    const double alpha = av_.alpha, beta = av_.beta, c = soundSpeed_;
    const bool av = av_.active(), avWalls = av && av_.walls;
    const bool stressTerm = artificialStress_.active();
    const bool diffuse = stressDiffusion_.active();
    const double diffusion = 2.0 * stressDiffusion_.delta * h * soundSpeed_;
    const auto sigma = stressColumns<D>(std::as_const(soil_));
    stressDiffusionRate_.assign(diffuse ? x.size() : 0, Tensor3::Zero());
    const int exponent = artificialStress_.exponent;
    double w0 = 1.0, unusedF;
    kernel_.eval(dx_ * dx_, w0, unusedF);
    const Vec<D> g = gravity_;
    const double damp = damping() ? dampingCoefficient_ : 0.0;
    // The wall fields the loop reads, looked up once rather than per particle.
    struct WallFields {
        const Vec<D>*x, *v, *vMirror;
        const double* m;
    };
    std::vector<WallFields> walls;
    for (const auto& set : walls_)
        walls.push_back({set.position().data(), set.vector("velocity").data(),
                         set.vector("mirrorVelocity").data(), set.scalar("mass").data()});
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    velocityGradient_.resize(n);
    maxMu_.resize(n);
    const NeighbourList& own = lists_(0, 0);
    const PeriodicImage<D, PER> image(grid_);
    // Monaghan's artificial viscosity with the soil's sound speed, as a pressure-like term;
    // `in` (0 beyond the support) keeps skin entries out of the time step's mu maximum.
    auto viscous = [&](double vr, double r2, double rhoBar, double in, double& mui) {
        const double mu = h * vr / (r2 + eta2);
        mui = std::max(mui, in * std::abs(mu));
        return vr < 0 ? (-alpha * c * mu + beta * mu * mu) / rhoBar : 0.0;
    };
    // W and F at r2, both 0 for list entries in the skin beyond the support: they then add
    // exactly zero to every sum (every term carries F or W), with no branch per pair.
    auto kernelAt = [&](double r2, double& wk, double& F, double& in) {
        in = r2 < R2 ? 1.0 : 0.0;
        kernel_.eval(r2 < R2 ? r2 : 0.0, wk, F);
        wk *= in;
        F *= in;
    };
    using L = StressLayout<D>;
    // Plain scalars per pair (no Eigen temporaries, which the compiler spilled to the stack in
    // the periodic loop), the same operations in the same order as the Eigen expressions of the
    // cell-search loop this replaces.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        std::array<double, D> ai{};
        std::array<std::array<double, D>, D> gradV{};
        double di = 0.0, mui = 0.0;
        const Vec<D> xi = x[i], vi = v[i];
        const double rhoi = rho[i];
        const Mat Si = stressOverRho2_[i], Ri = artificialStressTerm_[i];
        std::array<double, 6> sigmai{}, dsigma{};
        if (diffuse)
            for (int k = 0; k < L::count; ++k) sigmai[k] = sigma[k][i];
        const std::uint32_t* js = own.begin(i);
        const std::size_t count = own.size(i);
        for (std::size_t t = 0; t < count; ++t) {
            const std::uint32_t j = js[t]; // the list holds no self pair
            std::array<double, D> e, gw, vij;
            double r2 = 0.0;
            for (int d = 0; d < D; ++d) {
                e[d] = image.component(xi[d], x[j][d], d);
                r2 += e[d] * e[d];
            }
            double wk, F, in;
            kernelAt(r2, wk, F, in);
            double vg = 0.0, vr = 0.0;
            for (int d = 0; d < D; ++d) {
                gw[d] = F * e[d];
                vij[d] = vi[d] - v[j][d];
                vg += vij[d] * gw[d];
                vr += vij[d] * e[d];
            }
            const double mj = m[j], rhoj = rho[j], volj = mj / rhoj;
            di += mj * vg;
            for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b) gradV[a][b] -= (volj * vij[a]) * gw[b];
            const Mat& Sj = stressOverRho2_[j];
            std::array<std::array<double, D>, D> M; // Eq. 22, first sum
            for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b) M[a][b] = Si(a, b) + Sj(a, b);
            if (av) {
                const double pi = viscous(vr, r2, 0.5 * (rhoi + rhoj), in, mui);
                for (int d = 0; d < D; ++d) M[d][d] -= pi;
            }
            // (W^n is 0 beyond the support: pow is skipped there, the result is the same.)
            if (stressTerm && in > 0) {
                const double f = std::pow(wk / w0, exponent);
                const Mat& Rj = artificialStressTerm_[j];
                for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b) M[a][b] += f * (Ri(a, b) + Rj(a, b));
            }
            for (int a = 0; a < D; ++a) {
                double s = 0.0;
                for (int b = 0; b < D; ++b) s += M[a][b] * gw[b];
                ai[a] += mj * s;
            }
            // delta-SPH diffusion of the stress (Molteni & Colagrossi 2009 form): damps the
            // particle-scale stress noise that otherwise weakens the soil locally.
            if (diffuse) {
                const double k = diffusion * F * mj / rhoj;
                for (int q = 0; q < L::count; ++q) dsigma[q] -= k * (sigma[q][j] - sigmai[q]);
            }
        }
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            const Vec<D>*wx = walls[w].x, *wv = walls[w].v, *wvMirror = walls[w].vMirror;
            const double* wm = walls[w].m;
            const Mat* wS = wallStressOverRho2_[w].data();
            const NeighbourList& list = lists_(0, 1 + w);
            const std::uint32_t* wjs = list.begin(i);
            const std::size_t wcount = list.size(i);
            for (std::size_t t = 0; t < wcount; ++t) {
                const std::uint32_t j = wjs[t];
                std::array<double, D> e, gw, vij;
                double r2 = 0.0;
                for (int d = 0; d < D; ++d) {
                    e[d] = image.component(xi[d], wx[j][d], d);
                    r2 += e[d] * e[d];
                }
                double wk, F, in;
                kernelAt(r2, wk, F, in);
                double vg = 0.0, vr = 0.0;
                for (int d = 0; d < D; ++d) {
                    gw[d] = F * e[d];
                    vij[d] = vi[d] - wv[j][d];
                    vg += vij[d] * gw[d];
                    vr += vij[d] * e[d];
                }
                const double mj = wm[j], volj = mj / rho0_;
                di += mj * vg;
                // The wall's mirrored velocity: the soil shears against a no-slip wall and is
                // only compressed by a free-slip one.
                for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b)
                        gradV[a][b] -= (volj * (vi[a] - wvMirror[j][a])) * gw[b];
                const Mat& Sj = wS[j];
                std::array<std::array<double, D>, D> M;
                for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b) M[a][b] = Si(a, b) + Sj(a, b);
                if (avWalls) {
                    const double pi = viscous(vr, r2, 0.5 * (rhoi + rho0_), in, mui);
                    for (int d = 0; d < D; ++d) M[d][d] -= pi;
                }
                for (int a = 0; a < D; ++a) {
                    double s = 0.0;
                    for (int b = 0; b < D; ++b) s += M[a][b] * gw[b];
                    ai[a] += mj * s;
                }
            }
        }
        for (int d = 0; d < D; ++d) acc[i][d] = (ai[d] + g[d]) - damp * vi[d];
        drho[i] = di;
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) velocityGradient_[i](a, b) = gradV[a][b];
        maxMu_[i] = mui;
        if (diffuse) {
            Tensor3& out = stressDiffusionRate_[i];
            for (int q = 0; q < L::count; ++q)
                out(L::row[q], L::col[q]) = out(L::col[q], L::row[q]) = dsigma[q];
        }
    }
}

template <int D> void SoilSolver<D>::constitutiveRates() {
    const auto sigma = stressColumns<D>(std::as_const(soil_));
    const auto rate = stressColumns<D>(soil_, true);
    auto& plasticRate = soil_.scalar(rateName(kPlasticStrain));
    const bool evolves = dilatancy_->evolves();
    const double* phi = hasVolumeFraction_ ? soil_.scalar(kVolumeFraction).data() : nullptr;
    double* phiRate = evolves ? soil_.scalar(rateName(kVolumeFraction)).data() : nullptr;
    const double dt = lastDt_;
    const bool diffuse = stressDiffusion_.active();
    const auto n = static_cast<std::ptrdiff_t>(soil_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const DeformationRate d = deformation<D>(velocityGradient_[i]);
        const double psi = evolves ? dilatancy_->angle(phi[i]) : 0.0;
        const StressRate r = law_->rate(loadTensor<D>(sigma, i), d, psi, dt);
        storeTensor<D>(rate, i, diffuse ? Tensor3(r.rate + stressDiffusionRate_[i]) : r.rate);
        plasticRate[i] = r.plasticStrain;
        if (evolves)
            phiRate[i] =
                dilatancy_->volumeFractionRate(phi[i], sqrtJ2(d.strain)); // |gamma dot|, Eq. 7
    }
}

template <int D> double SoilSolver<D>::stableTimeStep() const {
    const auto& acc = soil_.vector("acceleration");
    const double h = kernel_.h();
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
    return schemes_.cfl * dt;
}

template <int D> double SoilSolver<D>::estimatedTimeStep() const {
    const double h = kernel_.h();
    double dt = h / soundSpeed_;
    if (gravity_.norm() > 0) dt = std::min(dt, std::sqrt(h / gravity_.norm()));
    return schemes_.cfl * dt;
}

template <int D> bool SoilSolver<D>::damping() const {
    return dampingCoefficient_ > 0 && (dampingEndTime_ == 0 || time_ < dampingEndTime_);
}

template <int D> void SoilSolver<D>::stateChanged() {
    for (auto& xi : soil_.position()) grid_.wrap(xi);
    if (checks_.removeEscaped) removeEscaped(soil_, "phase", grid_);
    checkParticles();
    const auto comp = stressColumns<D>(soil_);
    auto& plastic = soil_.scalar(kPlasticStrain);
    auto& pressure = soil_.scalar("pressure");
    auto& psiField = soil_.scalar("psi");
    const bool evolves = dilatancy_->evolves();
    const double* phi = hasVolumeFraction_ ? soil_.scalar(kVolumeFraction).data() : nullptr;
    const auto n = static_cast<std::ptrdiff_t>(soil_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const double psi = evolves ? dilatancy_->angle(phi[i]) : 0.0;
        Tensor3 s = loadTensor<D>(comp, i);
        plastic[i] += law_->returnToYieldSurface(s, psi);
        storeTensor<D>(comp, i, s);
        pressure[i] = -s.trace() / 3.0;
        psiField[i] = psi;
    }
}

template <int D> void SoilSolver<D>::checkParticles() const {
    const double minDensity = checks_.minDensityRatio * rho0_;
    checkSet(soil_, "phase", grid_, minDensity);
    for (const auto& w : walls_) checkSet(w, "wall set", grid_, minDensity);
}

template <int D> double SoilSolver<D>::advance(double dtMax) {
    const auto start = PhaseTimes::Clock::now();
    auto rates = [&] {
        double s = 0.0;
        for (Phase p : {Phase::neighbours, Phase::wallLoop, Phase::soilLoop, Phase::soilLaw})
            s += times_.seconds(p);
        return s;
    };
    const double ratesBefore = rates();
    const bool fixed = requestedTimeStep_ > 0 && requestedTimeStep_ < dtMax;
    const double dt = schemes_.integrator->advance(*this, fixed ? requestedTimeStep_ : dtMax);
    // Integration = the step minus its rate evaluations (updates, plastic return, checks).
    times_.add(Phase::integration,
               std::chrono::duration<double>(PhaseTimes::Clock::now() - start).count() -
                   (rates() - ratesBefore));
    ++steps_;
    if (fixed && dt < requestedTimeStep_ * (1.0 - 1e-12)) reportReducedStep(dt, requestedTimeStep_);
    lastDt_ = dt;
    time_ += dt;
    return dt;
}

template <int D> SoilSolver<D>::~SoilSolver() {
    times_.writeIfRequested(phaseName_.c_str(), particleCount(), steps_);
}

template <int D> void SoilSolver<D>::reportReducedStep(double dt, double requested) {
    // A fixed step above the stability limit is never run as asked: it would blow up.
    if (reducedSteps_++ == 0)
        info("Warning: system/sphSchemes: soil.timeStep {:.4g} s exceeds the stable time step "
             "{:.4g} s of this scene (cfl {} x h / (sound speed sqrt(E/rho0) = {:.4g} m/s), and "
             "the force limit): steps are reduced to the stable one",
             requested, dt, schemes_.cfl, soundSpeed_);
}

template <int D> void SoilSolver<D>::write(PvdCollection& pvd, double time, int index) const {
    ScopedPhase timer(times_, Phase::output);
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, std::string>> files;
    const TensorOutput stressOut{
        "stress", D == 2 ? std::array<std::string, 9>{"stress_xx", "stress_xy", "", "stress_xy",
                                                      "stress_yy", "", "", "", "stress_zz"}
                         : std::array<std::string, 9>{"stress_xx", "stress_xy", "stress_xz",
                                                      "stress_xy", "stress_yy", "stress_yz",
                                                      "stress_xz", "stress_yz", "stress_zz"}};
    auto one = [&](const ParticleSet<D>& set, std::vector<std::string> scalars) {
        fs::create_directories(fs::path(pvd.dir()) / set.name());
        std::string rel = fmt::format("{}/{}_{:06d}.vtp", set.name(), set.name(), index);
        writeVtp<D>((fs::path(pvd.dir()) / rel).string(), set, scalars, {"velocity"}, {stressOut});
        files.emplace_back(set.name(), rel);
    };
    std::vector<std::string> scalars = {"pressure", "density", "mass", kPlasticStrain, "psi"};
    if (hasVolumeFraction_) scalars.push_back(kVolumeFraction);
    one(soil_, scalars);
    for (const auto& w : walls_) one(w, {"mass"});
    pvd.add(time, files);
}

template <int D> std::size_t SoilSolver<D>::particleCount() const {
    std::size_t n = soil_.size();
    for (const auto& w : walls_) n += w.size();
    return n;
}

template <int D> std::vector<BlockCount> SoilSolver<D>::blocks() const {
    std::vector<BlockCount> out{{soil_.name(), "phase " + phaseName_, soil_.size()}};
    for (const auto& b : blocks_) out.push_back({"  " + b.name, "geometry block", b.particles});
    for (std::size_t w = 0; w < walls_.size(); ++w)
        out.push_back({walls_[w].name(),
                       "wall (" + wallBcNames_[w] +
                           (wallInteraction_[w].noSlip ? ", no-slip" : ", free-slip") + ")",
                       walls_[w].size()});
    return out;
}

template <int D> std::vector<std::string> SoilSolver<D>::describe() const {
    std::vector<std::string> out;
    out.push_back(fmt::format("Scene: {}D, phases: {} (elastoPlastic, dry), wall sets: {}", D,
                              phaseName_, walls_.size()));
    out.push_back(fmt::format("  {}: law {}; rho0 {} kg/m^3, sound speed sqrt(E/rho0) = {:.4g} m/s",
                              phaseName_, law_->describe(), rho0_, soundSpeed_));
    out.push_back(fmt::format("  dilatancy closure {}{}", dilatancyName_,
                              hasVolumeFraction_ ? fmt::format(", phi0 {}", phi0_) : ""));
    out.push_back(
        fmt::format("  kernel {} with h = {} dx = {:.6g} m (dx = {:.6g} m), support {:.6g} m",
                    schemes_.kernelName, schemes_.hdx, kernel_.h(), dx_, kernel_.supportRadius()));
    out.push_back(
        fmt::format("  time integration {}, cfl {}", schemes_.integratorName, schemes_.cfl));
    std::vector<std::string> terms = {"continuity", "stress divergence", "Jaumann stress rate"};
    if (law_->yields()) terms.push_back("plastic return (tension cracking, stress scaling)");
    if (dilatancy_->evolves()) terms.push_back("dilatancy (volume fraction)");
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
    if (gravity_.norm() > 0) terms.push_back("gravity");
    out.push_back(fmt::format("  active terms: {}", fmt::join(terms, ", ")));
    return out;
}

// The sets hold the stress and every integrator copy as fields; the rest of the state that
// outlives a step is the clock (damping ends at dampingEndTime), the last step (the
// constitutive rates use it), the once-only warning's counter, and the neighbour lists with the
// positions they were built at (rebuilding them on restart would re-sort the soil and change the
// order of the sums).
template <int D> void SoilSolver<D>::saveState(CheckpointWriter& out) const {
    out.set(soil_);
    for (const auto& w : walls_) out.set(w);
    out.integer("SoilSolver.nextId", nextId_);
    out.scalar("SoilSolver.time", time_);
    out.scalar("SoilSolver.lastDt", lastDt_);
    out.integer("SoilSolver.reducedSteps", reducedSteps_);
    schemes_.integrator->saveState(out);
    lists_.save(out, "SoilSolver.neighbourLists");
}

template <int D> void SoilSolver<D>::loadState(CheckpointReader& in) {
    in.set(soil_);
    for (auto& w : walls_) in.set(w);
    nextId_ = in.integer("SoilSolver.nextId");
    time_ = in.scalar("SoilSolver.time");
    lastDt_ = in.scalar("SoilSolver.lastDt");
    reducedSteps_ = in.integer("SoilSolver.reducedSteps");
    schemes_.integrator->loadState(in);
    lists_.load(in, "SoilSolver.neighbourLists");
}

template <int D> std::string SoilSolver<D>::timeStepLimit() const {
    return largestMagnitude(soil_, "acceleration", "phase");
}

template class SoilSolver<2>;
template class SoilSolver<3>;

} // namespace tfsph
