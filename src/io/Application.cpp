#include "io/Application.h"

#include "core/Dictionary.h"
#include "core/Error.h"
#include "core/Log.h"
#include "core/Plugin.h"
#include "core/Registry.h"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace tfsph {

void listModels(const std::string& category) {
    auto all = RegistryIndex::instance().all();
    if (!category.empty() && !all.count(category)) {
        std::vector<std::string> names;
        for (const auto& kv : all) names.push_back(kv.first);
        inputError("-listModels: unknown category '{}'; categories: {}", category,
                   fmt::join(names, ", "));
    }
    for (const auto& [cat, entries] : all) {
        if (!category.empty() && cat != category) continue;
        fmt::print("{}\n", cat);
        for (const auto& e : entries)
            fmt::print("    {:<20} {:<60} [{}]\n", e.name, e.description, e.origin);
    }
}

namespace {
/// -listModels also shows the models of the plugins a case's controlDict loads.
void loadCasePlugins(const std::string& caseDir) {
    namespace fs = std::filesystem;
    fs::path controlDict = fs::path(caseDir) / "system/controlDict";
    if (!fs::exists(controlDict)) return;
    auto dict = Dictionary::fromFile(controlDict.string(), "system/controlDict");
    loadPlugins(dict.getOr<std::vector<std::string>>("libs", {}),
                {caseDir, (fs::path(caseDir) / "lib").string()}, dict.where("libs"));
}
} // namespace

int runApplication(int argc, char** argv, const std::string& name, const std::string& help,
                   const std::function<void(CLI::App&)>& addOptions,
                   const std::function<void(const AppOptions&)>& body) {
    std::vector<std::string> args;
    for (int i = argc - 1; i > 0; --i) {
        std::string a = argv[i];
        if (a.size() > 2 && a[0] == '-' && a[1] != '-') a = "-" + a; // -case -> --case
        args.push_back(a);
    }
    CLI::App app{help, name};
    AppOptions opt;
    app.add_option("--case", opt.caseDir, "case directory")->capture_default_str();
    auto* lm = app.add_option("--listModels", opt.listCategory,
                              "list the registered models (of one category) and exit")
                   ->expected(0, 1);
    app.add_flag("--quiet", opt.quiet, "no output on the terminal (the log file is still written)");
    if (addOptions) addOptions(app);
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    opt.listModels = lm->count() > 0;
    Log::instance().setQuiet(opt.quiet);
    try {
        if (opt.listModels) {
            loadCasePlugins(opt.caseDir);
            listModels(opt.listCategory);
            return 0;
        }
        body(opt);
        return 0;
    } catch (const InputError& e) {
        Log::instance().endProgress();
        fmt::print(stderr, "{}: input error:\n{}\n", name, e.what());
        return 1;
    } catch (const Interrupted& e) {
        Log::instance().endProgress();
        Log::instance().writeFileOnly(fmt::format("{}: {}", name, e.what()));
        fmt::print(stderr, "{}: {}\n", name, e.what());
        return 128 + e.signal();
    } catch (const RunError& e) {
        Log::instance().endProgress();
        Log::instance().writeFileOnly(fmt::format("{}: run error: {}", name, e.what()));
        fmt::print(stderr, "{}: run error: {}\n", name, e.what());
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "{}: unexpected error: {}\n", name, e.what());
        return 3;
    }
}

} // namespace tfsph
