#pragma once
// Particle shifting of Xu, Stansby & Laurence (2009), as the seed paper gives it (Eqs. 25-26):
//   dx_i/dt = v_i + dv_i,  dv_i = chi / m_T sum_j m_j r_ij / r_ij^3 r_0^2 v_max,
// r_0 = sum_j r_ij / N the mean neighbour distance, m_T = sum_j m_j, v_max the largest speed of
// the phase; the position moves by dv_i dt after each step, the velocity is kept.

#include "models/shifting/Shifting.h"

namespace tfsph {

class XuShifting final : public Shifting {
public:
    explicit XuShifting(const Dictionary& dict);
    void displacements(const ShiftingSums* sums, const double* speed, std::size_t n,
                       const ShiftingContext& c, double* out) const override;
    std::string describe() const override;

private:
    double chi_;
};

} // namespace tfsph
