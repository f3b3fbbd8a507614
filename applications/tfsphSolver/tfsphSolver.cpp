// tfsphSolver: runs a case directory (tfsphSolver -case DIR), writing VTK/<case>.pvd,
// checkpoint/ and log.tfsphSolver; -restart latest resumes from the newest checkpoint.

#include "core/Log.h"
#include "core/StopSignal.h"
#include "io/Application.h"
#include "io/Case.h"
#include "solvers/RunControl.h"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    using namespace tfsph;
    long maxSteps = -1;
    std::string restart;
    return runApplication(
        argc, argv, "tfsphSolver", "tfsph two-fluid SPH solver: runs a case directory",
        [&](CLI::App& app) {
            app.add_option("--maxSteps", maxSteps,
                           "stop at this step number (overrides controlDict)");
            app.add_option("--restart", restart,
                           "none, latest or a checkpoint file: resume from it (overrides "
                           "controlDict's restart)");
        },
        [&](const AppOptions& opt) {
            // A resumed run adds to the log of the run it continues.
            Log::instance().open((std::filesystem::path(opt.caseDir) / "log.tfsphSolver").string(),
                                 !restart.empty() && restart != "none");
            Case c(opt.caseDir);
            auto prepared = prepareRun(c);
            if (maxSteps >= 0) prepared.control.maxSteps = maxSteps;
            if (!restart.empty()) prepared.control.restart = restart;
            installStopHandlers();
            run(c, *prepared.solver, prepared.control);
        });
}
