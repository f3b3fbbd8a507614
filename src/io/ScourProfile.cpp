#include "io/ScourProfile.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <tuple>

namespace tfsph {

namespace {
/// The horizontal coordinate of q along a profile: x in 2D, the distance from the axis in 3D.
double alongProfile(const std::array<double, 3>& q, int dimension,
                    const std::array<double, 2>& axis) {
    return dimension == 2 ? q[0] : std::hypot(q[0] - axis[0], q[1] - axis[1]);
}

/// The column of the n from `start` that q lies in, none outside them.
std::optional<std::size_t> columnOf(const std::array<double, 3>& q, int dimension,
                                    const std::array<double, 2>& axis, double start, double column,
                                    std::size_t n) {
    const double k = std::floor((alongProfile(q, dimension, axis) - start) / column);
    if (k < 0 || k >= static_cast<double>(n)) return std::nullopt;
    return static_cast<std::size_t>(k);
}
} // namespace

SurfaceProfile soilSurface(const std::vector<std::array<double, 3>>& points, int dimension,
                           const std::array<double, 2>& axis, double start, double end,
                           double column, double dx, double bottom) {
    if (!(column > 0) || !(end > start))
        runError("soil surface: columns {} m wide over [{}, {}) m make no profile", column, start,
                 end);
    SurfaceProfile p;
    p.start = start;
    p.column = column;
    const auto n = static_cast<std::size_t>(std::ceil((end - start) / column));
    std::vector<std::vector<double>> heights(n);
    for (const auto& q : points)
        if (const auto k = columnOf(q, dimension, axis, start, column, n))
            heights[*k].push_back(q[dimension - 1]);
    p.height.assign(n, bottom);
    for (std::size_t k = 0; k < n; ++k) {
        // Down from the highest grain: one clear of the next grain below (or of the bottom) by
        // more than kSuspendedGap spacings is suspended; the first that is not is the bed's top.
        // A crack inside the bed, below its top, does not matter.
        auto& h = heights[k];
        std::sort(h.begin(), h.end(), std::greater<>());
        for (std::size_t i = 0; i < h.size(); ++i) {
            const double below = i + 1 < h.size() ? h[i + 1] + 0.5 * dx : bottom;
            if (h[i] - 0.5 * dx - below <= kSuspendedGap * dx) {
                p.height[k] = h[i] + 0.5 * dx;
                break;
            }
        }
    }
    return p;
}

namespace {
/// The centre of the run of columns around k whose value equals v[k] (a plateau of the lattice).
double plateauCentre(const SurfaceProfile& p, const std::vector<double>& v, std::size_t k) {
    const double tol = 1e-9 * std::max(1.0, std::abs(v[k]));
    std::size_t a = k, b = k;
    while (a > 0 && std::abs(v[a - 1] - v[k]) <= tol) --a;
    while (b + 1 < v.size() && std::abs(v[b + 1] - v[k]) <= tol) ++b;
    return 0.5 * (p.centre(a) + p.centre(b));
}

/// Where the depth eps crosses 0 between columns a (eps_a > 0) and b, interpolated.
double crossing(const SurfaceProfile& p, std::size_t a, std::size_t b, double ea, double eb) {
    const double t = ea / (ea - eb);
    return p.centre(a) + t * (p.centre(b) - p.centre(a));
}
} // namespace

ScourMeasures measureScour(const SurfaceProfile& initial, const SurfaceProfile& now, double axis) {
    if (initial.height.size() != now.height.size())
        runError("scour: the profiles have {} and {} columns", initial.height.size(),
                 now.height.size());
    const std::size_t n = now.height.size();
    std::vector<double> eps(n);
    for (std::size_t k = 0; k < n; ++k) eps[k] = initial.height[k] - now.height[k];
    ScourMeasures m;
    if (n == 0) return m;
    const std::size_t deepest =
        static_cast<std::size_t>(std::max_element(eps.begin(), eps.end()) - eps.begin());
    const std::size_t crest =
        static_cast<std::size_t>(std::min_element(eps.begin(), eps.end()) - eps.begin());
    const auto atAxis = static_cast<std::size_t>(
        std::clamp(std::floor((axis - now.start) / now.column), 0.0, static_cast<double>(n - 1)));
    m.axisDepth = eps[atAxis];
    m.maxDepth = eps[deepest];
    m.maxDepthAt = plateauCentre(now, eps, deepest);
    m.crestHeight = std::max(0.0, -eps[crest]);
    m.crestAt = m.crestHeight > 0 ? plateauCentre(now, eps, crest) : axis;
    if (m.maxDepth <= 0) {
        m.maxDepth = 0.0;
        m.maxDepthAt = axis;
        return m;
    }
    // The crossings of the initial level on either side of the deepest column.
    std::size_t r = deepest;
    while (r + 1 < n && eps[r + 1] > 0) ++r;
    const double right = r + 1 < n ? crossing(now, r, r + 1, eps[r], eps[r + 1]) : now.centre(r);
    std::size_t l = deepest;
    while (l > 0 && eps[l - 1] > 0) --l;
    m.width =
        l == 0 ? 2.0 * std::abs(right - axis) : right - crossing(now, l, l - 1, eps[l], eps[l - 1]);
    return m;
}

double bedBottom(const std::vector<std::array<double, 3>>& points, int dimension, double dx) {
    double bottom = std::numeric_limits<double>::infinity();
    for (const auto& q : points) bottom = std::min(bottom, q[dimension - 1] - 0.5 * dx);
    return bottom;
}

namespace {
/// The point array `name` of `data`, one value per point, or a RunError naming the file.
const std::vector<double>& pointArray(const VtpData& data, const std::string& name,
                                      const std::string& source) {
    const auto a = data.arrays.find(name);
    if (a == data.arrays.end())
        runError("{}: no point array '{}' (the erosion budget follows the soil particles by 'id' "
                 "and takes each one's volume as 'mass' / 'density')",
                 source, name);
    if (a->second.first != 1 || a->second.second.size() != data.points.size())
        runError("{}: point array '{}' has {} values of {} components for {} points", source, name,
                 a->second.second.size(), a->second.first, data.points.size());
    return a->second.second;
}
} // namespace

SoilParticles soilParticles(const VtpData& data, const std::string& source) {
    const auto& id = pointArray(data, "id", source);
    const auto& mass = pointArray(data, "mass", source);
    const auto& density = pointArray(data, "density", source);
    SoilParticles p{source, data.points, {}, {}};
    for (std::size_t i = 0; i < id.size(); ++i) {
        if (!(density[i] > 0))
            runError("{}: point array 'density' is {} at particle id {}: no volume mass / density",
                     source, density[i], id[i]);
        p.id.push_back(static_cast<std::int64_t>(id[i]));
        p.volume.push_back(mass[i] / density[i]);
    }
    return p;
}

namespace {
/// Where a soil particle lies against the bed now and the initial bed region R0.
enum class Place { initialBed, deposit, suspended, outside };

struct Location {
    Place place;
    std::size_t column; ///< meaningless outside the profile
};

Location locate(const std::array<double, 3>& q, const ProfileLayout& l, const SurfaceProfile& now,
                const SurfaceProfile& initial) {
    const auto k = columnOf(q, l.dimension, l.axis, l.start, l.column, now.height.size());
    if (!k) return {Place::outside, 0};
    const double z = q[l.dimension - 1];
    // The bed's top is its highest bed particle's centre + dx/2 (soilSurface): above it, suspended.
    if (z + 0.5 * l.dx > now.height[*k] + 1e-9 * l.dx) return {Place::suspended, *k};
    return {z < initial.height[*k] ? Place::initialBed : Place::deposit, *k};
}

/// The plan area of column k: its width in 2D, its ring's area in 3D.
double nominalFootprint(const ProfileLayout& l, std::size_t k) {
    if (l.dimension == 2) return l.column;
    const double kd = static_cast<double>(k);
    const double a = std::max(0.0, l.start + kd * l.column);
    const double b = std::max(0.0, l.start + (kd + 1.0) * l.column);
    return M_PI * (b * b - a * a);
}

/// Each column's footprint: its initial bed volume over the bed's height, so that the surface and
/// the particles agree at the start whatever part of a ring the bed covers; a column that starts
/// bare takes its plan area times the bed's mean cover.
std::vector<double> footprints(const ProfileLayout& l, const SurfaceProfile& initial,
                               const std::vector<double>& columnVolume) {
    std::vector<double> f(columnVolume.size(), 0.0);
    double volume = 0.0, plan = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const double height = initial.height[k] - l.bottom;
        if (columnVolume[k] <= 0 || height <= 0) continue;
        f[k] = columnVolume[k] / height;
        volume += columnVolume[k];
        plan += nominalFootprint(l, k) * height;
    }
    if (volume <= 0) runError("erosion budget: no bed soil in the profile's columns");
    for (std::size_t k = 0; k < f.size(); ++k)
        if (f[k] == 0.0) f[k] = nominalFootprint(l, k) * volume / plan;
    return f;
}

/// The surface of `points` in the columns of `l`.
SurfaceProfile surfaceOf(const std::vector<std::array<double, 3>>& points, const ProfileLayout& l) {
    return soilSurface(points, l.dimension, l.axis, l.start, l.end, l.column, l.dx, l.bottom);
}

/// The budget's columns: one spacing wide over the profile's extent rounded out to whole
/// spacings; in 2D on the lattice of `initial` (its first particle's), so that each column of a
/// lattice bed is full or empty.
ProfileLayout budgetLayout(const ProfileLayout& profile, const SoilParticles& initial) {
    ProfileLayout b = profile;
    b.column = profile.dx;
    const double origin = profile.dimension == 2 && !initial.points.empty()
                              ? initial.points[0][0] - 0.5 * profile.dx
                              : profile.start;
    b.start = origin + profile.dx * std::floor((profile.start - origin) / profile.dx + 1e-9);
    b.end = b.start + profile.dx * std::ceil((profile.end - b.start) / profile.dx - 1e-9);
    return b;
}
} // namespace

ErosionBudget::ErosionBudget(const SoilParticles& initial, const ProfileLayout& profile)
    : profile_(profile), budget_(budgetLayout(profile, initial)), source_(initial.source),
      initialSurface_(surfaceOf(initial.points, profile_)),
      initialBudgetSurface_(surfaceOf(initial.points, budget_)), volume0_(initial.volume),
      inBed0_(initial.points.size(), 0), initialColumn_(initial.points.size(), kNone) {
    std::vector<double> columnVolume(initialSurface_.height.size(), 0.0),
        budgetVolume(initialBudgetSurface_.height.size(), 0.0);
    for (std::size_t i = 0; i < initial.points.size(); ++i) {
        if (!index_.emplace(initial.id[i], i).second)
            runError("{}: soil particle id {} appears twice", source_, initial.id[i]);
        const auto& q = initial.points[i];
        const Location at = locate(q, budget_, initialBudgetSurface_, initialBudgetSurface_);
        if (at.place != Place::initialBed) continue;
        inBed0_[i] = 1;
        budgetVolume[at.column] += volume0_[i];
        bedVolume_ += volume0_[i];
        const auto k = profileColumn(q);
        if (!k) continue;
        initialColumn_[i] = *k;
        columnVolume[*k] += volume0_[i];
    }
    footprint_ = footprints(profile_, initialSurface_, columnVolume);
    budgetFootprint_ = footprints(budget_, initialBudgetSurface_, budgetVolume);
}

std::optional<std::size_t> ErosionBudget::profileColumn(const std::array<double, 3>& q) const {
    return columnOf(q, profile_.dimension, profile_.axis, profile_.start, profile_.column,
                    initialSurface_.height.size());
}

namespace {
/// The surface's drop (first) and rise (second) against the initial one, each column's change
/// times its footprint, summed.
std::pair<double, double> surfaceChange(const SurfaceProfile& initial, const SurfaceProfile& now,
                                        const std::vector<double>& footprint) {
    double drop = 0.0, rise = 0.0;
    for (std::size_t k = 0; k < footprint.size(); ++k) {
        const double d = initial.height[k] - now.height[k];
        (d > 0 ? drop : rise) += footprint[k] * std::abs(d);
    }
    return {drop, rise};
}

/// Adds one particle (initial volume v0, now v, `began` in R0) found `at` to the budget m.
void tally(Location at, bool began, double v0, double v, ErosionMeasures& m) {
    if (at.place == Place::deposit) m.deposited += v;
    if (at.place == Place::suspended) m.suspended += v0;
    if (at.place != Place::initialBed) {
        if (began) m.eroded += v0;
    } else if (began) {
        m.settlement += v0 - v;
    } else {
        m.eroded -= v; // came into R0 from outside it: the erosion is net
    }
}
} // namespace

std::size_t ErosionBudget::initialIndex(const SoilParticles& now, std::size_t i,
                                        std::vector<char>& seen) const {
    const auto j = index_.find(now.id[i]);
    if (j == index_.end())
        runError("{}: soil particle id {} is not in the first output {}: the erosion budget needs "
                 "the same particles in every output",
                 now.source, now.id[i], source_);
    if (seen[j->second]++) runError("{}: soil particle id {} appears twice", now.source, now.id[i]);
    return j->second;
}

void ErosionBudget::addToColumns(const SoilParticles& now, std::size_t i, std::size_t j, bool inR0,
                                 ColumnSums& sums) const {
    const bool began = inBed0_[j];
    if (began && !inR0) { // left R0: eroded from the column it began in
        if (initialColumn_[j] != kNone) sums.eroded[initialColumn_[j]] += volume0_[j];
    } else if (const auto k = profileColumn(now.points[i]); k && inR0) {
        if (began)
            sums.settlement[*k] += volume0_[j] - now.volume[i]; // stayed: compaction in place
        else
            sums.eroded[*k] -= now.volume[i]; // came into R0 from outside it: the erosion is net
    }
}

ErosionMeasures ErosionBudget::measure(const SoilParticles& now) const {
    ErosionMeasures m;
    m.surface = surfaceOf(now.points, profile_);
    const SurfaceProfile budgetSurface = surfaceOf(now.points, budget_);
    const std::size_t n = m.surface.height.size();
    ColumnSums sums{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    std::vector<char> seen(volume0_.size(), 0);
    for (std::size_t i = 0; i < now.points.size(); ++i) {
        const std::size_t j = initialIndex(now, i, seen);
        const Location at = locate(now.points[i], budget_, budgetSurface, initialBudgetSurface_);
        tally(at, inBed0_[j], volume0_[j], now.volume[i], m);
        addToColumns(now, i, j, at.place == Place::initialBed, sums);
    }
    for (std::size_t j = 0; j < seen.size(); ++j)
        if (inBed0_[j] && !seen[j]) m.lost += volume0_[j];
    std::tie(m.dropArea, m.riseArea) =
        surfaceChange(initialBudgetSurface_, budgetSurface, budgetFootprint_);
    m.residual = (m.dropArea - m.riseArea) - (m.eroded - m.deposited + m.settlement);
    m.residualFraction = m.residual / bedVolume_;
    m.erosionSurface = initialSurface_;
    m.settlementDepth.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        m.settlementDepth[k] = sums.settlement[k] / footprint_[k];
        m.erosionSurface.height[k] -= sums.eroded[k] / footprint_[k];
    }
    return m;
}

} // namespace tfsph
