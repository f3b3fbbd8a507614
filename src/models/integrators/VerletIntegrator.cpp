#include "models/integrators/VerletIntegrator.h"

#include "core/Checkpoint.h"
#include "core/Registry.h"

#include <algorithm>

namespace tfsph {

namespace {
/// One step of a further field, as for density: from the previous value over two steps, or an
/// Euler step from the current one.
template <int D> void leap(ParticleSet<D>& set, const std::string& f, double dt, bool euler) {
    auto& q = set.scalar(f);
    auto& prev = set.scalar(f + "Previous");
    const auto& rate = set.scalar(rateName(f));
    const double span = euler ? dt : 2.0 * dt;
    const auto n = static_cast<std::ptrdiff_t>(q.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const double base = euler ? q[i] : prev[i];
        prev[i] = q[i];
        q[i] = base + span * rate[i];
    }
}
} // namespace

template <int D>
VerletIntegrator<D>::VerletIntegrator(const Dictionary& dict)
    : eulerEvery_(dict.get<int>("eulerEvery", allowed::atLeast(1))) {}

template <int D> void VerletIntegrator<D>::prepare(IntegrationSystem<D>& system) {
    for (auto& s : system.integratedSets()) {
        s.set->addScalar("densityPrevious");
        s.set->scalar("densityPrevious") = s.set->scalar("density");
        for (const auto& f : s.scalars) s.set->addScalar(f + "Previous") = s.set->scalar(f);
        if (s.moving) {
            s.set->addVector("velocityPrevious");
            s.set->vector("velocityPrevious") = s.set->vector("velocity");
        }
    }
}

template <int D> double VerletIntegrator<D>::advance(IntegrationSystem<D>& system, double dtMax) {
    system.computeRates();
    const double dt = std::min(system.stableTimeStep(), dtMax);
    // The first step has no previous state to leap from, so it is an Euler step too.
    const bool euler = step_++ % eulerEvery_ == 0;
    // Leapfrog over two steps from the previous values, or one Euler step from the current.
    const double span = euler ? dt : 2.0 * dt;
    for (auto& s : system.integratedSets()) {
        auto& rho = s.set->scalar("density");
        auto& rhoPrev = s.set->scalar("densityPrevious");
        const auto& drho = s.set->scalar("densityRate");
        const auto n = static_cast<std::ptrdiff_t>(rho.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const double base = euler ? rho[i] : rhoPrev[i];
            rhoPrev[i] = rho[i];
            rho[i] = base + span * drho[i];
        }
        for (const auto& f : s.scalars) leap(*s.set, f, dt, euler);
        if (!s.moving) continue;
        auto& x = s.set->position();
        auto& v = s.set->vector("velocity");
        auto& vPrev = s.set->vector("velocityPrevious");
        const auto& a = s.set->vector("acceleration");
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const Vec<D> base = euler ? v[i] : vPrev[i];
            x[i] += dt * v[i] + 0.5 * dt * dt * a[i];
            vPrev[i] = v[i];
            v[i] = base + span * a[i];
        }
    }
    system.stateChanged();
    return dt;
}

// The step counter decides which steps are Euler steps, so a resumed run needs it.
template <int D> void VerletIntegrator<D>::saveState(CheckpointWriter& out) const {
    out.integer("Verlet.step", step_);
}

template <int D> void VerletIntegrator<D>::loadState(CheckpointReader& in) {
    step_ = in.integer("Verlet.step");
}

template class VerletIntegrator<2>;
template class VerletIntegrator<3>;

TFSPH_REGISTER_DIM(Integrator, VerletIntegrator, "Verlet",
                   "Verlet (Monaghan 1989) with an Euler step every eulerEvery steps")

} // namespace tfsph
