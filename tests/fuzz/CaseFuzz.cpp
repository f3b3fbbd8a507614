// libFuzzer target for the case reader: the first byte picks one dictionary of a coarse
// damBreak2D case, the rest replaces it; reading the case and preparing the run (every key,
// model selection, particle generation, overlap checks) must either work or raise an InputError.
// Any other exception, a crash or a sanitizer report is a bug.

#include "core/Error.h"
#include "io/Case.h"
#include "solvers/RunControl.h"

#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

using namespace tfsph;
namespace fs = std::filesystem;

namespace {

const char* const kFiles[] = {"system/controlDict", "system/sphSchemes", "constant/phaseProperties",
                              "constant/geometry", "constant/boundaryConditions"};

/// A private case directory, made once per process (resetCase fills it).
const std::string& caseDir() {
    static const std::string dir = [] {
        fs::path d = fs::temp_directory_path() / ("tfsphFuzzCase" + std::to_string(getpid()));
        fs::remove_all(d);
        for (const char* sub : {"system", "constant"}) fs::create_directories(d / sub);
        return d.string();
    }();
    return dir;
}

double largestNumber(const YAML::Node& n) {
    double m = 0;
    if (n.IsScalar()) {
        try {
            m = std::abs(n.as<double>());
        } catch (const YAML::Exception&) {
        }
    } else if (n.IsSequence()) {
        for (const auto& child : n) m = std::max(m, largestNumber(child));
    } else if (n.IsMap()) {
        for (const auto& kv : n) m = std::max(m, largestNumber(kv.second));
    }
    return m;
}

/// The readers have no particle budget (a user who asks for 1e12 particles gets an allocation
/// failure, reported as such): the fuzzer skips geometries beyond 2e5 lattice points, which
/// would only measure memory, not find reading bugs.
bool affordable(const std::string& geometryPath) {
    try {
        YAML::Node g = YAML::LoadFile(geometryPath);
        const double dx = g["particleSpacing"].as<double>();
        const int dim = g["dimension"].as<int>() == 2 ? 2 : 3;
        double extent = 0;
        for (const char* k : {"domain", "blocks", "walls"})
            extent = std::max(extent, 2.0 * largestNumber(g[k]));
        return dx > 0 && std::pow(extent / dx, dim) < 2e5;
    } catch (const YAML::Exception&) {
        return true; // not readable as numbers: the reader refuses it before generating
    }
}

/// The coarse tutorial (dx = 0.0057 m, a few hundred particles) as the base of every input.
void resetCase() {
    const fs::path src = fs::path(TFSPH_FUZZ_SOURCE_DIR) / "tutorials/damBreak2D";
    for (const char* f : kFiles)
        fs::copy_file(src / f, fs::path(caseDir()) / f, fs::copy_options::overwrite_existing);
    std::ofstream(fs::path(caseDir()) / "constant/geometry")
        << "dimension: 2\nparticleSpacing: 0.0057\n"
           "domain: {min: [-0.03, -0.03], max: [0.32, 0.25]}\n"
           "blocks:\n  - {name: column, phase: water, shape: box, min: [0, 0], max: [0.05715, "
           "0.1143]}\n"
           "walls:\n  - {name: walls, shape: tank, min: [0, 0], max: [0.28575, 0.17145], open: "
           "[yMax]}\n";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const char* file = kFiles[data[0] % 5];
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    // Plugin loading (dlopen of any named library) is not the readers' code; tested elsewhere.
    if (text.find("libs") != std::string::npos) return 0;
    resetCase();
    std::ofstream(fs::path(caseDir()) / file, std::ios::binary) << text;
    if (!affordable(caseDir() + "/constant/geometry")) return 0;
    try {
        Case c(caseDir());
        auto prepared = prepareRun(c);
        sceneReport(c, *prepared.solver, prepared.control);
    } catch (const InputError&) {
    }
    return 0;
}
