#include "core/Defaults.h"

#include "core/Error.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

namespace tfsph {

namespace fs = std::filesystem;

std::string Defaults::etcDir() {
    if (const char* env = std::getenv("TFSPH_ETC")) return env;
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&Defaults::etcDir), &info) && info.dli_fname) {
        fs::path installed =
            fs::path(info.dli_fname).parent_path().parent_path() / "share/tfsph/etc";
        if (fs::exists(installed / "defaults")) return installed.string();
    }
    if (fs::exists(fs::path(TFSPH_SOURCE_ETC) / "defaults")) return TFSPH_SOURCE_ETC;
    return TFSPH_INSTALL_ETC;
}

namespace {
YAML::Node loadDefaults(const std::string& name) {
    static std::map<std::string, YAML::Node> cache;
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    fs::path file = fs::path(Defaults::etcDir()) / "defaults" / (name + ".yaml");
    if (!fs::exists(file))
        inputError("{}: the defaults of '{}' are missing (the etc directory in use is {}; set "
                   "TFSPH_ETC to tfsph's etc directory)",
                   file.string(), name, Defaults::etcDir());
    YAML::Node node;
    try {
        node = YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        inputError("{}: malformed defaults file: {}", file.string(), e.what());
    }
    cache[name] = node;
    return node;
}
} // namespace

YAML::Node Defaults::dictionary(const std::string& name) {
    return loadDefaults(name);
}

YAML::Node Defaults::model(const std::string& category, const std::string& name) {
    const YAML::Node models = loadDefaults("models");
    if (!models.IsMap() || !models[category].IsDefined() || !models[category].IsMap())
        return YAML::Node();
    const YAML::Node entry = models[category][name];
    if (entry.IsDefined() && entry.IsMap()) return entry;
    return YAML::Node();
}

} // namespace tfsph
