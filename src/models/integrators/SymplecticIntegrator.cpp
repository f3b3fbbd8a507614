#include "models/integrators/SymplecticIntegrator.h"

#include "core/Registry.h"

#include <algorithm>

namespace tfsph {

namespace {
/// Half step of a further field from the start of the step, which it keeps in `f + "0"`.
template <int D> void predict(ParticleSet<D>& set, const std::string& f, double half) {
    auto& q = set.scalar(f);
    auto& q0 = set.scalar(f + "0");
    const auto& rate = set.scalar(rateName(f));
    const auto n = static_cast<std::ptrdiff_t>(q.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        q0[i] = q[i];
        q[i] += half * rate[i];
    }
}

/// Full step of a further field from the start of the step with the mid-step rate.
template <int D> void correct(ParticleSet<D>& set, const std::string& f, double dt) {
    auto& q = set.scalar(f);
    const auto& q0 = set.scalar(f + "0");
    const auto& rate = set.scalar(rateName(f));
    const auto n = static_cast<std::ptrdiff_t>(q.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) q[i] = q0[i] + dt * rate[i];
}
} // namespace

template <int D> void SymplecticIntegrator<D>::prepare(IntegrationSystem<D>& system) {
    for (auto& s : system.integratedSets()) {
        s.set->addScalar("density0");
        for (const auto& f : s.scalars) s.set->addScalar(f + "0");
        if (s.moving) {
            s.set->addVector("position0");
            s.set->addVector("velocity0");
        }
    }
}

template <int D>
double SymplecticIntegrator<D>::advance(IntegrationSystem<D>& system, double dtMax) {
    system.computeRates();
    const double dt = std::min(system.stableTimeStep(), dtMax);
    const double half = 0.5 * dt;
    for (auto& s : system.integratedSets()) {
        auto& rho = s.set->scalar("density");
        auto& rho0 = s.set->scalar("density0");
        const auto& drho = s.set->scalar("densityRate");
        const auto n = static_cast<std::ptrdiff_t>(rho.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            rho0[i] = rho[i];
            rho[i] += half * drho[i];
        }
        for (const auto& f : s.scalars) predict(*s.set, f, half);
        if (!s.moving) continue;
        auto& x = s.set->position();
        auto& v = s.set->vector("velocity");
        auto& x0 = s.set->vector("position0");
        auto& v0 = s.set->vector("velocity0");
        const auto& a = s.set->vector("acceleration");
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            x0[i] = x[i];
            v0[i] = v[i];
            x[i] += half * v[i];
            v[i] += half * a[i];
        }
    }
    system.stateChanged();
    system.computeRates();
    for (auto& s : system.integratedSets()) {
        auto& rho = s.set->scalar("density");
        const auto& rho0 = s.set->scalar("density0");
        const auto& drho = s.set->scalar("densityRate");
        const auto n = static_cast<std::ptrdiff_t>(rho.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const double eps = -drho[i] / rho[i] * dt;
            rho[i] = rho0[i] * (2.0 - eps) / (2.0 + eps);
        }
        for (const auto& f : s.scalars) correct(*s.set, f, dt);
        if (!s.moving) continue;
        auto& x = s.set->position();
        auto& v = s.set->vector("velocity");
        const auto& x0 = s.set->vector("position0");
        const auto& v0 = s.set->vector("velocity0");
        const auto& a = s.set->vector("acceleration");
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            v[i] = v0[i] + dt * a[i];
            x[i] = x0[i] + half * (v0[i] + v[i]);
        }
    }
    system.stateChanged();
    return dt;
}

template class SymplecticIntegrator<2>;
template class SymplecticIntegrator<3>;

TFSPH_REGISTER_DIM(Integrator, SymplecticIntegrator, "Symplectic",
                   "symplectic position-Verlet predictor-corrector, 2nd order")

} // namespace tfsph
