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
/// defaults; none for a material from a plugin, which keeps its defaults in its own code).
YAML::Node schemeDefaults(const std::string& material) {
    const YAML::Node defaults = Defaults::dictionary("sphSchemes");
    const YAML::Node materials = defaults["materials"];
    if (!materials.IsMap()) return YAML::Node();
    const YAML::Node entry = materials[material];
    return entry.IsDefined() && entry.IsMap() ? entry : YAML::Node();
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
        out.push_back(
            {name, material, p, schemes.sub(name).withDefaults(schemeDefaults(material))});
    }
    return out;
}

} // namespace tfsph
