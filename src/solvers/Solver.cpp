#include "solvers/Solver.h"

#include "solvers/FluidSolver.h"
#include "solvers/SoilSolver.h"

namespace tfsph {

namespace {
template <template <int> class S> std::unique_ptr<Solver> make(const Case& c) {
    if (c.dimension() == 2) return std::make_unique<S<2>>(c);
    return std::make_unique<S<3>>(c);
}
} // namespace

std::unique_ptr<Solver> makeSolver(const Case& c) {
    const Dictionary& phases = c.phaseProperties();
    const bool water = phases.has("water"), soil = phases.has("soil");
    if (water && soil)
        phases.fail("soil", "a case with both water and soil needs the two-fluid water-soil "
                            "coupling, which is not built yet; run either phase on its own");
    if (!water && !soil)
        phases.fail("water", "the case defines no phase; add a 'water:' or a 'soil:' dictionary");
    return soil ? make<SoilSolver>(c) : make<FluidSolver>(c);
}

} // namespace tfsph
