#pragma once
// How the soil meets a wall set (constant/boundaryConditions <wall set>.wallFriction). `none`:
// the wall carries the soil's extrapolated stress and a mirrored velocity (no-slip or free slip
// by the condition's noSlip). `Coulomb`: a friction contact, mu = tan(delta): the soil-wall
// pairs carry their normal traction alone, with an optional normal dashpot, and no tension
// (term::CoulombWallStress), and each particle's friction, bounded by mu times the wall's push
// on it, acts once every other force is in (term::coulombFriction). A model supplies the
// coefficients; the soil's material evaluates the contact.

#include <limits>

namespace tfsph {

class Dictionary;

struct WallFrictionCoefficients {
    bool coulomb = false;
    /// The wall friction angle delta [deg]; NaN: the soil's own friction angle (a rough wall).
    double frictionAngle = std::numeric_limits<double>::quiet_NaN();
    /// zeta of the wall's normal dashpot, a traction zeta rho c v_n taken from the contact while
    /// the soil leaves the wall (v_n > 0, the rebound): the share of the soil's impedance rho c
    /// (c = sqrt(E / rho)); 0: none.
    double normalDamping = 0.0;
};

class WallFriction {
public:
    static const char* category() { return "wallFriction"; }
    virtual ~WallFriction() = default;
    virtual WallFrictionCoefficients coefficients() const = 0;
};

} // namespace tfsph
