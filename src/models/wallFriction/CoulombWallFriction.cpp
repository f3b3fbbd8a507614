#include "models/wallFriction/CoulombWallFriction.h"

#include "core/Dictionary.h"
#include "core/Registry.h"

namespace tfsph {

CoulombWallFriction::CoulombWallFriction(const Dictionary& dict) {
    c_.coulomb = true;
    if (dict.has("frictionAngle"))
        c_.frictionAngle =
            dict.get<double>("frictionAngle", allowed::range(0.0, 90.0, false, true));
    c_.normalDamping = dict.get<double>("normalDamping", allowed::range(0.0, 1.0, false, false));
}

TFSPH_REGISTER(WallFriction, CoulombWallFriction, "Coulomb",
               "Coulomb friction of the soil on the wall, tan(delta) x the normal traction")

} // namespace tfsph
