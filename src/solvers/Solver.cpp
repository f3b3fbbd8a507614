#include "solvers/Solver.h"

#include "io/Phases.h"
#include "solvers/FluidSolver.h"
#include "solvers/SoilSolver.h"

namespace tfsph {

namespace {
template <template <int> class S>
std::unique_ptr<Solver> make(const Case& c, const PhaseDefinition& phase) {
    if (c.dimension() == 2) return std::make_unique<S<2>>(c, phase);
    return std::make_unique<S<3>>(c, phase);
}
} // namespace

std::unique_ptr<Solver> makeSolver(const Case& c) {
    const std::vector<PhaseDefinition> phases = readPhases(c);
    if (phases.size() > 1)
        c.phaseProperties().sub("phases").fail(
            phases[1].name, fmt::format("a scene of several phases ({} and {}) needs the "
                                        "two-fluid water-soil coupling, which is not built yet; "
                                        "run one phase on its own",
                                        phases[0].name, phases[1].name));
    const PhaseDefinition& phase = phases.front();
    return phase.material == "elastoPlastic" ? make<SoilSolver>(c, phase)
                                             : make<FluidSolver>(c, phase);
}

} // namespace tfsph
