#pragma once
// Coulomb friction between the soil and a wall set: the shear traction on the wall at most
// tan(delta) times the normal one (WallFriction.h). delta defaults to the soil's own friction
// angle, a rough wall.

#include "models/wallFriction/WallFriction.h"

namespace tfsph {

class CoulombWallFriction final : public WallFriction {
public:
    /// Reads frictionAngle [deg], optional, and normalDamping [-] in [0, 1].
    explicit CoulombWallFriction(const Dictionary& dict);
    WallFrictionCoefficients coefficients() const override { return c_; }

private:
    WallFrictionCoefficients c_;
};

} // namespace tfsph
