#pragma once
// Dynamic boundary particles (Crespo, Gomez-Gesteira & Dalrymple 2007): fixed wall particles
// that obey the continuity equation and the EOS of the fluid they touch, so that the pressure
// they build up repels the fluid; several layers cover the kernel support.

#include "boundaries/BoundaryCondition.h"

namespace tfsph {

class DynamicBoundary final : public BoundaryCondition {
public:
    explicit DynamicBoundary(const Dictionary& dict);
    WallInteraction interaction() const override { return interaction_; }

private:
    WallInteraction interaction_;
};

} // namespace tfsph
