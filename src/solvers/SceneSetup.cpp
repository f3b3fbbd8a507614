#include "solvers/SceneSetup.h"

#include "solvers/NeighbourLists.h"

#include "core/Registry.h"

#include <algorithm>
#include <limits>

namespace tfsph {

template <int D> CommonSchemes<D> readCommonSchemes(const Dictionary& schemes) {
    CommonSchemes<D> out;
    const Dictionary kernel = schemes.sub("kernel");
    out.kernel = Registry<Kernel>::instance().create(kernel);
    out.kernelName = kernel.get<std::string>("type");
    out.hdx = schemes.get<double>("hdx", allowed::range(0.5, 3.0, false, false));
    out.cfl = schemes.get<double>("cfl", allowed::range(0.0, 1.0, true, false));
    const Dictionary integration = schemes.sub("timeIntegration");
    out.integrator = Registry<Integrator<D>>::instance().create(integration);
    out.integratorName = integration.get<std::string>("type");
    return out;
}

template <int D>
double blockSurface(const std::vector<Vec<D>>& x, std::size_t first, std::size_t last,
                    const Vec<D>& up, double dx) {
    double surface = -std::numeric_limits<double>::infinity();
    for (std::size_t i = first; i < last; ++i) surface = std::max(surface, x[i].dot(up) + 0.5 * dx);
    return surface;
}

template <int D> std::array<bool, D> periodicAxes(const Dictionary& bcs) {
    std::array<bool, D> periodic{};
    const std::vector<std::string> axes = {"x", "y", "z"};
    for (const auto& a : bcs.get<std::vector<std::string>>("periodic")) {
        auto it = std::find(axes.begin(), axes.begin() + D, a);
        if (it == axes.begin() + D)
            bcs.fail("periodic",
                     fmt::format("unknown axis '{}'; allowed: x, y{}", a, D == 3 ? ", z" : ""));
        periodic[it - axes.begin()] = true;
    }
    return periodic;
}

template <int D>
Grid<D> buildGrid(const Dictionary& domain, const Dictionary& bcs, double support) {
    const Vec<D> lo = domain.getVec<D>("min"), hi = domain.getVec<D>("max");
    return NeighbourLists<D>::cellGrid(lo, hi, support, periodicAxes<D>(bcs));
}

template <int D>
void checkInsideDomain(const Grid<D>& grid, const Dictionary& block, const std::string& name,
                       const std::vector<Vec<D>>& pts) {
    for (const auto& x : pts)
        for (int d = 0; d < D; ++d)
            if (x[d] < grid.lo()[d] || x[d] > grid.hi()[d])
                block.fail("name",
                           fmt::format("particles of '{}' lie outside the domain (a particle at "
                                       "({:.6g})); enlarge domain in constant/geometry",
                                       name, fmt::join(x.data(), x.data() + D, ", ")));
}

namespace {
/// The `phases` a wall set acts on (constant/boundaryConditions <wall>.phases; absent: all), by
/// the index of each phase of the scene.
std::vector<bool> wallPhases(const Dictionary& bc, const std::vector<std::string>& phases) {
    if (!bc.has("phases")) return std::vector<bool>(phases.size(), true);
    std::vector<bool> out(phases.size(), false);
    for (const auto& name : bc.get<std::vector<std::string>>("phases")) {
        const auto it = std::find(phases.begin(), phases.end(), name);
        if (it == phases.end())
            bc.fail("phases", fmt::format("no phase is named '{}'; phases of this case: {}", name,
                                          fmt::join(phases, ", ")));
        out[static_cast<std::size_t>(it - phases.begin())] = true;
    }
    if (std::find(out.begin(), out.end(), true) == out.end())
        bc.fail("phases", "a wall set acts on at least one phase");
    return out;
}
} // namespace

/// The entries of constant/boundaryConditions that name no wall set: conditions that make images.
template <int D>
void buildImageConditions(const Dictionary& bcs, const std::vector<std::string>& phases,
                          WallSets<D>& out) {
    std::vector<std::string> walls;
    for (const auto& w : out.sets) walls.push_back(w.name());
    for (const auto& name : bcs.keys()) {
        if (name == "periodic" || std::find(walls.begin(), walls.end(), name) != walls.end())
            continue;
        const Dictionary bc = bcs.sub(name);
        if (!bc.has("type"))
            bcs.fail(name, fmt::format("'{}' is no wall set of constant/geometry (wall sets: {}) "
                                       "and no condition without particles (type: mirror)",
                                       name, fmt::join(walls, ", ")));
        auto condition = Registry<BoundaryCondition>::instance().create(bc);
        if (!condition->makesImages())
            bcs.fail(name, fmt::format("'{}' is no wall set of constant/geometry (wall sets: {}); "
                                       "a {} needs its wall particles there (only a mirror stands "
                                       "alone)",
                                       name, fmt::join(walls, ", "), bc.get<std::string>("type")));
        condition->configure(D);
        out.imageConditions.push_back(std::move(condition));
        out.imageNames.push_back(name);
        out.imageActsOn.push_back(wallPhases(bc, phases));
    }
}

template <int D>
WallSets<D> buildWallSets(const Dictionary& geometry, const Dictionary& bcs,
                          const ShapeContext& ctx, const Grid<D>& grid,
                          const std::vector<std::string>& phases, Index& nextId) {
    const std::vector<std::string>& reserved = phases;
    WallSets<D> out;
    for (const auto& w : geometry.list("walls")) {
        auto name = w.get<std::string>("name");
        for (const auto& existing : out.sets)
            if (existing.name() == name)
                w.fail("name", fmt::format("wall set '{}' is defined twice", name));
        if (name == "periodic" ||
            std::find(reserved.begin(), reserved.end(), name) != reserved.end())
            w.fail("name", fmt::format("a wall set cannot be named '{}' (a phase or a key of "
                                       "constant/boundaryConditions)",
                                       name));
        auto pts = Registry<Shape<D>>::instance().create(w, "shape")->generate(ctx);
        if (pts.empty()) w.fail("name", fmt::format("wall set '{}' holds no particles", name));
        checkInsideDomain(grid, w, name, pts);
        out.sets.emplace_back(name);
        out.sets.back().append(pts, nextId);
        nextId += static_cast<Index>(pts.size());
        if (!bcs.has(name))
            bcs.fail(
                name,
                fmt::format("wall set '{}' (constant/geometry) has no boundary condition", name));
        Dictionary bc = bcs.sub(name);
        out.conditions.push_back(Registry<BoundaryCondition>::instance().create(bc));
        out.conditions.back()->configure(D);
        WallInteraction interaction = out.conditions.back()->interaction();
        interaction.actsOn = wallPhases(bc, phases);
        out.interaction.push_back(interaction);
        out.bcNames.push_back(bc.get<std::string>("type"));
        for (const auto& f : out.conditions.back()->wallFields()) out.sets.back().declare(f);
        if (out.conditions.back()->makesImages())
            bc.fail("type", fmt::format("a {} makes image particles and holds none of its own: "
                                        "remove wall set '{}' from constant/geometry and keep "
                                        "its entry here",
                                        out.bcNames.back(), name));
    }
    buildImageConditions(bcs, phases, out);
    return out;
}

template <int D>
void checkOverlap(const Grid<D>& grid, const ParticleSet<D>& phase,
                  const std::vector<ParticleSet<D>>& walls, double dx) {
    const auto& x = phase.position();
    const double limit2 = 0.25 * dx * dx;
    for (const auto& wall : walls) {
        ParticleSet<D> sorted = wall;
        CellList<D> cells;
        cells.build(grid, sorted);
        const auto& wx = sorted.position();
        for (std::size_t i = 0; i < x.size(); ++i)
            cells.forCandidates(x[i], wx.data(), [&](std::size_t, const Vec<D>&, double r2) {
                if (r2 < limit2)
                    inputError("constant/geometry: {} particle at ({:.6g}) overlaps wall set '{}' "
                               "(closer than half a particle spacing); move the block inside the "
                               "walls",
                               phase.name(), fmt::join(x[i].data(), x[i].data() + D, ", "),
                               wall.name());
            });
    }
}

#define TFSPH_SCENE_SETUP(D)                                                                       \
    template CommonSchemes<D> readCommonSchemes<D>(const Dictionary&);                             \
    template double blockSurface<D>(const std::vector<Vec<D>>&, std::size_t, std::size_t,          \
                                    const Vec<D>&, double);                                        \
    template std::array<bool, D> periodicAxes<D>(const Dictionary&);                               \
    template Grid<D> buildGrid<D>(const Dictionary&, const Dictionary&, double);                   \
    template void checkInsideDomain<D>(const Grid<D>&, const Dictionary&, const std::string&,      \
                                       const std::vector<Vec<D>>&);                                \
    template WallSets<D> buildWallSets<D>(const Dictionary&, const Dictionary&,                    \
                                          const ShapeContext&, const Grid<D>&,                     \
                                          const std::vector<std::string>&, Index&);                \
    template void checkOverlap<D>(const Grid<D>&, const ParticleSet<D>&,                           \
                                  const std::vector<ParticleSet<D>>&, double);
TFSPH_SCENE_SETUP(2)
TFSPH_SCENE_SETUP(3)

} // namespace tfsph
