#include "io/Phases.h"

#include "core/Defaults.h"

#include <algorithm>
#include <cctype>

namespace tfsph {

namespace {

void refuseUnnamedPhases(const Dictionary& properties) {
    for (const char* old : {"water", "soil"})
        if (properties.has(old))
            properties.fail(
                old, fmt::format(
                         "the phases are now listed by name under 'phases:', each with "
                         "its material; write 'phases: {{{}: {{material: {}, ...}}}}' "
                         "with the keys of '{}:' inside ({})",
                         old, std::string(old) == "water" ? "weaklyCompressible" : "elastoPlastic",
                         old, "docs/caseReference.md, constant/phaseProperties"));
}

void refuseTopLevelPhaseSchemes(const Dictionary& schemes) {
    for (const char* old : {"soil", "artificialViscosity", "densityDiffusion"})
        if (schemes.has(old))
            schemes.fail(old, fmt::format("the schemes of a phase are now under 'phases.<name>' "
                                          "(e.g. 'phases: {{water: {{{}: ...}}}}'); move '{}' "
                                          "there ({})",
                                          std::string(old) == "soil" ? "artificialStress" : old,
                                          old, "docs/caseReference.md, system/sphSchemes"));
}

/// A phase name becomes a file and directory name of the output: letters, digits, '_' and '-'.
void checkName(const Dictionary& phases, const std::string& name) {
    const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!ok)
        phases.fail(name, fmt::format("'{}' is not a phase name; allowed: letters, digits, '_' "
                                      "and '-'",
                                      name));
}

void checkSchemesNamePhases(const Dictionary& schemes, const std::vector<std::string>& names) {
    for (const auto& n : schemes.keys())
        if (std::find(names.begin(), names.end(), n) == names.end())
            schemes.fail(n, fmt::format("no phase of constant/phaseProperties is named '{}'; "
                                        "phases of this case: {}",
                                        n, fmt::join(names, ", ")));
}

/// The defaults of a phase's schemes by its material (the `materials:` map of the sphSchemes
/// defaults), or of an interaction's by its type (`interactionTypes:`); none for a model from a
/// plugin, which keeps its defaults in its own code.
YAML::Node schemeDefaults(const std::string& map, const std::string& model) {
    const YAML::Node defaults = Defaults::dictionary("sphSchemes");
    const YAML::Node models = defaults[map];
    if (!models.IsMap()) return YAML::Node();
    const YAML::Node entry = models[model];
    return entry.IsDefined() && entry.IsMap() ? entry : YAML::Node();
}

std::array<std::string, 2> interactionPhases(const Dictionary& entry,
                                             const std::vector<std::string>& names) {
    const auto phases = entry.get<std::vector<std::string>>("phases");
    if (phases.size() != 2 || phases[0] == phases[1])
        entry.fail("phases", fmt::format("expected two distinct phase names [fluid, solid], found "
                                         "[{}]",
                                         fmt::join(phases, ", ")));
    for (const auto& p : phases)
        if (std::find(names.begin(), names.end(), p) == names.end())
            entry.fail("phases", fmt::format("no phase is named '{}'; phases of this case: {}", p,
                                             fmt::join(names, ", ")));
    return {phases[0], phases[1]};
}

void checkEveryPhaseInteracts(const Dictionary& properties, const std::vector<std::string>& names,
                              const std::vector<InteractionDefinition>& interactions) {
    if (names.size() < 2) return;
    for (const auto& n : names) {
        const bool coupled = std::any_of(interactions.begin(), interactions.end(), [&](auto& i) {
            return i.phases[0] == n || i.phases[1] == n;
        });
        if (!coupled)
            properties.fail("phases",
                            fmt::format("phase '{}' interacts with no other phase of this case "
                                        "({}); add an entry to 'interactions:', e.g. "
                                        "'interactions: {{mixture: {{type: twoFluidMixture, "
                                        "phases: [water, soil]}}}}' (docs/caseReference.md)",
                                        n, fmt::join(names, ", ")));
    }
}

} // namespace

std::vector<PhaseDefinition> readPhases(const Case& c) {
    const Dictionary& properties = c.phaseProperties();
    refuseUnnamedPhases(properties);
    refuseTopLevelPhaseSchemes(c.sphSchemes());
    const Dictionary phases = properties.sub("phases");
    const std::vector<std::string> names = phases.keys();
    if (names.empty())
        properties.fail("phases", "the case defines no phase; list them by name, e.g. 'phases: "
                                  "{water: {material: weaklyCompressible, rho0: 1000, c0: 20}}' "
                                  "(materials: tfsphSolver -listModels material)");
    for (const auto& name : names) checkName(phases, name);
    const Dictionary schemes = c.sphSchemes().sub("phases");
    checkSchemesNamePhases(schemes, names);
    std::vector<PhaseDefinition> out;
    for (const auto& name : names) {
        const Dictionary p = phases.sub(name);
        const auto material = p.get<std::string>("material");
        out.push_back({name, material, p,
                       schemes.sub(name).withDefaults(schemeDefaults("materials", material))});
    }
    return out;
}

std::vector<InteractionDefinition> readInteractions(const Case& c,
                                                    const std::vector<PhaseDefinition>& phases) {
    std::vector<std::string> names;
    for (const auto& p : phases) names.push_back(p.name);
    const Dictionary& properties = c.phaseProperties();
    const Dictionary entries = properties.sub("interactions");
    const std::vector<std::string> interactionNames = entries.keys();
    const Dictionary schemes = c.sphSchemes().sub("interactions");
    for (const auto& n : schemes.keys())
        if (std::find(interactionNames.begin(), interactionNames.end(), n) ==
            interactionNames.end())
            schemes.fail(n,
                         fmt::format("no interaction of constant/phaseProperties is named "
                                     "'{}'; interactions of this case: {}",
                                     n,
                                     interactionNames.empty()
                                         ? std::string("none")
                                         : fmt::format("{}", fmt::join(interactionNames, ", "))));
    std::vector<InteractionDefinition> out;
    for (const auto& name : interactionNames) {
        checkName(entries, name);
        const Dictionary entry = entries.sub(name);
        const auto type = entry.get<std::string>("type");
        out.push_back({name, type, interactionPhases(entry, names), entry,
                       schemes.sub(name).withDefaults(schemeDefaults("interactionTypes", type))});
    }
    checkEveryPhaseInteracts(properties, names, out);
    return out;
}

} // namespace tfsph
