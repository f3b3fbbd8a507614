// tfsphCheckCase: reads and validates a whole case without running it: every dictionary,
// key, unit and range, the particles of every block, the active physics terms, the estimated
// time step and the cost to endTime.

#include "core/Log.h"
#include "io/Application.h"
#include "io/Case.h"
#include "solvers/RunControl.h"

int main(int argc, char** argv) {
    using namespace tfsph;
    return runApplication(
        argc, argv, "tfsphCheckCase", "Validates a tfsph case directory without running it",
        nullptr, [](const AppOptions& opt) {
            Case c(opt.caseDir);
            auto prepared = prepareRun(c);
            info("Case {} ({}): all dictionaries valid", c.name(), c.dir());
            for (const auto& line : sceneReport(c, *prepared.solver, prepared.control))
                info("{}", line);
        });
}
