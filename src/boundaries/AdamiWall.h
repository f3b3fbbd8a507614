#pragma once
// Wall particles of the generalised wall boundary condition of Adami, Hu & Adams (2012): their
// pressure is not their own (no continuity equation) but extrapolated from the fluid next to
// them at every rate evaluation, p_w = (sum_f p_f W_wf + g . sum_f rho~_f r_wf W_wf) / sum_f W_wf,
// and their density follows from the EOS. Under a soil bed the extrapolated pressure is the pore
// pressure, so the floor neither keeps an excess it started with nor drains the water into it.

#include "boundaries/BoundaryCondition.h"

namespace tfsph {

class AdamiWall final : public BoundaryCondition {
public:
    explicit AdamiWall(const Dictionary& dict);
    WallInteraction interaction() const override { return interaction_; }

private:
    WallInteraction interaction_;
};

} // namespace tfsph
