#include "io/ScourProfile.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace tfsph {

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
    for (const auto& q : points) {
        const double h = dimension == 2 ? q[0] : std::hypot(q[0] - axis[0], q[1] - axis[1]);
        const double k = std::floor((h - start) / column);
        if (k < 0 || k >= static_cast<double>(n)) continue;
        heights[static_cast<std::size_t>(k)].push_back(dimension == 2 ? q[1] : q[2]);
    }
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

} // namespace tfsph
