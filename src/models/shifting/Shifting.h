#pragma once
// Particle shifting (system/sphSchemes phases.<name>.shifting): after each step the particles of
// a water phase move by a small displacement that spreads them evenly, their velocity kept, so
// that no voids open where the flow stretches the particle distribution (seed paper Eqs. 25-26,
// Fig. 13). The material gathers per particle, over its phase, its images and the walls within
// the kernel support, the sums of ShiftingSums once per step (only when a model is active: a
// scene without shifting runs no pass); the model turns them into displacements, one call per
// pass.

#include <array>
#include <cstddef>
#include <string>

namespace tfsph {

class Dictionary;

/// One particle's neighbour sums, over every neighbour j within the support (r_ij > 0).
struct ShiftingSums {
    std::array<double, 3> inverseSquare{}; ///< sum m_j r_ij / |r_ij|^3 [kg/m^2]
    std::array<double, 3> gradC{}; ///< sum V_j grad_i W_ij [1/m]: the concentration gradient
    double distance = 0.0;         ///< sum |r_ij| [m]
    double count = 0.0;            ///< N, the neighbours
    double mass = 0.0;             ///< sum m_j [kg]
    double concentration = 0.0;    ///< C_i = V_i W(0) + sum V_j W_ij [-]
};

/// What the displacement depends on besides the sums.
struct ShiftingContext {
    double h, dx, dt; ///< smoothing length, spacing, the step just taken [m, m, s]
    double maxSpeed;  ///< the phase's largest |v| [m/s]
    int dimension;
};

class Shifting {
public:
    static const char* category() { return "shifting"; }
    virtual ~Shifting() = default;
    virtual bool active() const { return true; }
    /// The displacements of n particles, D components each, written to out[D i + d].
    virtual void displacements(const ShiftingSums* sums, const double* speed, std::size_t n,
                               const ShiftingContext& c, double* out) const = 0;
    virtual std::string describe() const = 0;
};

} // namespace tfsph
