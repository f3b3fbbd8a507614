#include "solvers/Solver.h"

#include "solvers/Scene.h"

namespace tfsph {

std::unique_ptr<Solver> makeSolver(const Case& c) {
    if (c.dimension() == 2) return std::make_unique<Scene<2>>(c);
    return std::make_unique<Scene<3>>(c);
}

} // namespace tfsph
