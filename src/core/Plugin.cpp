#include "core/Plugin.h"

#include "core/Error.h"
#include "core/Registry.h"

#include <dlfcn.h>

#include <filesystem>

namespace tfsph {

namespace fs = std::filesystem;

const char* version() {
    return TFSPH_BUILT_AGAINST_VERSION;
}

namespace {
std::string minorOf(const std::string& v) {
    return v.substr(0, v.rfind('.'));
}

std::string resolve(const std::string& lib, const std::vector<std::string>& searchDirs) {
    if (fs::path(lib).is_absolute()) return lib;
    for (const auto& dir : searchDirs)
        if (fs::exists(fs::path(dir) / lib)) return (fs::path(dir) / lib).string();
    return lib;
}
} // namespace

std::vector<LoadedPlugin> loadPlugins(const std::vector<std::string>& libs,
                                      const std::vector<std::string>& searchDirs,
                                      const std::string& where) {
    std::vector<LoadedPlugin> loaded;
    for (const auto& lib : libs) {
        std::string path = resolve(lib, searchDirs);
        RegistryIndex::currentOrigin() = path;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
        RegistryIndex::currentOrigin() = "built-in";
        if (!handle)
            inputError("{}: cannot load plugin library '{}': {} (searched {} and the system "
                       "library path)",
                       where, lib, dlerror(), fmt::join(searchDirs, ", "));
        using InfoFn = const PluginInfo* (*)();
        auto fn = reinterpret_cast<InfoFn>(dlsym(handle, "tfsphPluginInfo"));
        if (!fn)
            inputError("{}: '{}' is not a tfsph plugin: it has no tfsphPluginInfo symbol "
                       "(add TFSPH_PLUGIN(...) to one of its .cpp files)",
                       where, path);
        const PluginInfo* info = fn();
        if (minorOf(info->tfsphVersion) != minorOf(version()))
            inputError("{}: plugin '{}' was built against tfsph {}, this is tfsph {}; rebuild it",
                       where, path, info->tfsphVersion, version());
        loaded.push_back({path, *info});
    }
    return loaded;
}

} // namespace tfsph
