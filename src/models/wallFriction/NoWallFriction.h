#pragma once
// No friction law: the wall carries the soil's extrapolated stress (WallFriction.h).

#include "models/wallFriction/WallFriction.h"

namespace tfsph {

class NoWallFriction final : public WallFriction {
public:
    explicit NoWallFriction(const Dictionary&) {}
    WallFrictionCoefficients coefficients() const override { return {}; }
};

} // namespace tfsph
