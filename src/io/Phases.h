#pragma once
// The phases of a case. constant/phaseProperties lists them by name under `phases:`, each with
// its `material:` (a registered Material, selected like any model, its defaults in
// etc/defaults/models.yaml) and that material's keys; system/sphSchemes gives a phase its own
// schemes under `phases.<name>` (absent: every default), with the defaults of its material from
// the `materials:` map of etc/defaults/sphSchemes.yaml. A phase may have any name: its geometry
// blocks and its output use it.

#include "io/Case.h"

#include <string>
#include <vector>

namespace tfsph {

struct PhaseDefinition {
    std::string name;
    std::string material;  ///< the registered Material: weaklyCompressible, elastoPlastic, ...
    Dictionary properties; ///< constant/phaseProperties phases.<name>
    Dictionary schemes;    ///< system/sphSchemes phases.<name>
};

/// Reads every phase, in file order. A case in the layout before phases had names (`water:` or
/// `soil:` at the top of constant/phaseProperties, a phase's schemes at the top of
/// system/sphSchemes) is refused with what to write instead.
std::vector<PhaseDefinition> readPhases(const Case& c);

} // namespace tfsph
