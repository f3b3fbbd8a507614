#pragma once
// The soil surface of a scour scene from its soil particles, and the scour it measures against
// the initial surface (tfsphScourProfile; the seed paper's Figs. 5-9, 11-12, 14-16). The surface
// is the top of the bed (the centre plus dx/2 of the highest soil particle that lies within
// kSuspendedGap spacings of the next one below it, or of the bottom: grains lifted into the jet
// are not the bed, a crack inside the bed does not cut it) in each column `column` wide along the
// horizontal coordinate: x in 2D, the distance from the jet's axis in 3D.

#include <array>
#include <vector>

namespace tfsph {

/// The clearance [spacings] between a soil particle's bottom and the top of the one below it
/// beyond which the particle is suspended rather than part of the bed.
constexpr double kSuspendedGap = 1.0;

/// Surface heights in the columns [start + k column, start + (k + 1) column).
struct SurfaceProfile {
    double start = 0.0, column = 0.0;
    std::vector<double> height;
    double centre(std::size_t k) const { return start + (static_cast<double>(k) + 0.5) * column; }
};

/// The profile of `points` (soil particles) over [start, end): the horizontal coordinate is
/// p[0] in 2D, and in 3D the distance of (p[0], p[1]) from the vertical axis through (axis[0],
/// axis[1]); the height is p[1] in 2D, p[2] in 3D. A column without soil (scoured to the
/// bottom) has the height `bottom`.
SurfaceProfile soilSurface(const std::vector<std::array<double, 3>>& points, int dimension,
                           const std::array<double, 2>& axis, double start, double end,
                           double column, double dx, double bottom);

/// The scour of `now` against `initial` (the same columns): depth eps = initial - now.
struct ScourMeasures {
    double axisDepth = 0.0;   ///< eps in the column at the axis [m]
    double maxDepth = 0.0;    ///< eps_m, the largest eps [m]
    double maxDepthAt = 0.0;  ///< its column centre [m]
    double width = 0.0;       ///< the crater's width at the initial level [m]
    double crestHeight = 0.0; ///< the dune crest, the largest -eps [m]
    double crestAt = 0.0;     ///< where (the centre of the highest columns' run) [m]
};

/// `axis`: the horizontal coordinate of the jet's axis (0 for a radial 3D profile); where there is
/// no crater (no dune) its depth (height) is 0 and its position the axis. The crater
/// is the run of columns around the deepest one where eps > 0; its width spans the crossings of
/// the initial level, interpolated between column centres. A crater that reaches the profile's
/// first column at the axis (a half scene against a mirror, a radial profile) is taken as
/// symmetric about the axis: its width is twice the far crossing's distance from it.
ScourMeasures measureScour(const SurfaceProfile& initial, const SurfaceProfile& now, double axis);

} // namespace tfsph
