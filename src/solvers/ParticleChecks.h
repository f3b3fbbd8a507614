#pragma once
// Blow-up diagnosis shared by every solver: after each state change a solver checks each of its
// particle sets for a non-finite value in any field, a particle outside the domain and a
// collapsed density, and stops the run with a RunError that names the particle (id, set, kind,
// position), the field and its value and what to do. Escaped particles can be removed instead,
// where the case asks for it (diagnosis.escapedParticles: remove).

#include "core/CellList.h"
#include "core/Dictionary.h"
#include "core/ParticleSet.h"

#include <string>

namespace tfsph {

/// The keys of `diagnosis` in system/controlDict that the particle checks use.
struct ParticleChecks {
    explicit ParticleChecks(const Dictionary& controlDict);
    double minDensityRatio; ///< stop when rho < minDensityRatio * rho0
    bool removeEscaped;     ///< remove particles that leave the domain instead of stopping
};

/// Stops the run (RunError) at the lowest-index particle of `set` with a non-finite value in
/// any scalar or vector field, a position outside `grid` along a non-periodic axis, or a
/// "density" below `minDensity` [kg/m^3]. `kind` says what the set is ("phase", "wall set").
template <int D>
void checkSet(const ParticleSet<D>& set, const std::string& kind, const Grid<D>& grid,
              double minDensity);

/// Removes the particles of `set` outside `grid` along a non-periodic axis (finite positions
/// only: a non-finite one is left for checkSet to report) and logs them; returns how many.
template <int D>
std::size_t removeEscaped(ParticleSet<D>& set, const std::string& kind, const Grid<D>& grid);

/// "particle id 12 of phase 'water' at (0.1, 0.2)".
template <int D>
std::string describeParticle(const ParticleSet<D>& set, std::size_t i, const std::string& kind);

/// The particle of `set` with the largest magnitude of the (scalar or vector) field `field`,
/// described with that magnitude (for time-step collapse reports); empty for an empty set.
template <int D>
std::string largestMagnitude(const ParticleSet<D>& set, const std::string& field,
                             const std::string& kind);

} // namespace tfsph
