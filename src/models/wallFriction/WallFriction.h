#pragma once
// How the soil meets a wall set in the tangential direction (constant/boundaryConditions
// <wall set>.wallFriction). `none`: the wall carries the soil's extrapolated stress and a
// mirrored velocity (no-slip or free slip by the condition's noSlip). `Coulomb`: a friction
// contact, mu = tan(delta): each soil-wall pair's shear traction on the wall's plane is bounded by
// mu times its normal one and the pair holds no tension (term::CoulombWallStress); below the
// bound the wall is rough, at mu = 0 the pair carries no shear. A model supplies the
// coefficients; the soil's material evaluates the contact.

#include <limits>

namespace tfsph {

class Dictionary;

struct WallFrictionCoefficients {
    bool coulomb = false;
    /// The wall friction angle delta [deg]; NaN: the soil's own friction angle (a rough wall).
    double frictionAngle = std::numeric_limits<double>::quiet_NaN();
};

class WallFriction {
public:
    static const char* category() { return "wallFriction"; }
    virtual ~WallFriction() = default;
    virtual WallFrictionCoefficients coefficients() const = 0;
};

} // namespace tfsph
