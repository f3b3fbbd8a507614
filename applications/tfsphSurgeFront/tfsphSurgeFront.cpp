// tfsphSurgeFront: surge-front position of a dam break from the case's VTK output, written to
// postProcessing/surgeFront.csv (t, x_front, T, Z) and scored against Martin & Moyce (1952).

#include "core/Log.h"
#include "io/Application.h"
#include "io/Case.h"
#include "io/MartinMoyce.h"
#include "io/VtkInput.h"
#include "io/VtkOutput.h"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    using namespace tfsph;
    double a = 0.05715, g = 9.81;
    std::string data, block = "water";
    return runApplication(
        argc, argv, "tfsphSurgeFront", "Dam-break surge front from VTK output vs Martin & Moyce",
        [&](CLI::App& app) {
            app.add_option("--width", a, "initial column width a [m]")->capture_default_str();
            app.add_option("--gravity", g, "|g| [m/s^2]")->capture_default_str();
            app.add_option("--data", data, "Martin & Moyce T,Z table (CSV) to score against");
            app.add_option("--block", block, "the block to track")->capture_default_str();
        },
        [&](const AppOptions& opt) {
            namespace fs = std::filesystem;
            Case c(opt.caseDir);
            const double dx = c.geometry().get<double>("particleSpacing", allowed::positive());
            fs::path vtk = fs::path(opt.caseDir) / "VTK";
            std::vector<double> t, xf;
            for (const auto& e : readPvd((vtk / (c.name() + ".pvd")).string())) {
                if (e.name != block) continue;
                double m = -1e300;
                for (const auto& p : readVtp((vtk / e.file).string()).points) m = std::max(m, p[0]);
                t.push_back(e.time);
                xf.push_back(m + 0.5 * dx);
            }
            if (t.empty()) inputError("{}: no block '{}' in the .pvd", vtk.string(), block);
            auto nd = nondimensionalFront(t, xf, a, g);
            std::string csv = "t,x_front,T,Z\n";
            for (std::size_t k = 0; k < t.size(); ++k)
                csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}\n", t[k], xf[k], nd[k].T, nd[k].Z);
            fs::create_directories(fs::path(opt.caseDir) / "postProcessing");
            std::string out = (fs::path(opt.caseDir) / "postProcessing/surgeFront.csv").string();
            writeFileAtomically(out, csv);
            info("Wrote {} ({} times)", out, t.size());
            if (!data.empty()) {
                auto s = scoreFront(nd, readMartinMoyce(data));
                info("Martin & Moyce (1952): RMS relative error {:.2f} % with no shift, {:.2f} % "
                     "with "
                     "shift dT = {:.3f} ({} points, 0.84 <= T <= 3.0); acceptance 10 % / 5 %",
                     100 * s.rmsNoShift, 100 * s.rmsShifted, s.shift, s.points);
            }
        });
}
