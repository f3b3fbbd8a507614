#include "io/Case.h"

#include "core/Defaults.h"
#include "core/Log.h"

#include <filesystem>

namespace tfsph {

namespace fs = std::filesystem;

namespace {
std::string caseName(const std::string& dir) {
    fs::path p = fs::weakly_canonical(fs::absolute(dir));
    std::string name = p.filename().string();
    return name.empty() ? p.parent_path().filename().string() : name;
}
std::string existingDirectory(const std::string& dir) {
    if (!fs::is_directory(dir)) inputError("{}: the case directory does not exist", dir);
    return dir;
}
} // namespace

Dictionary Case::load(const std::string& rel, const std::string& defaultsName) const {
    return Dictionary::fromFile(path(rel), rel, Defaults::dictionary(defaultsName));
}

std::string Case::path(const std::string& rel) const {
    return (fs::path(dir_) / rel).string();
}

Case::Case(const std::string& dir)
    : dir_(existingDirectory(dir)), name_(caseName(dir)),
      controlDict_(load("system/controlDict", "controlDict")),
      sphSchemes_(load("system/sphSchemes", "sphSchemes")),
      phaseProperties_(load("constant/phaseProperties", "phaseProperties")),
      geometry_(load("constant/geometry", "geometry")),
      boundaryConditions_(load("constant/boundaryConditions", "boundaryConditions")) {
    auto libs = controlDict_.get<std::vector<std::string>>("libs");
    plugins_ =
        loadPlugins(libs, {dir_, (fs::path(dir_) / "lib").string()}, controlDict_.where("libs"));
    for (const auto& p : plugins_)
        info("Loaded plugin {} {} ({}) by {}: {}", p.info.name, p.info.version, p.path,
             p.info.author, p.info.description);
    vtkFormat_ = vtkFormatFromName(
        controlDict_.get<std::string>("vtkFormat", allowed::oneOf(vtkFormatNames())));
    dimension_ =
        geometry_.get<int>("dimension", {[](const int& d) { return d == 2 || d == 3; }, "2 or 3"});
}

void Case::checkAllKeysUsed() const {
    std::vector<std::string> problems; // every file's unknown keys at once, not one file per run
    for (const Dictionary* d :
         {&controlDict_, &sphSchemes_, &phaseProperties_, &geometry_, &boundaryConditions_}) {
        try {
            d->checkAllKeysUsed();
        } catch (const InputError& e) {
            problems.push_back(e.what());
        }
    }
    if (!problems.empty()) inputError("{}", fmt::join(problems, "\n"));
}

} // namespace tfsph
