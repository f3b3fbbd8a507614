#pragma once
// The phases of a case. constant/phaseProperties lists them by name under `phases:`, each with
// its `material:` and that material's keys; system/sphSchemes gives a phase its own schemes
// under `phases.<name>` (absent: every default). Both dictionaries of a phase take their
// defaults from the entry of its material under `materials:` in etc/defaults, so that a phase
// may have any name (the name its geometry blocks and output use).

#include "io/Case.h"

#include <string>
#include <vector>

namespace tfsph {

struct PhaseDefinition {
    std::string name;
    std::string material;  ///< weaklyCompressible | elastoPlastic
    Dictionary properties; ///< constant/phaseProperties phases.<name>
    Dictionary schemes;    ///< system/sphSchemes phases.<name>
};

/// The materials a phase can have.
const std::vector<std::string>& materialNames();

/// Reads every phase, in file order. A case in the layout before phases had names (`water:` or
/// `soil:` at the top of constant/phaseProperties, a phase's schemes at the top of
/// system/sphSchemes) is refused with what to write instead.
std::vector<PhaseDefinition> readPhases(const Case& c);

} // namespace tfsph
