#include "core/Registry.h"

namespace tfsph {

RegistryIndex& RegistryIndex::instance() {
    static RegistryIndex index;
    return index;
}

void RegistryIndex::add(const std::string& category, Lister lister) {
    listers_[category] = std::move(lister);
}

std::map<std::string, std::vector<RegistryEntryInfo>> RegistryIndex::all() const {
    std::map<std::string, std::vector<RegistryEntryInfo>> out;
    for (const auto& kv : listers_) out[kv.first] = kv.second();
    return out;
}

std::string& RegistryIndex::currentOrigin() {
    static std::string origin = "built-in";
    return origin;
}

} // namespace tfsph
