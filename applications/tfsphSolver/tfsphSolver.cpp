// tfsphSolver: runs a case directory (tfsphSolver -case DIR), writing VTK/<case>.pvd and
// log.tfsphSolver.

#include "core/Log.h"
#include "io/Application.h"
#include "io/Case.h"
#include "solvers/RunControl.h"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    using namespace tfsph;
    long maxSteps = -1;
    return runApplication(
        argc, argv, "tfsphSolver", "tfsph two-fluid SPH solver: runs a case directory",
        [&](CLI::App& app) {
            app.add_option("--maxSteps", maxSteps,
                           "stop after this many steps (overrides controlDict)");
        },
        [&](const AppOptions& opt) {
            Log::instance().open((std::filesystem::path(opt.caseDir) / "log.tfsphSolver").string());
            Case c(opt.caseDir);
            auto prepared = prepareRun(c);
            if (maxSteps >= 0) prepared.control.maxSteps = maxSteps;
            run(c, *prepared.solver, prepared.control);
        });
}
