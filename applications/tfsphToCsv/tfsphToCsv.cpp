// tfsphToCsv: writes one block of the case's VTK output at one write time as CSV
// (x, y, z and every point array, vectors as name_0, name_1, name_2), for plots and scripts.

#include "core/Log.h"
#include "io/Application.h"
#include "io/Case.h"
#include "io/VtkInput.h"
#include "io/VtkOutput.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

int main(int argc, char** argv) {
    using namespace tfsph;
    std::string block = "water", output;
    double time = std::numeric_limits<double>::infinity();
    return runApplication(
        argc, argv, "tfsphToCsv", "Writes one block of the VTK output as CSV",
        [&](CLI::App& app) {
            app.add_option("--block", block, "block (phase or wall set)")->capture_default_str();
            app.add_option("--time", time, "write time to export (default: the latest)");
            app.add_option("--output", output,
                           "CSV file (default: postProcessing/<block>_<time>.csv)");
        },
        [&](const AppOptions& opt) {
            namespace fs = std::filesystem;
            fs::path vtk = fs::path(opt.caseDir) / "VTK";
            const Case c(opt.caseDir);
            const fs::path pvd = vtk / (c.name() + ".pvd");
            const PvdEntry* best = nullptr;
            auto entries = readPvd(pvd.string());
            for (const auto& e : entries) {
                if (e.name != block) continue;
                if (!best ||
                    (std::isinf(time) ? e.time >= best->time
                                      : std::abs(e.time - time) < std::abs(best->time - time)))
                    best = &e;
            }
            if (!best) inputError("{}: no block '{}' in the collection", pvd.string(), block);
            VtpData d = readVtp((vtk / best->file).string());
            std::string csv = "x,y,z";
            for (const auto& [name, a] : d.arrays)
                for (int c = 0; c < a.first; ++c)
                    csv += a.first == 1 ? "," + name : fmt::format(",{}_{}", name, c);
            csv += "\n";
            for (std::size_t i = 0; i < d.points.size(); ++i) {
                csv += fmt::format("{:.9g},{:.9g},{:.9g}", d.points[i][0], d.points[i][1],
                                   d.points[i][2]);
                for (const auto& [name, a] : d.arrays)
                    for (int c = 0; c < a.first; ++c)
                        csv += fmt::format(",{:.9g}", a.second[i * a.first + c]);
                csv += "\n";
            }
            if (output.empty()) {
                fs::create_directories(fs::path(opt.caseDir) / "postProcessing");
                output = (fs::path(opt.caseDir) / "postProcessing" /
                          fmt::format("{}_{:.6g}.csv", block, best->time))
                             .string();
            }
            writeFileAtomically(output, csv);
            info("Wrote {} (block {}, t = {} s, {} particles)", output, block, best->time,
                 d.points.size());
        });
}
