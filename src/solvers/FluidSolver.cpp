#include "solvers/FluidSolver.h"

#include "solvers/SceneSetup.h"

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

#include <omp.h>

namespace tfsph {

template <int D>
FluidSolver<D>::FluidSolver(const Case& c, const PhaseDefinition& phase)
    : phaseName_(phase.name), checks_(c.controlDict()), fluid_(phase.name) {
    gravity_ = c.phaseProperties().getVec<D>("gravity");
    readPhase(phase.properties);
    readSchemes(c.sphSchemes(), phase.schemes);
    buildParticles(c.geometry(), c.boundaryConditions());
    schemes_.integrator->prepare(*this);
    stateChanged();
}

template <int D> void FluidSolver<D>::readPhase(const Dictionary& water) {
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

template <int D>
void FluidSolver<D>::readSchemes(const Dictionary& schemes, const Dictionary& phaseSchemes) {
    schemes_ = readCommonSchemes<D>(schemes);
    Dictionary avDict = phaseSchemes.sub("artificialViscosity");
    av_ = Registry<ArtificialViscosity>::instance().create(avDict)->coefficients();
    avName_ = avDict.get<std::string>("type");
    Dictionary diffDict = phaseSchemes.sub("densityDiffusion");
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
    kernel_ = KernelTable(*schemes_.kernel, schemes_.hdx * dx_, D);
    const int layers = static_cast<int>(std::ceil(kernel_.supportRadius() / dx_ - 1e-9));
    const ShapeContext ctx{dx_, layers};
    grid_ = buildGrid<D>(geometry.sub("domain"), bcs, kernel_.supportRadius());
    fluidBlocks_ = buildFluidBlocks(geometry, ctx);
    buildWalls(geometry, bcs, ctx);
    initialiseDensityAndMass(fluidBlocks_);
    maxMu_.assign(fluid_.size(), 0.0);
    checkParticles();
    checkOverlap<D>(grid_, fluid_, walls_, dx_);
    std::vector<ParticleSet<D>*> fixed;
    for (auto& w : walls_) fixed.push_back(&w);
    lists_.attach(grid_, kernel_.supportRadius(), {&fluid_}, fixed, true);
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
        checkInsideDomain(grid_, block, name, pts);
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
    auto walls = buildWallSets<D>(geometry, bcs, ctx, grid_, {phaseName_}, nextId_);
    walls_ = std::move(walls.sets);
    wallInteraction_ = std::move(walls.interaction);
    wallBcNames_ = std::move(walls.bcNames);
    for (auto& w : walls_) {
        addFields(w);
        w.addVector("noSlipVelocity");
    }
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
        const double surface = blockSurface<D>(x, b.first, b.last, up, dx_);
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

template <int D> std::vector<IntegratedSet<D>> FluidSolver<D>::integratedSets() {
    std::vector<IntegratedSet<D>> out{{&fluid_, true}};
    for (auto& w : walls_) out.push_back({&w, false});
    return out;
}

template <int D> void FluidSolver<D>::computeRates() {
    {
        ScopedPhase t(times_, Phase::neighbours);
        lists_.update();
        copyPairFields(fluid_, nullptr, fluidPair_);
    }
    {
        ScopedPhase t(times_, Phase::wallLoop);
        wallPair_.resize(walls_.size());
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            wallRates(w);
            copyPairFields(walls_[w], "noSlipVelocity", wallPair_[w]);
        }
    }
    ScopedPhase t(times_, Phase::fluidLoop);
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

template <int D>
void FluidSolver<D>::copyPairFields(const ParticleSet<D>& set, const char* lamVelocity,
                                    PairFields<D>& out) {
    const auto& x = set.position();
    const auto& v = set.vector("velocity");
    const Vec<D>* lam = lamVelocity ? set.vector(lamVelocity).data() : nullptr;
    const auto& rho = set.scalar("density");
    const auto& p = set.scalar("pressure");
    const auto& c = set.scalar("soundSpeed");
    const auto& m = set.scalar("mass");
    const double rho0 = eos_->rho0();
    out.resize(x.size(), lam != nullptr);
    const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        out.set(i, x[i], v[i], lam ? lam + i : nullptr, rho[i], rho0, p[i], c[i], m[i]);
}

template <int D> PairConstants<D> FluidSolver<D>::pairConstants() const {
    const double h = kernel_.h(), c0 = eos_->c0();
    const double hydro = diffusion_.hydrostaticCorrection ? eos_->rho0() / (c0 * c0) : 0.0;
    PairConstants<D> k{kernel_.floatSamples(),
                       kernel_.radius2(),
                       static_cast<float>(h),
                       static_cast<float>(0.01 * h * h),
                       static_cast<float>(av_.alpha),
                       static_cast<float>(av_.beta),
                       static_cast<float>(nu_),
                       static_cast<float>(2.0 * diffusion_.delta * h * c0),
                       {},
                       {},
                       {},
                       false};
    for (int d = 0; d < D; ++d) {
        k.hydro[d] = static_cast<float>(-hydro * gravity_[d]);
        k.period[d] = grid_.periodic(d) ? grid_.length(d) : 0.0;
        k.half[d] =
            grid_.periodic(d) ? 0.5 * grid_.length(d) : std::numeric_limits<double>::infinity();
        k.periodic = k.periodic || grid_.periodic(d);
    }
    return k;
}

template <int D> template <bool AV, bool LAM, bool DIFF> void FluidSolver<D>::fluidRates() {
    auto& acc = fluid_.vector("acceleration");
    auto& drho = fluid_.scalar("densityRate");
    const PairConstants<D> k = pairConstants();
    maxMu_.resize(acc.size());
    const auto n = static_cast<std::ptrdiff_t>(acc.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        FluidSums<D> sums;
        fluidParticleRates<AV, LAM, DIFF>(i, k, sums);
        for (int d = 0; d < D; ++d) acc[i][d] = sums.a[d] + gravity_[d];
        drho[i] = sums.drho;
        maxMu_[i] = sums.mu;
    }
}

/// Calls f(std::integral_constant<bool, a>, std::integral_constant<bool, b>): picks one of
/// four instantiations at run time, once per particle and wall set, never per pair.
template <class F> static void dispatch2(bool a, bool b, F&& f) {
    using T = std::true_type;
    using U = std::false_type;
    if (a && b)
        f(T{}, T{});
    else if (a)
        f(T{}, U{});
    else if (b)
        f(U{}, T{});
    else
        f(U{}, U{});
}

template <int D>
template <bool AV, bool LAM, bool DIFF>
void FluidSolver<D>::fluidParticleRates(std::size_t i, const PairConstants<D>& k,
                                        FluidSums<D>& sums) const {
    const auto& f = fluidPair_;
    PairParticle<D> pi;
    for (int d = 0; d < D; ++d) pi.x[d] = f.x[d][i], pi.v[d] = f.v[d][i];
    pi.rho = f.rho[i], pi.drho = f.drho[i], pi.pr = f.pr[i], pi.c = f.c[i];
    auto run = [&](auto per) {
        constexpr bool PER = decltype(per)::value;
        const auto& own = lists_(0, 0);
        fluidNeighbours<D, AV, LAM, DIFF, PER>(pi, f, own.begin(i), own.size(i), k, sums);
        // Wall neighbours: no diffusion; artificial viscosity if it acts on walls; the laminar
        // term against the no-slip velocity (E8), or none (free slip).
        for (std::size_t w = 0; w < walls_.size(); ++w)
            dispatch2(AV && av_.walls, LAM && wallInteraction_[w].noSlip, [&](auto avw, auto lamw) {
                const auto& list = lists_(0, 1 + w);
                fluidNeighbours<D, decltype(avw)::value, decltype(lamw)::value, false, PER>(
                    pi, wallPair_[w], list.begin(i), list.size(i), k, sums);
            });
    };
    if (k.periodic)
        run(std::true_type{});
    else
        run(std::false_type{});
}

template <int D> void FluidSolver<D>::wallRates(std::size_t w) {
    auto& set = walls_[w];
    const auto& x = set.position();
    const auto& v = set.vector("velocity");
    auto& drho = set.scalar("densityRate");
    auto& vNoSlip = set.vector("noSlipVelocity");
    const PairConstants<D> k = pairConstants();
    const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        std::array<double, D> xi;
        std::array<float, D> vi;
        for (int d = 0; d < D; ++d) xi[d] = x[i][d], vi[d] = static_cast<float>(v[i][d]);
        WallSums<D> sums;
        const auto& list = lists_(1 + w, 0);
        const auto* js = list.begin(i);
        const std::size_t m = list.size(i);
        if (k.periodic)
            wallNeighbours<D, true>(xi, vi, fluidPair_, js, m, k, sums);
        else
            wallNeighbours<D, false>(xi, vi, fluidPair_, js, m, k, sums);
        drho[i] = sums.drho;
        // No-slip wall velocity of Adami, Hu & Adams (2012): the wall value mirrors the
        // Shepard-averaged fluid velocity about the wall's own, so v = v_wall at the interface.
        Vec<D> vsum;
        for (int d = 0; d < D; ++d) vsum[d] = sums.vw[d];
        vNoSlip[i] = sums.w > 0 ? Vec<D>(2.0 * v[i] - vsum / sums.w) : v[i];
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
    if (nu_ > 0) dt = std::min(dt, 0.125 * h * h / nu_ / schemes_.cfl);
    return schemes_.cfl * dt;
}

template <int D> double FluidSolver<D>::estimatedTimeStep() const {
    const double h = kernel_.h();
    double dt = h / eos_->c0();
    if (gravity_.norm() > 0) dt = std::min(dt, std::sqrt(h / gravity_.norm()));
    if (nu_ > 0) dt = std::min(dt, 0.125 * h * h / nu_ / schemes_.cfl);
    return schemes_.cfl * dt;
}

template <int D> void FluidSolver<D>::stateChanged() {
    auto& x = fluid_.position();
    for (auto& xi : x) grid_.wrap(xi);
    if (checks_.removeEscaped) removeEscaped(fluid_, "phase", grid_);
    checkParticles();
    for (std::size_t w = 0; w < walls_.size(); ++w)
        if (wallInteraction_[w].clampDensity)
            for (auto& r : walls_[w].scalar("density")) r = std::max(r, eos_->rho0());
    evaluateEos(fluid_);
    for (auto& w : walls_) evaluateEos(w);
}

/// The EOS over one set, a contiguous chunk per thread (the EOS is per particle, so the result
/// does not depend on the thread count).
template <int D> void FluidSolver<D>::evaluateEos(ParticleSet<D>& set) const {
    const double* rho = set.scalar("density").data();
    double* p = set.scalar("pressure").data();
    double* c = set.scalar("soundSpeed").data();
    const std::size_t n = set.size();
#pragma omp parallel
    {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t b = n * t / nt, e = n * (t + 1) / nt;
        eos_->evaluate(rho + b, p + b, c + b, e - b);
    }
}

template <int D> void FluidSolver<D>::checkParticles() const {
    const double minDensity = checks_.minDensityRatio * eos_->rho0();
    checkSet(fluid_, "phase", grid_, minDensity);
    for (const auto& w : walls_) checkSet(w, "wall set", grid_, minDensity);
}

template <int D> double FluidSolver<D>::advance(double dtMax) {
    const auto start = PhaseTimes::Clock::now();
    auto rates = [&] {
        return times_.seconds(Phase::neighbours) + times_.seconds(Phase::wallLoop) +
               times_.seconds(Phase::fluidLoop);
    };
    const double ratesBefore = rates();
    const double dt = schemes_.integrator->advance(*this, dtMax);
    // Integration = the step minus its rate evaluations (updates, EOS, checks).
    times_.add(Phase::integration,
               std::chrono::duration<double>(PhaseTimes::Clock::now() - start).count() -
                   (rates() - ratesBefore));
    ++steps_;
    return dt;
}

template <int D> FluidSolver<D>::~FluidSolver() {
    times_.writeIfRequested(phaseName_.c_str(), particleCount(), steps_);
}

template <int D> void FluidSolver<D>::write(PvdCollection& pvd, double time, int index) const {
    ScopedPhase timer(times_, Phase::output);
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
    out.push_back(fmt::format("Scene: {}D, phases: {} (weaklyCompressible), wall sets: {}", D,
                              phaseName_, walls_.size()));
    out.push_back(fmt::format("  {}: eos {} (rho0 {} kg/m^3, c0 {} m/s), viscosity {}{}",
                              phaseName_, eosName_, eos_->rho0(), eos_->c0(), viscName_,
                              nu_ > 0 ? fmt::format(" (nu {} m^2/s)", nu_) : ""));
    out.push_back(
        fmt::format("  kernel {} with h = {} dx = {:.6g} m (dx = {:.6g} m), support {:.6g} m",
                    schemes_.kernelName, schemes_.hdx, kernel_.h(), dx_, kernel_.supportRadius()));
    out.push_back(
        fmt::format("  time integration {}, cfl {}", schemes_.integratorName, schemes_.cfl));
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

// Besides the sets, the neighbour lists and the positions they were built at outlive a step:
// rebuilding them on restart would re-sort the particles and change the order of the sums.
template <int D> void FluidSolver<D>::saveState(CheckpointWriter& out) const {
    out.set(fluid_);
    for (const auto& w : walls_) out.set(w);
    out.integer("FluidSolver.nextId", nextId_);
    schemes_.integrator->saveState(out);
    lists_.save(out, "FluidSolver.neighbourLists");
}

template <int D> void FluidSolver<D>::loadState(CheckpointReader& in) {
    in.set(fluid_);
    for (auto& w : walls_) in.set(w);
    nextId_ = in.integer("FluidSolver.nextId");
    schemes_.integrator->loadState(in);
    lists_.load(in, "FluidSolver.neighbourLists");
}

template <int D> std::string FluidSolver<D>::timeStepLimit() const {
    return fmt::format("{}; {}", largestMagnitude(fluid_, "acceleration", "phase"),
                       largestMagnitude(fluid_, "soundSpeed", "phase"));
}

template class FluidSolver<2>;
template class FluidSolver<3>;

} // namespace tfsph
