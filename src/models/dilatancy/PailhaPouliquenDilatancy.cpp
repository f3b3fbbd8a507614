#include "models/dilatancy/PailhaPouliquenDilatancy.h"

#include "core/Registry.h"

#include <fmt/format.h>

#include <cmath>

namespace tfsph {

PailhaPouliquenDilatancy::PailhaPouliquenDilatancy(const Dictionary& dict)
    : K3_(dict.get<double>("K3", allowed::positive())),
      phiEq_(dict.get<double>("phiEq", allowed::range(0.0, 1.0, true, true))),
      nonlocalLength_(dict.get<double>("nonlocalLength", allowed::nonNegative())),
      nonlocalWeight_(dict.get<double>("nonlocalWeight", allowed::range(1.0, 4.0, false, false))),
      fluidViscosity_(dict.get<double>("fluidViscosity", allowed::nonNegative())) {
    if (nonlocalWeight_ != 1.0 && nonlocalLength_ == 0.0)
        dict.fail("nonlocalWeight", fmt::format("{} weighs the average over nonlocalLength, which "
                                                "is 0: allowed 1, or a nonlocalLength > 0",
                                                nonlocalWeight_));
}

double PailhaPouliquenDilatancy::angle(double phi, double shearRate, double pressure) const {
    if (fluidViscosity_ == 0.0) return std::atan(K3_ * (phi - phiEq_)); // Eq. 8
    // phi_eq / (1 + sqrt(J)) written as phi_eq sqrt(p') / (sqrt(p') + sqrt(eta_f gamma dot)):
    // finite at p' = 0, where the steady state of a sheared suspension is no packing at all.
    const double root = std::sqrt(std::max(pressure, 0.0));
    const double rate = std::sqrt(fluidViscosity_ * std::max(shearRate, 0.0));
    const double steady = root + rate > 0.0 ? phiEq_ * root / (root + rate) : phiEq_;
    return std::atan(std::min(K3_ * (phi - steady), 1.0)); // Eq. 8 on phi_eq(J)
}

TFSPH_REGISTER(
    Dilatancy, PailhaPouliquenDilatancy, "PailhaPouliquen",
    "critical-state dilatancy angle, Pailha & Pouliquen (2009), Eq. 8 (Eq. 7 by the potential)")

} // namespace tfsph
