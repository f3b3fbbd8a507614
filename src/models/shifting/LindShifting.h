#pragma once
// Fickian particle shifting of Lind, Xu, Stansby & Rogers (2012): particles move down the
// gradient of their concentration C_i = sum_j V_j W_ij,
//   dr_i = -D grad C_i,  D = A h |v_i| dt
// (the coefficient in the form of Skillen et al. 2013, A = 2), the velocity kept. At the free
// surface, where C_i is below `surfaceConcentration` (the kernel is cut short), only the part of
// dr_i along the surface is kept (Lind's free-surface correction: no particle is pushed out of
// the water). A displacement is at most `maxDisplacement` h.

#include "models/shifting/Shifting.h"

namespace tfsph {

class LindShifting final : public Shifting {
public:
    explicit LindShifting(const Dictionary& dict);
    void displacements(const ShiftingSums* sums, const double* speed, std::size_t n,
                       const ShiftingContext& c, double* out) const override;
    std::string describe() const override;

private:
    double coefficient_, surfaceConcentration_, maxDisplacement_;
};

} // namespace tfsph
