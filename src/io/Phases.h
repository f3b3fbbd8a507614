#pragma once
// The phases of a case. constant/phaseProperties lists them by name under `phases:`, each with
// its `material:` (a registered Material, selected like any model, its defaults in
// etc/defaults/models.yaml) and that material's keys; system/sphSchemes gives a phase its own
// schemes under `phases.<name>` (absent: every default), with the defaults of its material from
// the `materials:` map of etc/defaults/sphSchemes.yaml. A phase may have any name: its geometry
// blocks and its output use it.

#include "io/Case.h"

#include <array>
#include <string>
#include <vector>

namespace tfsph {

struct PhaseDefinition {
    std::string name;
    std::string material;  ///< the registered Material: weaklyCompressible, elastoPlastic, ...
    Dictionary properties; ///< constant/phaseProperties phases.<name>
    Dictionary schemes;    ///< system/sphSchemes phases.<name>
};

/// An interaction between two phases (constant/phaseProperties interactions.<name>).
struct InteractionDefinition {
    std::string name;
    std::string type;                  ///< the registered Interaction: twoFluidMixture, ...
    std::array<std::string, 2> phases; ///< [fluid, solid] for a mixture
    Dictionary properties;             ///< constant/phaseProperties interactions.<name>
    Dictionary schemes;                ///< system/sphSchemes interactions.<name>
};

/// Reads every phase, in file order. A case in the layout before phases had names (`water:` or
/// `soil:` at the top of constant/phaseProperties, a phase's schemes at the top of
/// system/sphSchemes) is refused with what to write instead.
std::vector<PhaseDefinition> readPhases(const Case& c);

/// Reads every interaction, in file order: each names two distinct phases of `phases`, and a
/// case of several phases couples every phase to another (a phase on its own among others would
/// be a second scene in one run).
std::vector<InteractionDefinition> readInteractions(const Case& c,
                                                    const std::vector<PhaseDefinition>& phases);

} // namespace tfsph
