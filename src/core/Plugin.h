#pragma once
// Plugins: shared libraries named in `libs` of system/controlDict, loaded with dlopen.
// A plugin's models register themselves (TFSPH_REGISTER) when the library loads; the
// library also exports one C entry point describing itself (LAMMPS-style):
//     TFSPH_PLUGIN("myEOS", "1.0", "A. Author", "A stiffened-gas equation of state");

#include "core/Version.h"

#include <string>
#include <vector>

namespace tfsph {

struct PluginInfo {
    const char* name;
    const char* version;
    const char* author;
    const char* description;
    const char* tfsphVersion; ///< the tfsph version the plugin was built against
};

/// The tfsph version of this library (a plugin built against another minor version is refused).
const char* version();

struct LoadedPlugin {
    std::string path;
    PluginInfo info;
};

/// Loads each library; `searchDirs` are tried for relative names before the system paths.
/// `where` names the dictionary entry for error messages.
std::vector<LoadedPlugin> loadPlugins(const std::vector<std::string>& libs,
                                      const std::vector<std::string>& searchDirs,
                                      const std::string& where);

} // namespace tfsph

#define TFSPH_PLUGIN(name, version, author, description)                                           \
    extern "C" const ::tfsph::PluginInfo* tfsphPluginInfo() {                                      \
        static const ::tfsph::PluginInfo info{name, version, author, description,                  \
                                              TFSPH_BUILT_AGAINST_VERSION};                        \
        return &info;                                                                              \
    }
