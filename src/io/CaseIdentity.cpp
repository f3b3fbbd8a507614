#include "io/CaseIdentity.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace tfsph {

namespace {
std::string contentHash(const std::string& path, const std::vector<std::string>& ignored) {
    YAML::Node node = YAML::LoadFile(path);
    if (node.IsMap())
        for (const auto& k : ignored) node.remove(k);
    YAML::Emitter e;
    e << node;
    return fmt::format("{:016x}", fnv1a(e.c_str(), e.size()));
}
} // namespace

const std::vector<std::string>& restartableControlKeys() {
    static const std::vector<std::string> keys = {"endTime",          "writeInterval", "maxSteps",
                                                  "progressInterval", "vtkFormat",     "checkpoint",
                                                  "restart",          "diagnosis"};
    return keys;
}

CheckpointIdentity identityOf(const Case& c) {
    CheckpointIdentity id{buildIdentity(), c.dimension(), {}};
    for (const std::string f :
         {"system/controlDict", "system/sphSchemes", "constant/phaseProperties",
          "constant/geometry", "constant/boundaryConditions"})
        id.dictionaries.emplace_back(f, contentHash(c.path(f), f == "system/controlDict"
                                                                   ? restartableControlKeys()
                                                                   : std::vector<std::string>{}));
    return id;
}

} // namespace tfsph
