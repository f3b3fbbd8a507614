#pragma once
#include <array>

namespace tfsph::term {

/// The pressure of a wall particle w extrapolated from the water f beside it (Adami, Hu & Adams
/// 2012, Eq. 27, a fixed wall): p_w = (sum_f p_f W_wf + g . sum_f rho~_f r_wf W_wf) / sum_f W_wf,
/// r_wf = x_w - x_f, rho~ the intrinsic density (in a mixture the pore water's, rho / phi_l), so
/// that a wall under still water carries the hydrostatic pressure of its own depth. In double: a
/// wall row's pressure is a small difference of sums of about 10^4 Pa.
template <int D> struct WallPressureExtrapolation {
    double w = 0, pw = 0;
    std::array<double, D> rhoR{};

    void add(const std::array<double, D>& r, double W, double p, double rhoTilde) {
        w += W, pw += W * p;
        for (int d = 0; d < D; ++d) rhoR[d] += W * rhoTilde * r[d];
    }
    bool empty() const { return w <= 0; }
    template <class G> double pressure(const G& gravity) const {
        double hydrostatic = 0;
        for (int d = 0; d < D; ++d) hydrostatic += gravity[d] * rhoR[d];
        return (pw + hydrostatic) / w;
    }
};

} // namespace tfsph::term
