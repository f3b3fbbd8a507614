#include "solvers/ParticleChecks.h"

#include "core/Log.h"

#include <cmath>

namespace tfsph {

ParticleChecks::ParticleChecks(const Dictionary& controlDict) {
    Dictionary d = controlDict.sub("diagnosis");
    minDensityRatio = d.get<double>("minDensityRatio", allowed::range(0.0, 1.0, false, true));
    removeEscaped =
        d.get<std::string>("escapedParticles", allowed::oneOf({"stop", "remove"})) == "remove";
}

namespace {

template <int D> bool inside(const Grid<D>& grid, const Vec<D>& x) {
    for (int d = 0; d < D; ++d)
        if (!grid.periodic(d) && (x[d] < grid.lo()[d] || x[d] > grid.hi()[d])) return false;
    return true;
}

template <int D> std::string vec(const Vec<D>& x) {
    return fmt::format("({:.6g})", fmt::join(x.data(), x.data() + D, ", "));
}

/// Field pointers gathered once, so that the per-particle test makes no map lookup.
template <int D> struct FieldViews {
    std::vector<std::pair<const std::string*, const double*>> scalars;
    std::vector<std::pair<const std::string*, const Vec<D>*>> vectors;
    explicit FieldViews(const ParticleSet<D>& set) {
        for (const auto& [name, f] : set.scalars()) scalars.emplace_back(&name, f.data());
        for (const auto& [name, f] : set.vectors()) vectors.emplace_back(&name, f.data());
    }
    bool finite(std::size_t i) const {
        for (const auto& s : scalars)
            if (!std::isfinite(s.second[i])) return false;
        for (const auto& v : vectors)
            if (!v.second[i].allFinite()) return false;
        return true;
    }
};

/// What is wrong with particle i, as the message's tail.
template <int D>
std::string fault(const ParticleSet<D>& set, const FieldViews<D>& views, std::size_t i,
                  const Grid<D>& grid, double minDensity) {
    for (const auto& [name, f] : views.scalars)
        if (!std::isfinite(f[i]))
            return fmt::format("field '{}' is not finite ({}): the run is unstable (reduce cfl "
                               "in system/sphSchemes, or check the case)",
                               *name, f[i]);
    for (const auto& [name, f] : views.vectors)
        if (!f[i].allFinite())
            return fmt::format("field '{}' is not finite {}: the run is unstable (reduce cfl in "
                               "system/sphSchemes, or check the case)",
                               *name, vec<D>(f[i]));
    if (!inside(grid, set.position()[i]))
        return fmt::format("left the domain {} - {} with velocity {} (constant/geometry: domain); "
                           "enlarge the domain, or set diagnosis.escapedParticles: remove in "
                           "system/controlDict to remove such particles",
                           vec<D>(grid.lo()), vec<D>(grid.hi()), vec<D>(set.vector("velocity")[i]));
    return fmt::format("field 'density' collapsed to {:.6g} kg/m^3, below {:.6g} kg/m^3 "
                       "(diagnosis.minDensityRatio of system/controlDict times rho0): the run is "
                       "unstable (reduce cfl in system/sphSchemes, or check the case)",
                       set.scalar("density")[i], minDensity);
}

} // namespace

template <int D>
std::string describeParticle(const ParticleSet<D>& set, std::size_t i, const std::string& kind) {
    return fmt::format("particle id {} of {} '{}' at {}", set.id()[i], kind, set.name(),
                       vec<D>(set.position()[i]));
}

template <int D>
void checkSet(const ParticleSet<D>& set, const std::string& kind, const Grid<D>& grid,
              double minDensity) {
    const FieldViews<D> views(set);
    const auto& x = set.position();
    const double* rho = set.scalars().count("density") ? set.scalar("density").data() : nullptr;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
    std::ptrdiff_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const bool ok = views.finite(i) && inside(grid, x[i]) && (!rho || rho[i] >= minDensity);
        if (!ok) bad = std::min(bad, i);
    }
    if (bad == n) return;
    const auto i = static_cast<std::size_t>(bad);
    runError("{}: {}", describeParticle(set, i, kind), fault(set, views, i, grid, minDensity));
}

template <int D>
std::size_t removeEscaped(ParticleSet<D>& set, const std::string& kind, const Grid<D>& grid) {
    const auto& x = set.position();
    std::vector<char> out(set.size(), 0);
    std::size_t count = 0;
    std::string first;
    for (std::size_t i = 0; i < set.size(); ++i)
        if (x[i].allFinite() && !inside(grid, x[i])) {
            out[i] = 1;
            if (count++ == 0) first = describeParticle(set, i, kind);
        }
    if (count == 0) return 0;
    // To the log only: an outflow removes particles at most steps, and the terminal has the
    // progress line.
    Log::instance().writeFileOnly(
        fmt::format("Removed {} particle(s) of {} '{}' that left the domain (the first: {})", count,
                    kind, set.name(), first));
    set.remove(out);
    return count;
}

template <int D>
std::string largestMagnitude(const ParticleSet<D>& set, const std::string& field,
                             const std::string& kind) {
    if (set.size() == 0) return "";
    const bool isVector = set.vectors().count(field) > 0;
    auto magnitude = [&](std::size_t i) {
        return isVector ? set.vector(field)[i].norm() : std::abs(set.scalar(field)[i]);
    };
    std::size_t best = 0;
    for (std::size_t i = 1; i < set.size(); ++i)
        if (magnitude(i) > magnitude(best)) best = i;
    return fmt::format("{} has the largest |{}| = {:.6g}", describeParticle(set, best, kind), field,
                       magnitude(best));
}

#define TFSPH_INSTANTIATE(D)                                                                       \
    template void checkSet<D>(const ParticleSet<D>&, const std::string&, const Grid<D>&, double);  \
    template std::size_t removeEscaped<D>(ParticleSet<D>&, const std::string&, const Grid<D>&);    \
    template std::string describeParticle<D>(const ParticleSet<D>&, std::size_t,                   \
                                             const std::string&);                                  \
    template std::string largestMagnitude<D>(const ParticleSet<D>&, const std::string&,            \
                                             const std::string&);
TFSPH_INSTANTIATE(2)
TFSPH_INSTANTIATE(3)
#undef TFSPH_INSTANTIATE

} // namespace tfsph
