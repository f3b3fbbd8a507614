#pragma once
// Boundary conditions of wall particle sets (constant/boundaryConditions, one entry per wall
// set named in constant/geometry).

namespace tfsph {

class Dictionary;

/// How a fluid phase interacts with a set of wall particles in the fused pair loop.
struct WallInteraction {
    bool clampDensity = true; ///< wall density never below rho0 (no suction at the wall)
    bool noSlip = true;       ///< laminar viscosity sees the wall velocity (no-slip)
};

class BoundaryCondition {
public:
    static const char* category() { return "boundaryCondition"; }
    virtual ~BoundaryCondition() = default;
    virtual WallInteraction interaction() const = 0;
};

} // namespace tfsph
