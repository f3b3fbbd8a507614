#pragma once
// What every tfsph application shares: OpenFOAM-style options (-case DIR, -listModels),
// the log file, and turning errors into a clear message and a non-zero exit status.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace tfsph {

struct AppOptions {
    std::string caseDir = ".";
    bool listModels = false;
    std::string listCategory;
    bool quiet = false;
};

/// Parses the command line (single-dash long options are accepted), handles -listModels,
/// and runs `body`; InputError exits 1, RunError 2, anything else 3, and a run stopped by a
/// signal after writing its checkpoint (Interrupted) 128 + the signal (130 SIGINT, 143 SIGTERM).
int runApplication(int argc, char** argv, const std::string& name, const std::string& help,
                   const std::function<void(CLI::App&)>& addOptions,
                   const std::function<void(const AppOptions&)>& body);

/// Prints every registered model (name, category, origin) of `category` (empty: all).
void listModels(const std::string& category);

} // namespace tfsph
