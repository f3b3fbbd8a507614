#include "solvers/FluidSolver.h"

#include "core/Checkpoint.h"
#include "core/Defaults.h"
#include "core/Log.h"
#include "core/Registry.h"
#include "io/VtkOutput.h"
#include "io/shapes/Shape.h"
#include "models/viscosity/LaminarViscosity.h"

#include <cmath>
#include <filesystem>
#include <limits>

namespace tfsph {

template <int D> FluidSolver<D>::FluidSolver(const Case& c) : checks_(c.controlDict()) {
    readPhase(c.phaseProperties());
    readSchemes(c.sphSchemes());
    buildParticles(c.geometry(), c.boundaryConditions());
    integrator_->prepare(*this);
    stateChanged();
}

template <int D> void FluidSolver<D>::readPhase(const Dictionary& phases) {
    gravity_ = phases.getVec<D>("gravity");
    Dictionary water = phases.sub(phaseName_);
    if (!phases.has(phaseName_))
        phases.fail(phaseName_, "the case defines no fluid phase; add a 'water:' dictionary");
    const double rho0 = water.get<double>("rho0", allowed::positive());
    const double c0 = water.get<double>("c0", allowed::positive());
    Dictionary eosDict = water.sub("eos");
    eos_ = Registry<EquationOfState>::instance().create(eosDict);
    eosName_ = eosDict.get<std::string>("type");
    eos_->setReference(rho0, c0);
    Dictionary viscDict = water.sub("viscosity");
    nu_ = Registry<LaminarViscosity>::instance().create(viscDict)->nu();
    viscName_ = viscDict.get<std::string>("type");
}

template <int D> void FluidSolver<D>::readSchemes(const Dictionary& schemes) {
    Dictionary kernelDict = schemes.sub("kernel");
    kernelModel_ = Registry<Kernel>::instance().create(kernelDict);
    kernelName_ = kernelDict.get<std::string>("type");
    hdx_ = schemes.get<double>("hdx", allowed::range(0.5, 3.0, false, false));
    cfl_ = schemes.get<double>("cfl", allowed::range(0.0, 1.0, true, false));
    Dictionary integ = schemes.sub("timeIntegration");
    integrator_ = Registry<Integrator<D>>::instance().create(integ);
    integratorName_ = integ.get<std::string>("type");
    Dictionary avDict = schemes.sub("artificialViscosity");
    av_ = Registry<ArtificialViscosity>::instance().create(avDict)->coefficients();
    avName_ = avDict.get<std::string>("type");
    Dictionary diffDict = schemes.sub("densityDiffusion");
    diffusion_ = Registry<DensityDiffusion>::instance().create(diffDict)->coefficients();
    diffName_ = diffDict.get<std::string>("type");
}

template <int D> void FluidSolver<D>::addFields(ParticleSet<D>& set) {
    for (const char* f : {"density", "pressure", "soundSpeed", "densityRate"}) set.addScalar(f);
    set.addVector("acceleration");
}

template <int D>
void FluidSolver<D>::buildParticles(const Dictionary& geometry, const Dictionary& bcs) {
    dx_ = geometry.get<double>("particleSpacing", allowed::positive());
    kernel_ = KernelTable(*kernelModel_, hdx_ * dx_, D);
    const int layers = static_cast<int>(std::ceil(kernel_.supportRadius() / dx_ - 1e-9));
    const ShapeContext ctx{dx_, layers};
    buildGrid(geometry.sub("domain"), bcs);
    fluidBlocks_ = buildFluidBlocks(geometry, ctx);
    buildWalls(geometry, bcs, ctx);
    initialiseDensityAndMass(fluidBlocks_);
    maxMu_.assign(fluid_.size(), 0.0);
    checkParticles();
    checkOverlap();
}

template <int D> void FluidSolver<D>::buildGrid(const Dictionary& domain, const Dictionary& bcs) {
    std::array<bool, D> periodic{};
    const std::vector<std::string> axes = {"x", "y", "z"};
    for (const auto& a : bcs.get<std::vector<std::string>>("periodic")) {
        auto it = std::find(axes.begin(), axes.begin() + D, a);
        if (it == axes.begin() + D)
            bcs.fail("periodic",
                     fmt::format("unknown axis '{}'; allowed: x, y{}", a, D == 3 ? ", z" : ""));
        periodic[it - axes.begin()] = true;
    }
    grid_ = Grid<D>(domain.getVec<D>("min"), domain.getVec<D>("max"), kernel_.supportRadius(),
                    periodic);
}

template <int D>
std::vector<typename FluidSolver<D>::FluidBlock>
FluidSolver<D>::buildFluidBlocks(const Dictionary& geometry, const ShapeContext& ctx) {
    addFields(fluid_);
    std::vector<FluidBlock> blocks;
    const YAML::Node geometryDefaults = Defaults::dictionary("geometry");
    for (const auto& block : geometry.list("blocks", geometryDefaults["blockEntry"])) {
        auto phase = block.get<std::string>("phase");
        if (phase != phaseName_)
            block.fail("phase", fmt::format("unknown phase '{}'; phases of this case: {}", phase,
                                            phaseName_));
        auto pts = Registry<Shape<D>>::instance().create(block, "shape")->generate(ctx);
        const auto name = block.get<std::string>("name");
        if (pts.empty())
            block.fail(
                "name",
                fmt::format("block '{}' holds no particles (is it smaller than particleSpacing?)",
                            name));
        checkInsideDomain(block, name, pts);
        const std::size_t first = fluid_.size();
        fluid_.append(pts, nextId_);
        nextId_ += static_cast<Index>(pts.size());
        blocks.push_back({name, first, fluid_.size(), block.get<bool>("hydrostatic")});
    }
    if (fluid_.size() == 0)
        geometry.fail("blocks", "no fluid particles: the list of blocks is empty");
    return blocks;
}

template <int D>
void FluidSolver<D>::buildWalls(const Dictionary& geometry, const Dictionary& bcs,
                                const ShapeContext& ctx) {
    for (const auto& w : geometry.list("walls")) {
        auto name = w.get<std::string>("name");
        for (const auto& existing : walls_)
            if (existing.name() == name)
                w.fail("name", fmt::format("wall set '{}' is defined twice", name));
        if (name == phaseName_ || name == "periodic")
            w.fail("name", fmt::format("a wall set cannot be named '{}' (a phase or a key of "
                                       "constant/boundaryConditions)",
                                       name));
        auto pts = Registry<Shape<D>>::instance().create(w, "shape")->generate(ctx);
        if (pts.empty()) w.fail("name", fmt::format("wall set '{}' holds no particles", name));
        checkInsideDomain(w, name, pts);
        walls_.emplace_back(name);
        addFields(walls_.back());
        walls_.back().addVector("noSlipVelocity");
        walls_.back().append(pts, nextId_);
        nextId_ += static_cast<Index>(pts.size());
        if (!bcs.has(name))
            bcs.fail(
                name,
                fmt::format("wall set '{}' (constant/geometry) has no boundary condition", name));
        Dictionary bc = bcs.sub(name);
        wallInteraction_.push_back(
            Registry<BoundaryCondition>::instance().create(bc)->interaction());
        wallBcNames_.push_back(bc.get<std::string>("type"));
    }
    wallCells_.resize(walls_.size());
}

template <int D>
void FluidSolver<D>::initialiseDensityAndMass(const std::vector<FluidBlock>& blocks) {
    // Hydrostatic start below each block's surface (half a spacing above its top row):
    // p = p0 + rho0 |g| depth, p0 the EOS's background pressure (0 for Tait); the walls take the
    // pressure of the highest hydrostatic surface.
    const double g = gravity_.norm(), rho0 = eos_->rho0(), p0 = eos_->pressure(rho0);
    const Vec<D> up = g > 0 ? Vec<D>(-gravity_ / g) : Vec<D>::Zero();
    double wallSurface = -std::numeric_limits<double>::infinity();
    auto& rho = fluid_.scalar("density");
    const auto& x = fluid_.position();
    for (const auto& b : blocks) {
        double surface = -std::numeric_limits<double>::infinity();
        for (std::size_t i = b.first; i < b.last; ++i)
            surface = std::max(surface, x[i].dot(up) + 0.5 * dx_);
        const bool hydro = b.hydrostatic && g > 0;
        if (hydro) wallSurface = std::max(wallSurface, surface);
        for (std::size_t i = b.first; i < b.last; ++i)
            rho[i] = hydro ? eos_->density(p0 + rho0 * g * (surface - x[i].dot(up))) : rho0;
    }
    for (auto& w : walls_) {
        auto& wr = w.scalar("density");
        const auto& wx = w.position();
        for (std::size_t i = 0; i < wr.size(); ++i)
            wr[i] = eos_->density(p0 + rho0 * g * std::max(0.0, wallSurface - wx[i].dot(up)));
    }
    // Mass consistent with the lattice: m = rho dx^D, so that V = m / rho = dx^D exactly and the
    // kernel sums of the initial state carry no error from the hydrostatic compression.
    const double volume = std::pow(dx_, D);
    std::vector<ParticleSet<D>*> all{&fluid_};
    for (auto& w : walls_) all.push_back(&w);
    for (auto* set : all) {
        auto& m = set->scalar("mass");
        const auto& r = set->scalar("density");
        for (std::size_t i = 0; i < m.size(); ++i) m[i] = r[i] * volume;
    }
}

template <int D>
void FluidSolver<D>::checkInsideDomain(const Dictionary& block, const std::string& name,
                                       const std::vector<Vec<D>>& pts) const {
    for (const auto& x : pts)
        for (int d = 0; d < D; ++d)
            if (x[d] < grid_.lo()[d] || x[d] > grid_.hi()[d])
                block.fail("name",
                           fmt::format("particles of '{}' lie outside the domain (a particle at "
                                       "({:.6g})); enlarge domain in constant/geometry",
                                       name, fmt::join(x.data(), x.data() + D, ", ")));
}

template <int D> void FluidSolver<D>::checkOverlap() {
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        wallCells_[w].build(grid_, walls_[w]);
        const auto& wx = walls_[w].position();
        const auto& x = fluid_.position();
        const double limit2 = 0.25 * dx_ * dx_;
        for (std::size_t i = 0; i < x.size(); ++i)
            wallCells_[w].forCandidates(
                x[i], wx.data(), [&](std::size_t, const Vec<D>&, double r2) {
                    if (r2 < limit2)
                        inputError(
                            "constant/geometry: fluid particle at ({:.6g}) overlaps wall set '{}' "
                            "(closer than half a particle spacing); move the block inside the "
                            "walls",
                            fmt::join(x[i].data(), x[i].data() + D, ", "), walls_[w].name());
                });
    }
}

template <int D> std::vector<IntegratedSet<D>> FluidSolver<D>::integratedSets() {
    std::vector<IntegratedSet<D>> out{{&fluid_, true}};
    for (auto& w : walls_) out.push_back({&w, false});
    return out;
}

template <int D> void FluidSolver<D>::computeRates() {
    fluidCells_.build(grid_, fluid_);
    for (std::size_t w = 0; w < walls_.size(); ++w) wallCells_[w].build(grid_, walls_[w]);
    for (std::size_t w = 0; w < walls_.size(); ++w) wallRates(w);
    const bool av = av_.active(), lam = nu_ > 0, diff = diffusion_.active();
    if (av && lam && diff)
        fluidRates<true, true, true>();
    else if (av && lam)
        fluidRates<true, true, false>();
    else if (av && diff)
        fluidRates<true, false, true>();
    else if (av)
        fluidRates<true, false, false>();
    else if (lam && diff)
        fluidRates<false, true, true>();
    else if (lam)
        fluidRates<false, true, false>();
    else if (diff)
        fluidRates<false, false, true>();
    else
        fluidRates<false, false, false>();
}

template <int D> template <bool AV, bool LAM, bool DIFF> void FluidSolver<D>::fluidRates() {
    const auto& x = fluid_.position();
    const auto& v = fluid_.vector("velocity");
    const auto& rho = fluid_.scalar("density");
    const auto& p = fluid_.scalar("pressure");
    const auto& c = fluid_.scalar("soundSpeed");
    const auto& m = fluid_.scalar("mass");
    auto& acc = fluid_.vector("acceleration");
    auto& drho = fluid_.scalar("densityRate");
    const double h = kernel_.h(), eta2 = 0.01 * h * h, R2 = kernel_.radius2();
    const double alpha = av_.alpha, beta = av_.beta, nu = nu_;
    const double dcoef = diffusion_.delta * h * eos_->c0();
    const double hydro =
        diffusion_.hydrostaticCorrection ? eos_->rho0() / (eos_->c0() * eos_->c0()) : 0.0;
    const Vec<D> g = gravity_;
    maxMu_.resize(x.size());
    const auto walls = wallViews(); // field pointers looked up once, not per particle
    const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        Vec<D> ai = Vec<D>::Zero();
        double di = 0.0, mui = 0.0;
        const Vec<D> xi = x[i], vi = v[i];
        const double rhoi = rho[i], ci = c[i], pi = p[i] / (rhoi * rhoi);
        fluidCells_.forCandidates(xi, x.data(), [&](std::size_t j, const Vec<D>& dxv, double r2) {
            if (r2 >= R2 || static_cast<std::ptrdiff_t>(j) == i) return;
            double w, F;
            kernel_.eval(r2, w, F);
            const Vec<D> vij = vi - v[j];
            const double vr = vij.dot(dxv), mj = m[j], rhoj = rho[j];
            di += mj * vr * F; // continuity, Eq. (18) family: drho_i = sum m_j v_ij . grad W
            double coef = pi + p[j] / (rhoj * rhoj);
            const double mu = h * vr / (r2 + eta2);
            mui = std::max(mui, std::abs(mu));
            if constexpr (AV)
                if (vr < 0)
                    coef +=
                        (-alpha * 0.5 * (ci + c[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj));
            ai -= (mj * coef * F) * dxv;
            // Morris et al. (1997) laminar term; x.gradW / r^2 = F is finite at r = 0, so the
            // usual 0.01 h^2 regulariser (a 2 % bias at h/dx = 1.5) is not needed.
            if constexpr (LAM) ai += (mj * nu * (rhoi + rhoj) / (rhoi * rhoj) * F) * vij;
            if constexpr (DIFF) {
                const double rhoH = -hydro * g.dot(dxv);
                di -= dcoef * 2.0 * ((rhoj - rhoi) - rhoH) * F * mj / rhoj;
            }
        });
        for (const auto& wall : walls) {
            const bool avWall = AV && av_.walls, lamWall = LAM && wall.noSlip;
            wall.cells->forCandidates(xi, wall.x, [&](std::size_t j, const Vec<D>& dxv, double r2) {
                if (r2 >= R2) return;
                double wk, F;
                kernel_.eval(r2, wk, F);
                const Vec<D> vij = vi - wall.v[j];
                const double vr = vij.dot(dxv), mj = wall.m[j], rhoj = wall.rho[j];
                di += mj * vr * F;
                double coef = pi + wall.p[j] / (rhoj * rhoj);
                const double mu = h * vr / (r2 + eta2);
                mui = std::max(mui, std::abs(mu));
                if (avWall && vr < 0)
                    coef += (-alpha * 0.5 * (ci + wall.c[j]) * mu + beta * mu * mu) /
                            (0.5 * (rhoi + rhoj));
                ai -= (mj * coef * F) * dxv;
                if (lamWall)
                    ai += (mj * nu * (rhoi + rhoj) / (rhoi * rhoj) * F) *
                          Vec<D>(vi - wall.vNoSlip[j]);
            });
        }
        acc[i] = ai + g;
        drho[i] = di;
        maxMu_[i] = mui;
    }
}

template <int D> std::vector<typename FluidSolver<D>::WallView> FluidSolver<D>::wallViews() const {
    std::vector<WallView> out;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        const auto& set = walls_[w];
        out.push_back({&wallCells_[w], set.position().data(), set.vector("velocity").data(),
                       set.vector("noSlipVelocity").data(), set.scalar("density").data(),
                       set.scalar("pressure").data(), set.scalar("soundSpeed").data(),
                       set.scalar("mass").data(), wallInteraction_[w].noSlip});
    }
    return out;
}

template <int D> void FluidSolver<D>::wallRates(std::size_t w) {
    auto& set = walls_[w];
    const auto& x = set.position();
    const auto& v = set.vector("velocity");
    auto& drho = set.scalar("densityRate");
    auto& vNoSlip = set.vector("noSlipVelocity");
    const auto& fx = fluid_.position();
    const auto& fv = fluid_.vector("velocity");
    const auto& fm = fluid_.scalar("mass");
    const double R2 = kernel_.radius2();
    const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        double di = 0.0, wsum = 0.0;
        Vec<D> vsum = Vec<D>::Zero();
        const Vec<D> xi = x[i], vi = v[i];
        fluidCells_.forCandidates(xi, fx.data(), [&](std::size_t j, const Vec<D>& dxv, double r2) {
            if (r2 >= R2) return;
            double wk, F;
            kernel_.eval(r2, wk, F);
            di += fm[j] * (vi - fv[j]).dot(dxv) * F;
            wsum += wk;
            vsum += wk * fv[j];
        });
        drho[i] = di;
        // No-slip wall velocity of Adami, Hu & Adams (2012): the wall value mirrors the
        // Shepard-averaged fluid velocity about the wall's own, so v = v_wall at the interface.
        vNoSlip[i] = wsum > 0 ? Vec<D>(2.0 * vi - vsum / wsum) : vi;
    }
}

template <int D> double FluidSolver<D>::stableTimeStep() const {
    const auto& acc = fluid_.vector("acceleration");
    const auto& c = fluid_.scalar("soundSpeed");
    const double h = kernel_.h();
    double amax2 = 0.0, dtcv = std::numeric_limits<double>::infinity();
    const auto n = static_cast<std::ptrdiff_t>(acc.size());
#pragma omp parallel for schedule(static) reduction(max : amax2) reduction(min : dtcv)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        amax2 = std::max(amax2, acc[i].squaredNorm());
        dtcv = std::min(dtcv, h / (c[i] + maxMu_[i]));
    }
    // Force and acoustic (CFL) conditions (Monaghan 1992; seed paper Eq. 31), viscous condition.
    double dt = std::min(std::sqrt(h / std::sqrt(std::max(amax2, 1e-300))), dtcv);
    if (nu_ > 0) dt = std::min(dt, 0.125 * h * h / nu_ / cfl_);
    return cfl_ * dt;
}

template <int D> double FluidSolver<D>::estimatedTimeStep() const {
    const double h = kernel_.h();
    double dt = h / eos_->c0();
    if (gravity_.norm() > 0) dt = std::min(dt, std::sqrt(h / gravity_.norm()));
    if (nu_ > 0) dt = std::min(dt, 0.125 * h * h / nu_ / cfl_);
    return cfl_ * dt;
}

template <int D> void FluidSolver<D>::stateChanged() {
    auto& x = fluid_.position();
    for (auto& xi : x) grid_.wrap(xi);
    if (checks_.removeEscaped) removeEscaped(fluid_, "phase", grid_);
    checkParticles();
    for (std::size_t w = 0; w < walls_.size(); ++w)
        if (wallInteraction_[w].clampDensity)
            for (auto& r : walls_[w].scalar("density")) r = std::max(r, eos_->rho0());
    for (auto* set : std::vector<ParticleSet<D>*>{&fluid_}) {
        eos_->evaluate(set->scalar("density").data(), set->scalar("pressure").data(),
                       set->scalar("soundSpeed").data(), set->size());
    }
    for (auto& w : walls_)
        eos_->evaluate(w.scalar("density").data(), w.scalar("pressure").data(),
                       w.scalar("soundSpeed").data(), w.size());
}

template <int D> void FluidSolver<D>::checkParticles() const {
    const double minDensity = checks_.minDensityRatio * eos_->rho0();
    checkSet(fluid_, "phase", grid_, minDensity);
    for (const auto& w : walls_) checkSet(w, "wall set", grid_, minDensity);
}

template <int D> double FluidSolver<D>::advance(double dtMax) {
    return integrator_->advance(*this, dtMax);
}

template <int D> void FluidSolver<D>::write(PvdCollection& pvd, double time, int index) const {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, std::string>> blocks;
    auto one = [&](const ParticleSet<D>& set, const std::vector<std::string>& scalars,
                   const std::vector<std::string>& vectors) {
        fs::create_directories(fs::path(pvd.dir()) / set.name());
        std::string rel = fmt::format("{}/{}_{:06d}.vtp", set.name(), set.name(), index);
        writeVtp<D>((fs::path(pvd.dir()) / rel).string(), set, scalars, vectors);
        blocks.emplace_back(set.name(), rel);
    };
    one(fluid_, {"pressure", "density", "mass"}, {"velocity"});
    for (const auto& w : walls_) one(w, {"pressure", "density", "mass"}, {"velocity"});
    pvd.add(time, blocks);
}

template <int D> std::size_t FluidSolver<D>::particleCount() const {
    std::size_t n = fluid_.size();
    for (const auto& w : walls_) n += w.size();
    return n;
}

template <int D> std::vector<BlockCount> FluidSolver<D>::blocks() const {
    std::vector<BlockCount> out{{fluid_.name(), "phase " + phaseName_, fluid_.size()}};
    for (const auto& b : fluidBlocks_)
        out.push_back({"  " + b.name, "geometry block", b.last - b.first});
    for (std::size_t w = 0; w < walls_.size(); ++w)
        out.push_back({walls_[w].name(), "wall (" + wallBcNames_[w] + ")", walls_[w].size()});
    return out;
}

template <int D> std::vector<std::string> FluidSolver<D>::describe() const {
    std::vector<std::string> out;
    out.push_back(
        fmt::format("Scene: {}D, phases: {} (fluid), wall sets: {}", D, phaseName_, walls_.size()));
    out.push_back(fmt::format("  {}: eos {} (rho0 {} kg/m^3, c0 {} m/s), viscosity {}{}",
                              phaseName_, eosName_, eos_->rho0(), eos_->c0(), viscName_,
                              nu_ > 0 ? fmt::format(" (nu {} m^2/s)", nu_) : ""));
    out.push_back(
        fmt::format("  kernel {} with h = {} dx = {:.6g} m (dx = {:.6g} m), support {:.6g} m",
                    kernelName_, hdx_, kernel_.h(), dx_, kernel_.supportRadius()));
    out.push_back(fmt::format("  time integration {}, cfl {}", integratorName_, cfl_));
    std::vector<std::string> terms = {"continuity", "pressure gradient"};
    if (av_.active())
        terms.push_back(fmt::format("artificial viscosity {} (alpha {}, beta {}{})", avName_,
                                    av_.alpha, av_.beta, av_.walls ? ", walls" : ""));
    if (nu_ > 0) terms.push_back("laminar viscosity (Morris)");
    if (diffusion_.active())
        terms.push_back(
            fmt::format("density diffusion {} (delta {})", diffName_, diffusion_.delta));
    if (gravity_.norm() > 0) terms.push_back("gravity");
    out.push_back(fmt::format("  active terms: {}", fmt::join(terms, ", ")));
    std::vector<std::string> per;
    for (int d = 0; d < D; ++d)
        if (grid_.periodic(d)) per.push_back(std::string(1, "xyz"[d]));
    if (!per.empty()) out.push_back(fmt::format("  periodic axes: {}", fmt::join(per, ", ")));
    return out;
}

template <int D> void FluidSolver<D>::saveState(CheckpointWriter& out) const {
    out.set(fluid_);
    for (const auto& w : walls_) out.set(w);
    out.integer("FluidSolver.nextId", nextId_);
    integrator_->saveState(out);
}

template <int D> void FluidSolver<D>::loadState(CheckpointReader& in) {
    in.set(fluid_);
    for (auto& w : walls_) in.set(w);
    nextId_ = in.integer("FluidSolver.nextId");
    integrator_->loadState(in);
}

template <int D> std::string FluidSolver<D>::timeStepLimit() const {
    return fmt::format("{}; {}", largestMagnitude(fluid_, "acceleration", "phase"),
                       largestMagnitude(fluid_, "soundSpeed", "phase"));
}

template class FluidSolver<2>;
template class FluidSolver<3>;

} // namespace tfsph
