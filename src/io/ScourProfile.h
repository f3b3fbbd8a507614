#pragma once
// The soil surface of a scour scene from its soil particles, and the scour it measures against
// the initial surface (tfsphScourProfile; the seed paper's Figs. 5-9, 11-12, 14-16). The surface
// is the top of the bed (the centre plus dx/2 of the highest soil particle that lies within
// kSuspendedGap spacings of the next one below it, or of the bottom: grains lifted into the jet
// are not the bed, a crack inside the bed does not cut it) in each column `column` wide along the
// horizontal coordinate: x in 2D, the distance from the jet's axis in 3D.
//
// The erosion budget (ErosionBudget) tells the crater dug by soil that left from the settlement of
// a bed that compacted in place, by following the soil particles by id from the first output.
// Every amount is a bulk volume, mass / density (the space grains and pores take: what a surface
// measures), per unit depth in 2D [m^2], in 3D [m^3].

#include "io/VtkInput.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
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

/// The largest |residual| of an erosion budget, as a fraction of the initial bed's volume, that
/// counts as closed (issue 24: the crater against the soil's mass within 2 %).
constexpr double kBudgetTolerance = 0.02;

/// The columns of a profile, as soilSurface takes them.
struct ProfileLayout {
    int dimension = 2;
    std::array<double, 2> axis{}; ///< 3D: the radial profile's vertical axis (x, y) [m]
    double start = 0.0, end = 0.0, column = 0.0, dx = 0.0, bottom = 0.0;
};

/// The lowest bottom (centre - dx/2) of `points` [m]: the floor of a profile.
double bedBottom(const std::vector<std::array<double, 3>>& points, int dimension, double dx);

/// The soil particles of one output: positions, persistent ids and bulk volumes m / rho.
struct SoilParticles {
    std::string source; ///< the file they were read from (for messages)
    std::vector<std::array<double, 3>> points;
    std::vector<std::int64_t> id;
    std::vector<double> volume;
};

/// The soil particles of `data`, read from `source`; a missing `id`, `mass` or `density` array,
/// one of the wrong length or a density that is not positive is a RunError naming both.
SoilParticles soilParticles(const VtpData& data, const std::string& source);

/// One output against the first. The budget is kept in budget columns one spacing wide (on the
/// initial lattice in 2D, rings from the axis in 3D) over the profile's extent rounded out to
/// whole spacings, whatever the profile's column: a column wider than a spacing, half covered by
/// a bed's edge or a thin runout, would count space that holds no soil. R0, the initial bed
/// region, is the area under the initial surface of the budget columns; a particle now lies in R0
/// when it is part of the bed (not suspended by soilSurface's rule) and its centre is below the
/// initial surface of the budget column it is in now. V0 and V: a particle's volume m / rho in the
/// first output and now.
struct ErosionMeasures {
    SurfaceProfile surface; ///< the top of the bed now (soilSurface, the profile's columns)
    /// The surface by erosion alone: the initial surface less, in each profile column, the depth
    /// of the soil eroded from it: V0 of the soil that began in R0 in the column and has left R0,
    /// less V of soil from outside R0 now in R0 in the column, over the column's footprint. It
    /// leaves out what settlement and the bed's flow in place did to the surface.
    SurfaceProfile erosionSurface;
    /// Per profile column: V0 - V of the soil in R0 now in it that began in R0, over its
    /// footprint [m]: how far compaction in place lowered it.
    std::vector<double> settlementDepth;
    /// Sum over the budget columns of footprint x (initial - current surface) where the surface
    /// dropped, and where it rose.
    double dropArea = 0.0, riseArea = 0.0;
    double eroded = 0.0;     ///< V0 of the soil that left R0 less V of soil that came into it
    double deposited = 0.0;  ///< V of the bed soil above the initial surface (the dune)
    double settlement = 0.0; ///< V0 - V of the soil that stayed in R0 (compaction; < 0: swelling)
    double suspended = 0.0;  ///< V0 of the soil suspended above the bed
    double lost = 0.0;       ///< V0 of the initial bed's particles missing from this output
    double residual = 0.0;   ///< (dropArea - riseArea) - (eroded - deposited + settlement)
    double residualFraction = 0.0; ///< residual / the initial bed's volume
};

/// The erosion budget of a scour scene against its first output: the initial surfaces, each
/// column's footprint and each particle's initial volume V0 and whether it began in the bed.
class ErosionBudget {
public:
    ErosionBudget(const SoilParticles& initial, const ProfileLayout& profile);

    const SurfaceProfile& initialSurface() const { return initialSurface_; }
    /// The initial bed's volume: the sum of V0 over the particles in R0 [m^2 or m^3].
    double bedVolume() const { return bedVolume_; }
    /// `now` against the first output; an id that the first output lacks or that repeats is a
    /// RunError naming both files.
    ErosionMeasures measure(const SoilParticles& now) const;

private:
    /// The first output's index of now's particle i, marked in `seen`; a RunError when it has
    /// none or is seen twice.
    std::size_t initialIndex(const SoilParticles& now, std::size_t i,
                             std::vector<char>& seen) const;
    /// The profile column q lies in, none outside the profile.
    std::optional<std::size_t> profileColumn(const std::array<double, 3>& q) const;
    /// Per profile column: the volume eroded from it (net) and the settlement of the soil in it.
    struct ColumnSums {
        std::vector<double> eroded, settlement;
    };
    /// Adds now's particle i (the first output's j; `inR0` now) to the column sums.
    void addToColumns(const SoilParticles& now, std::size_t i, std::size_t j, bool inR0,
                      ColumnSums& sums) const;

    static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

    ProfileLayout profile_, budget_; ///< the profile's columns and the budget's
    std::string source_;
    SurfaceProfile initialSurface_, initialBudgetSurface_;
    /// Per column of the profile and of the budget: the initial bed's volume in it over its
    /// height (a 2D column's width, a 3D ring's area as far as the bed covers it: a half tank
    /// against a mirror covers half).
    std::vector<double> footprint_, budgetFootprint_;
    std::unordered_map<std::int64_t, std::size_t> index_; ///< id -> initial particle
    std::vector<double> volume0_;
    std::vector<char> inBed0_;
    /// Per initial particle: its profile column at the start, npos outside the profile.
    std::vector<std::size_t> initialColumn_;
    double bedVolume_ = 0.0;
};

} // namespace tfsph
