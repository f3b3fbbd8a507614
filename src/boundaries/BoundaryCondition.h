#pragma once
// Boundary conditions of wall particle sets (constant/boundaryConditions, one entry per wall
// set named in constant/geometry).

#include <vector>

namespace tfsph {

class Dictionary;

/// How a fluid phase interacts with a set of wall particles in the fused pair loop.
struct WallInteraction {
    bool clampDensity = true; ///< wall density never below rho0 (no suction at the wall)
    bool noSlip = true;       ///< laminar viscosity sees the wall velocity (no-slip)
    /// Per phase of the scene (by index): whether the wall set acts on it (its `phases` key,
    /// all by default; a screen holds the soil and lets the water through).
    std::vector<bool> actsOn;
};

class BoundaryCondition {
public:
    static const char* category() { return "boundaryCondition"; }
    virtual ~BoundaryCondition() = default;
    virtual WallInteraction interaction() const = 0;
};

} // namespace tfsph
