// tfsphScourProfile: the soil surface of a scour scene from the case's VTK output, at every write
// time, against the first one: postProcessing/scourProfile_<time>.csv (x or r, surface, depth,
// settlement, erosion depth) and postProcessing/scour.csv (t, depth at the axis, the largest depth
// eps_m and where, the crater's width, the dune crest and where, the same depths by erosion alone,
// and the erosion budget: eroded, deposited, settlement, suspended, lost and the residual). 2D
// profiles run along x; 3D ones are radial about the jet's vertical axis (z up).

#include "core/Log.h"
#include "io/Application.h"
#include "io/Case.h"
#include "io/ScourProfile.h"
#include "io/VtkInput.h"
#include "io/VtkOutput.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

namespace {

using namespace tfsph;

/// scourProfile_<t>.csv: per column its centre, the surface, the depth, the settlement and the
/// depth by erosion alone.
std::string profileCsv(const SurfaceProfile& initial, const ErosionMeasures& e, int dimension) {
    std::string csv =
        fmt::format("{},surface,depth,settlement,erosionDepth\n", dimension == 2 ? "x" : "r");
    for (std::size_t k = 0; k < e.surface.height.size(); ++k)
        csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", e.surface.centre(k),
                           e.surface.height[k], initial.height[k] - e.surface.height[k],
                           e.settlementDepth[k], initial.height[k] - e.erosionSurface.height[k]);
    return csv;
}

constexpr const char* kSummaryHeader =
    "t,axisDepth,maxDepth,maxDepthAt,width,crestHeight,crestAt,axisErosionDepth,maxErosionDepth,"
    "dropArea,riseArea,eroded,deposited,settlement,suspended,lost,residual,residualFraction\n";

/// One row of scour.csv: the scour of the surface (m), by erosion alone (erosion) and the budget.
std::string summaryRow(double t, const ScourMeasures& m, const ScourMeasures& erosion,
                       const ErosionMeasures& e) {
    return fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},"
                       "{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
                       t, m.axisDepth, m.maxDepth, m.maxDepthAt, m.width, m.crestHeight, m.crestAt,
                       erosion.axisDepth, erosion.maxDepth, e.dropArea, e.riseArea, e.eroded,
                       e.deposited, e.settlement, e.suspended, e.lost, e.residual,
                       e.residualFraction);
}

/// A warning for a budget that does not close or that lost particles, naming the file.
void checkBudget(const ErosionMeasures& e, const ErosionBudget& budget, const std::string& file) {
    if (std::abs(e.residualFraction) > kBudgetTolerance)
        info("Warning: {}: the erosion budget does not close: residual {:.4g} ({:.2g} % of the "
             "initial bed's {:.4g}; tolerance {:g} %)",
             file, e.residual, 100 * e.residualFraction, budget.bedVolume(),
             100 * kBudgetTolerance);
    if (e.lost > 0)
        info("Warning: {}: soil particles of the initial bed are missing ({:.4g}, {:.2g} % of "
             "it): the budget counts them nowhere",
             file, e.lost, 100 * e.lost / budget.bedVolume());
}

} // namespace

int main(int argc, char** argv) {
    using namespace tfsph;
    std::string block = "soil";
    std::vector<double> axis;
    double column = 0.0, from = std::numeric_limits<double>::quiet_NaN(), to = from;
    return runApplication(
        argc, argv, "tfsphScourProfile",
        "Soil surface, scour depth, crater width, dune crest and erosion budget from a case's VTK "
        "output",
        [&](CLI::App& app) {
            app.add_option("--block", block, "the soil block (phase)")->capture_default_str();
            app.add_option("--axis", axis,
                           "the jet's axis: x in 2D (default the profile's start), x,y in 3D "
                           "(required)");
            app.add_option("--column", column, "column width [m] (default 2 particle spacings)");
            app.add_option("--from", from, "profile start [m] (default the domain's, or 0 in 3D)");
            app.add_option("--to", to, "profile end [m] (default the domain's)");
        },
        [&](const AppOptions& opt) {
            namespace fs = std::filesystem;
            Case c(opt.caseDir);
            const int dim = c.dimension();
            const double dx = c.geometry().get<double>("particleSpacing", allowed::positive());
            const auto lo = c.geometry().sub("domain").get<std::vector<double>>("min");
            const auto hi = c.geometry().sub("domain").get<std::vector<double>>("max");
            if (dim == 3 && axis.size() != 2)
                inputError("tfsphScourProfile: --axis x,y is required in 3D (the radial profile's "
                           "vertical axis)");
            if (dim == 2 && axis.size() > 1)
                inputError("tfsphScourProfile: --axis takes one number (x) in 2D");
            const double start = std::isnan(from) ? (dim == 2 ? lo[0] : 0.0) : from;
            const double end =
                std::isnan(to) ? (dim == 2 ? hi[0] : std::hypot(hi[0] - lo[0], hi[1] - lo[1])) : to;
            const double width = column > 0 ? column : 2.0 * dx;
            const std::array<double, 2> centre =
                dim == 3 ? std::array<double, 2>{axis[0], axis[1]}
                         : std::array<double, 2>{axis.empty() ? start : axis[0], 0.0};
            const double jet = dim == 3 ? 0.0 : centre[0];
            const fs::path vtk = fs::path(opt.caseDir) / "VTK";
            const fs::path out = fs::path(opt.caseDir) / "postProcessing";
            fs::create_directories(out);
            ProfileLayout layout{dim, centre, start, end, width, dx, 0.0};
            std::optional<ErosionBudget> budget;
            std::string summary = kSummaryHeader, last;
            int times = 0;
            for (const auto& e : readPvd((vtk / (c.name() + ".pvd")).string())) {
                if (e.name != block) continue;
                const std::string file = (vtk / e.file).string();
                const SoilParticles soil = soilParticles(readVtp(file), file);
                if (!budget) {
                    layout.bottom = bedBottom(soil.points, dim, dx);
                    budget.emplace(soil, layout);
                }
                const SurfaceProfile& initial = budget->initialSurface();
                const ErosionMeasures a = budget->measure(soil);
                checkBudget(a, *budget, file);
                last = fmt::format("t = {:g} s: eroded {:.4g}, deposited {:.4g}, settlement "
                                   "{:.4g}, suspended {:.4g}, residual {:.2g} % of the bed",
                                   e.time, a.eroded, a.deposited, a.settlement, a.suspended,
                                   100 * a.residualFraction);
                writeFileAtomically((out / fmt::format("scourProfile_{:.6g}.csv", e.time)).string(),
                                    profileCsv(initial, a, dim));
                summary += summaryRow(e.time, measureScour(initial, a.surface, jet),
                                      measureScour(initial, a.erosionSurface, jet), a);
                ++times;
            }
            if (times == 0) inputError("{}: no block '{}' in the .pvd", vtk.string(), block);
            writeFileAtomically((out / "scour.csv").string(), summary);
            info("Wrote {} and {} profiles (scourProfile_<t>.csv); at {} ({})",
                 (out / "scour.csv").string(), times, last, dim == 2 ? "m^2 per m" : "m^3");
        });
}
