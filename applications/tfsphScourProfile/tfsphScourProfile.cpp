// tfsphScourProfile: the soil surface of a scour scene from the case's VTK output, at every write
// time, against the first one: postProcessing/scourProfile_<time>.csv (x or r, surface, depth)
// and postProcessing/scour.csv (t, depth at the axis, the largest depth eps_m and where, the
// crater's width, the dune crest and where). 2D profiles run along x; 3D ones are radial about
// the jet's vertical axis (z up).

#include "core/Log.h"
#include "io/Application.h"
#include "io/Case.h"
#include "io/ScourProfile.h"
#include "io/VtkInput.h"
#include "io/VtkOutput.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>

int main(int argc, char** argv) {
    using namespace tfsph;
    std::string block = "soil";
    std::vector<double> axis;
    double column = 0.0, from = std::numeric_limits<double>::quiet_NaN(), to = from;
    return runApplication(
        argc, argv, "tfsphScourProfile",
        "Soil surface, scour depth, crater width and dune crest from a case's VTK output",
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
            SurfaceProfile initial;
            double bottom = 0.0;
            std::string summary = "t,axisDepth,maxDepth,maxDepthAt,width,crestHeight,crestAt\n";
            int times = 0;
            for (const auto& e : readPvd((vtk / (c.name() + ".pvd")).string())) {
                if (e.name != block) continue;
                const auto points = readVtp((vtk / e.file).string()).points;
                if (times == 0) {
                    bottom = std::numeric_limits<double>::infinity();
                    for (const auto& p : points) bottom = std::min(bottom, p[dim - 1] - 0.5 * dx);
                    initial = soilSurface(points, dim, centre, start, end, width, dx, bottom);
                }
                const SurfaceProfile now =
                    soilSurface(points, dim, centre, start, end, width, dx, bottom);
                const ScourMeasures m = measureScour(initial, now, jet);
                std::string csv = fmt::format("{},surface,depth\n", dim == 2 ? "x" : "r");
                for (std::size_t k = 0; k < now.height.size(); ++k)
                    csv += fmt::format("{:.6g},{:.6g},{:.6g}\n", now.centre(k), now.height[k],
                                       initial.height[k] - now.height[k]);
                writeFileAtomically((out / fmt::format("scourProfile_{:.6g}.csv", e.time)).string(),
                                    csv);
                summary += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", e.time,
                                       m.axisDepth, m.maxDepth, m.maxDepthAt, m.width,
                                       m.crestHeight, m.crestAt);
                ++times;
            }
            if (times == 0) inputError("{}: no block '{}' in the .pvd", vtk.string(), block);
            writeFileAtomically((out / "scour.csv").string(), summary);
            info("Wrote {} and {} profiles (scourProfile_<t>.csv)", (out / "scour.csv").string(),
                 times);
        });
}
