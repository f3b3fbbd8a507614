#pragma once
// The time loop of a run: steps to endTime, writes at every writeInterval, logs progress,
// writes checkpoints and resumes from them, stops cleanly on SIGINT/SIGTERM, and turns a
// blow-up into a diagnosis (step, time, particle, field) with the last good state written.

#include "core/Dictionary.h"
#include "io/Case.h"
#include "solvers/Solver.h"

#include <string>

namespace tfsph {

struct RunControl {
    explicit RunControl(const Dictionary& controlDict);
    double endTime;          ///< [s]
    double writeInterval;    ///< [s] between VTK writes
    long maxSteps;           ///< stop at this step number (0: no limit); counts across restarts
    double progressInterval; ///< [s] wall time between plain progress lines off a terminal
    struct Checkpoints {
        double interval;     ///< [s] simulated time between checkpoints (0: none)
        double wallInterval; ///< [s] wall-clock time between checkpoints (0: none)
        int keep;            ///< newest checkpoints kept
        bool enabled() const { return interval > 0 || wallInterval > 0; }
    } checkpoint;
    std::string restart;     ///< "none", "latest" or a checkpoint file (relative to the case)
    double minTimeStepRatio; ///< stop when the stable step < ratio * the initial estimate
    int lastGoodEvery;       ///< keep the state every N steps for a blow-up report (0: never)
};

struct RunSummary {
    long steps = 0; ///< the step number reached (counting the steps before a restart)
    double time = 0.0;
    double wallSeconds = 0.0;
    int writes = 0;
    std::string lastCheckpoint; ///< the newest checkpoint file written, empty if none
};

/// Everything a run needs, read and validated from a case (unknown keys are errors).
struct PreparedRun {
    std::unique_ptr<Solver> solver;
    RunControl control;
};
PreparedRun prepareRun(const Case& c);

/// Logs the scene, then runs `solver` from t = 0 (or from the checkpoint `control.restart`
/// names) under `control`, writing VTK/<case>.pvd and checkpoint/. A blow-up is a RunError
/// with the diagnosis, SIGINT/SIGTERM (installStopHandlers) an Interrupted after a checkpoint.
RunSummary run(const Case& c, Solver& solver, const RunControl& control);

/// The lines that say what a case enables: blocks and counts, models, dt, cost estimate.
std::vector<std::string> sceneReport(const Case& c, const Solver& solver,
                                     const RunControl& control);

} // namespace tfsph
