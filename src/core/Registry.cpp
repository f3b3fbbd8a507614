#include "core/Registry.h"

namespace tfsph {

RegistryIndex& RegistryIndex::instance() {
    static RegistryIndex index;
    return index;
}

void RegistryIndex::add(const std::string& category, Lister lister) {
    listers_[category].push_back(std::move(lister));
}

std::map<std::string, std::vector<RegistryEntryInfo>> RegistryIndex::all() const {
    std::map<std::string, std::vector<RegistryEntryInfo>> out;
    for (const auto& [category, listers] : listers_) {
        std::map<std::string, RegistryEntryInfo> byName; // one line per name for 2D and 3D tables
        for (const auto& lister : listers)
            for (auto& e : lister()) byName.emplace(e.name, std::move(e));
        for (auto& kv : byName) out[category].push_back(std::move(kv.second));
    }
    return out;
}

std::string& RegistryIndex::currentOrigin() {
    static std::string origin = "built-in";
    return origin;
}

} // namespace tfsph
