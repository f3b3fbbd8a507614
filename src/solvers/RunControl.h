#pragma once
// The time loop of a run: steps to endTime, writes at every writeInterval, logs progress.

#include "core/Dictionary.h"
#include "io/Case.h"
#include "solvers/Solver.h"

#include <string>

namespace tfsph {

struct RunControl {
    explicit RunControl(const Dictionary& controlDict);
    double endTime;          ///< [s]
    double writeInterval;    ///< [s] between VTK writes
    long maxSteps;           ///< stop after this many steps (0: no limit)
    double progressInterval; ///< [s] wall time between plain progress lines off a terminal
};

struct RunSummary {
    long steps = 0;
    double time = 0.0;
    double wallSeconds = 0.0;
    int writes = 0;
    double stepsPerSecond() const;
};

/// Everything a run needs, read and validated from a case (unknown keys are errors).
struct PreparedRun {
    std::unique_ptr<Solver> solver;
    RunControl control;
};
PreparedRun prepareRun(const Case& c);

/// Logs the scene, then runs `solver` from t = 0 under `control`, writing VTK/<case>.pvd.
RunSummary run(const Case& c, Solver& solver, const RunControl& control);

/// The lines that say what a case enables: blocks and counts, models, dt, cost estimate.
std::vector<std::string> sceneReport(const Case& c, const Solver& solver,
                                     const RunControl& control);

} // namespace tfsph
