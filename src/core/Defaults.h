#pragma once
// The documented defaults of every dictionary key, read once from etc/defaults/*.yaml.

#include <yaml-cpp/yaml.h>

#include <string>

namespace tfsph {

class Defaults {
public:
    /// Defaults of one case dictionary ("controlDict", "sphSchemes", ...).
    static YAML::Node dictionary(const std::string& name);
    /// Defaults of one model's parameters: etc/defaults/models.yaml, category -> name.
    static YAML::Node model(const std::string& category, const std::string& name);
    /// The etc directory in use: $TFSPH_ETC, the installed one beside the library, or the
    /// source tree's.
    static std::string etcDir();
};

} // namespace tfsph
