// A corpus of broken cases (mutations of tutorials/damBreak2D): each is refused with an
// InputError naming the file, the key (and line) and what is allowed, before any output is
// written (no VTK/, no checkpoint/); the application exits 1 with the message and no signal.

#include "io/Case.h"
#include "solvers/RunControl.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cstdlib>
#include <functional>
#include <sys/wait.h>

using namespace tfsph;

namespace {

struct BrokenCase {
    std::string name;
    std::function<void(const std::string&)> breakIt;
    std::vector<std::string> expected; ///< substrings of the message
};

// Shown by GoogleTest and CTest instead of the object's bytes.
void PrintTo(const BrokenCase& c, std::ostream* os) {
    *os << c.name;
}

void set(const std::string& d, const std::string& f, const std::string& k, const std::string& v) {
    test::setKey(d, f, k, v);
}

std::vector<BrokenCase> corpus() {
    return {
        {"unknownModel",
         [](auto d) { set(d, "system/sphSchemes", "kernel.type", "Wendland"); },
         {"system/sphSchemes:", "kernel.type", "unknown kernel 'Wendland'",
          "did you mean 'WendlandC2'", "CubicSpline, WendlandC2"}},
        {"negativeDensity",
         [](auto d) { set(d, "constant/phaseProperties", "phases.water.rho0", "-1000"); },
         {"constant/phaseProperties:", "phases.water.rho0", "-1000", "> 0"}},
        {"cflOutOfRange",
         [](auto d) { set(d, "system/sphSchemes", "cfl", "1.5"); },
         {"system/sphSchemes:", "'cfl'", "(0, 1]"}},
        {"typo",
         [](auto d) { set(d, "system/controlDict", "writeIntervall", "0.1"); },
         {"system/controlDict:", "unknown key 'writeIntervall'", "did you mean 'writeInterval'"}},
        {"typosInTwoFiles",
         [](auto d) {
             set(d, "system/controlDict", "endTim", "1");
             set(d, "system/sphSchemes", "cfll", "0.2");
         },
         {"system/controlDict:", "unknown key 'endTim'", "system/sphSchemes:", "unknown key 'cfll'",
          "did you mean 'cfl'"}},
        {"wallNamedLikeAKey",
         [](auto d) { set(d, "constant/geometry", "walls[0].name", "periodic"); },
         {"constant/geometry:", "cannot be named 'periodic'"}},
        {"wrongType",
         [](auto d) { set(d, "constant/geometry", "particleSpacing", "fine"); },
         {"constant/geometry:", "particleSpacing", "expected a number", "'fine'"}},
        {"missingRequiredKey",
         [](auto d) { test::writeFile(d, "system/controlDict", "writeInterval: 0.01\n"); },
         {"system/controlDict", "'endTime'", "required"}},
        {"malformedYaml",
         [](auto d) {
             test::writeFile(d, "system/sphSchemes", "kernel: {type: WendlandC2\ncfl: 0.2\n");
         },
         {"system/sphSchemes:", "malformed YAML"}},
        {"missingFile",
         [](auto d) { test::fs::remove(d + "/constant/geometry"); },
         {"constant/geometry", "cannot open"}},
        {"emptyGeometry",
         [](auto d) { set(d, "constant/geometry", "blocks", "[]"); },
         {"constant/geometry", "blocks", "no particles of phase 'water'"}},
        {"blockOverlapsWalls",
         [](auto d) { set(d, "constant/geometry", "blocks[0].min", "[-0.004, 0]"); },
         {"constant/geometry", "overlaps wall set 'walls'"}},
        {"unknownPhase",
         [](auto d) { set(d, "constant/geometry", "blocks[0].phase", "soil"); },
         {"constant/geometry:", "blocks[0].phase", "unknown phase 'soil'", "water"}},
        {"phasesInTheOldLayout",
         [](auto d) {
             test::writeFile(d, "constant/phaseProperties",
                             "gravity: [0, -9.81]\nwater: {rho0: 1000, c0: 15}\n");
         },
         {"constant/phaseProperties:2:", "'water'", "listed by name under 'phases:'",
          "material: weaklyCompressible", "caseReference.md, constant/phaseProperties"}},
        {"phaseSchemesInTheOldLayout",
         [](auto d) { set(d, "system/sphSchemes", "densityDiffusion", "{type: Fourtakas}"); },
         {"system/sphSchemes:", "'densityDiffusion'", "phases.<name>"}},
        {"unknownMaterial",
         [](auto d) { set(d, "constant/phaseProperties", "phases.water.material", "fluid"); },
         {"constant/phaseProperties:", "phases.water.material", "unknown material 'fluid'",
          "elastoPlastic, weaklyCompressible"}},
        {"schemesOfAnUnknownPhase",
         [](auto d) {
             set(d, "system/sphSchemes", "phases", "{sand: {artificialViscosity: {type: none}}}");
         },
         {"system/sphSchemes:", "phases.sand", "no phase", "water"}},
        {"noPhase",
         [](auto d) { set(d, "constant/phaseProperties", "phases", "{}"); },
         {"constant/phaseProperties:", "'phases'", "defines no phase", "-listModels material"}},
        {"badPhaseName",
         [](auto d) {
             test::writeFile(d, "constant/phaseProperties",
                             "gravity: [0, -9.81]\nphases:\n  'my water': "
                             "{material: weaklyCompressible, rho0: 1000, c0: 15}\n");
         },
         {"constant/phaseProperties:", "'my water' is not a phase name", "letters, digits"}},
        {"phaseWithoutInteraction",
         [](auto d) {
             set(d, "constant/phaseProperties", "phases.soil",
                 "{material: elastoPlastic, rho0: 1620, phi0: 0.6, law: {type: linearElastic, "
                 "E: 1e6, nu: 0.3}}");
         },
         {"constant/phaseProperties:", "'phases'", "phase 'water' interacts with no other",
          "interactions:", "twoFluidMixture"}},
        {"interactionWithUnknownPhase",
         [](auto d) {
             set(d, "constant/phaseProperties", "phases.soil",
                 "{material: elastoPlastic, rho0: 1620, phi0: 0.6, law: {type: linearElastic, "
                 "E: 1e6, nu: 0.3}}");
             set(d, "constant/phaseProperties", "interactions",
                 "{mixture: {type: twoFluidMixture, phases: [water, sand]}}");
         },
         {"constant/phaseProperties:", "interactions.mixture.phases", "no phase is named 'sand'",
          "water, soil"}},
        {"unknownPorePressureForm",
         [](auto d) {
             set(d, "constant/phaseProperties", "phases.soil",
                 "{material: elastoPlastic, rho0: 1620, phi0: 0.6, law: {type: linearElastic, "
                 "E: 1e6, nu: 0.3}}");
             set(d, "constant/phaseProperties", "interactions",
                 "{mixture: {type: twoFluidMixture, phases: [water, soil], porePressure: p}}");
         },
         {"constant/phaseProperties:", "interactions.mixture.porePressure", "relative", "absolute",
          "exchange"}},
        {"mixtureSoilWithoutSolidFraction",
         [](auto d) {
             set(d, "constant/phaseProperties", "phases.soil",
                 "{material: elastoPlastic, rho0: 1620, law: {type: linearElastic, E: 1e6, nu: "
                 "0.3}}");
             set(d, "constant/phaseProperties", "interactions",
                 "{mixture: {type: twoFluidMixture, phases: [water, soil]}}");
         },
         {"constant/phaseProperties:", "interactions.mixture", "phase 'soil'", "phi0"}},
        {"wallForAnUnknownPhase",
         [](auto d) { set(d, "constant/boundaryConditions", "walls.phases", "[oil]"); },
         {"constant/boundaryConditions:", "walls.phases", "no phase is named 'oil'", "water"}},
        {"schemesOfAnUnknownInteraction",
         [](auto d) { set(d, "system/sphSchemes", "interactions", "{mix: {dragNumber: 1}}"); },
         {"system/sphSchemes:", "interactions.mix", "no interaction", "none"}},
        {"overflowWithoutPlanes",
         [](auto d) { set(d, "constant/boundaryConditions", "walls", "{type: overflow}"); },
         {"constant/boundaryConditions:", "walls.removeBeyond", "required"}},
        {"overflowPlaneWithZeroNormal",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: overflow, removeBeyond: [{point: [0, 0.3], normal: [0, 0]}]}");
         },
         {"constant/boundaryConditions:", "removeBeyond[0].normal", "must not be zero"}},
        {"overflowPlaneOfAnotherDimension",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: overflow, removeBeyond: [{point: [0, 0.3, 0], normal: [0, 1, 0]}]}");
         },
         {"constant/boundaryConditions:", "removeBeyond[0].normal", "2 numbers"}},
        {"mirrorGivenWallParticles",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: mirror, point: [0, 0], normal: [1, 0]}");
         },
         {"constant/boundaryConditions:", "walls.type", "makes image particles",
          "remove wall set 'walls' from constant/geometry"}},
        {"mirrorWithZeroNormal",
         [](auto d) {
             set(d, "constant/boundaryConditions", "symmetry",
                 "{type: mirror, point: [0, 0], normal: [0, 0]}");
         },
         {"constant/boundaryConditions:", "symmetry.normal", "must not be zero"}},
        {"mirrorImagesOutsideTheDomain",
         [](auto d) {
             set(d, "constant/geometry", "domain.min", "[-0.005, -0.01]");
             set(d, "constant/boundaryConditions", "symmetry",
                 "{type: mirror, point: [0, 0], normal: [1, 0]}");
         },
         {"constant/boundaryConditions:", "symmetry", "falls outside the domain",
          "extend the domain"}},
        {"mirrorThroughTheWater",
         [](auto d) {
             set(d, "constant/boundaryConditions", "symmetry",
                 "{type: mirror, point: [0.03, 0], normal: [1, 0]}");
         },
         {"constant/boundaryConditions:", "symmetry", "of phase 'water' lie beyond its plane",
          "keep the blocks on the side its normal points to"}},
        {"inletWithTwoSpeeds",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: inlet, phase: water, speed: 1, speedTable: {time: [0], speed: [1]}, "
                 "exit: {point: [0, 0], normal: [1, 0]}}");
         },
         {"constant/boundaryConditions:", "walls.speed", "`speed` [m/s] or `speedTable`",
          "not both"}},
        {"inletTableTimesFalling",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: inlet, phase: water, speedTable: {time: [0, 0.2, 0.1], speed: [0, 1, 1]}, "
                 "exit: {point: [0, 0], normal: [1, 0]}}");
         },
         {"constant/boundaryConditions:", "walls.speedTable.time", "times must rise"}},
        {"inletExitWithZeroNormal",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: inlet, phase: water, speed: 1, exit: {point: [0, 0], normal: [0, 0]}}");
         },
         {"constant/boundaryConditions:", "walls.exit.normal", "must not be zero"}},
        {"inletBufferBeyondItsExit",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: inlet, phase: water, speed: 1, exit: {point: [0.1, 0], normal: [1, 0]}}");
         },
         {"constant/boundaryConditions:", "walls.exit.point", "beyond the exit plane",
          "must lie behind it"}},
        {"inletOfAnUnknownPhase",
         [](auto d) {
             set(d, "constant/boundaryConditions", "walls",
                 "{type: inlet, phase: oil, speed: 1, exit: {point: [0.3, 0], normal: [1, 0]}}");
         },
         {"constant/boundaryConditions:", "walls.phase", "no phase is named 'oil'", "water"}},
        {"conditionWithoutWallSet",
         [](auto d) { set(d, "constant/boundaryConditions", "outlet", "{type: dynamic}"); },
         {"constant/boundaryConditions:", "'outlet' is no wall set", "wall sets: walls",
          "only a mirror stands alone"}},
        {"unknownShape",
         [](auto d) { set(d, "constant/geometry", "blocks[0].shape", "circle"); },
         {"constant/geometry:", "unknown shape 'circle'", "box, cylinder, tank"}},
        {"wallWithoutBoundaryCondition",
         [](auto d) {
             test::writeFile(d, "constant/boundaryConditions", "wall: {type: dynamic}\n");
         },
         {"constant/boundaryConditions", "'walls'", "has no boundary condition"}},
        {"missingPluginLibrary",
         [](auto d) { set(d, "system/controlDict", "libs", "[libnoSuchPlugin.so]"); },
         {"system/controlDict:", "cannot load plugin library 'libnoSuchPlugin.so'"}},
        {"pluginWithoutSymbol",
         [](auto d) { set(d, "system/controlDict", "libs", "[libyaml-cpp.so]"); },
         {"system/controlDict:", "not a tfsph plugin", "tfsphPluginInfo"}},
        {"dimensionMismatch",
         [](auto d) { set(d, "constant/phaseProperties", "gravity", "[0, 0, -9.81]"); },
         {"constant/phaseProperties:", "gravity", "2 numbers"}},
        {"blockOutsideDomain",
         [](auto d) { set(d, "constant/geometry", "domain.max", "[0.2, 0.25]"); },
         {"constant/geometry", "walls", "outside the domain"}},
        {"badDimension",
         [](auto d) { set(d, "constant/geometry", "dimension", "4"); },
         {"constant/geometry:", "dimension", "2 or 3"}},
        {"periodicTooShort",
         [](auto d) {
             set(d, "constant/boundaryConditions", "periodic", "[x]");
             set(d, "constant/geometry", "domain.max", "[0.0, 0.25]");
         },
         {"periodic axis must be at least 3 kernel supports"}},
        {"unknownEscapedParticlesChoice",
         [](auto d) { set(d, "system/controlDict", "diagnosis", "{escapedParticles: delete}"); },
         {"system/controlDict:", "diagnosis.escapedParticles", "'delete'", "stop, remove"}},
        {"unknownVtkFormat",
         [](auto d) { set(d, "system/controlDict", "vtkFormat", "ascii"); },
         {"system/controlDict:", "vtkFormat", "'ascii'", "binary, appended"}},
        {"checkpointKeepOutOfRange",
         [](auto d) { set(d, "system/controlDict", "checkpoint", "{interval: 0.1, keep: 0}"); },
         {"system/controlDict:", "checkpoint.keep", ">= 1"}},
        {"restartWithoutCheckpoint",
         [](auto d) { set(d, "system/controlDict", "restart", "latest"); },
         {"restart: latest", "holds no checkpoint", "checkpoint.interval"}},
        {"restartFromMissingFile",
         [](auto d) { set(d, "system/controlDict", "restart", "checkpoint/nothing.ckpt"); },
         {"checkpoint/nothing.ckpt", "cannot open the checkpoint"}},
    };
}

class BadInput : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BadInput, IsRefusedWithFileKeyAndWhatIsAllowed) {
    const auto& bc = GetParam();
    auto dir = test::copyTutorial("damBreak2D", "bad_" + bc.name);
    bc.breakIt(dir);
    std::string message;
    try {
        Case c(dir);
        auto p = prepareRun(c);
        p.control.maxSteps = 1; // an accepted case runs one step and writes
        run(c, *p.solver, p.control);
    } catch (const InputError& e) {
        message = e.what();
    }
    ASSERT_FALSE(message.empty()) << bc.name << " was accepted";
    for (const auto& s : bc.expected)
        EXPECT_NE(message.find(s), std::string::npos) << "missing '" << s << "' in:\n" << message;
    EXPECT_FALSE(test::fs::exists(dir + "/VTK")) << "no output may be written for a refused case";
}

TEST_P(BadInput, ApplicationExitsOneWithoutSignalOrOutput) {
    const auto& bc = GetParam();
    auto dir = test::copyTutorial("damBreak2D", "badApp_" + bc.name);
    bc.breakIt(dir);
    std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " + dir +
                      " -maxSteps 1 > " + dir + "/out.txt 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string out = test::readFile(dir + "/out.txt");
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal:\n" << out;
    EXPECT_EQ(WEXITSTATUS(status), 1) << out;
    EXPECT_NE(out.find("input error"), std::string::npos) << out;
    EXPECT_NE(out.find(bc.expected.front()), std::string::npos) << out;
    for (const char* partial : {"/VTK", "/checkpoint"})
        EXPECT_FALSE(test::fs::exists(dir + partial)) << partial << " written for a refused case";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputApplication, ExitsOneWithMessageAndNoSignal) {
    auto dir = test::copyTutorial("damBreak2D", "bad_app");
    test::setKey(dir, "constant/phaseProperties", "phases.water.rho0", "-1");
    std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " + dir + " > " + dir +
                      "/out.txt 2>&1";
    int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal";
    EXPECT_EQ(WEXITSTATUS(status), 1);
    std::ifstream in(dir + "/out.txt");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("constant/phaseProperties:"), std::string::npos) << text;
    EXPECT_FALSE(test::fs::exists(dir + "/VTK"));
}

} // namespace

namespace {

TEST(BadInputApplication, MissingDefaultsAreNamedNotSilentlyRequired) {
    auto dir = test::copyTutorial("damBreak2D", "bad_etc");
    std::string cmd = "TFSPH_ETC=" + dir + "/noEtc " + std::string(TFSPH_TEST_BIN_DIR) +
                      "/tfsphCheckCase -case " + dir + " > " + dir + "/out.txt 2>&1";
    int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    std::ifstream in(dir + "/out.txt");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("defaults of 'controlDict' are missing"), std::string::npos) << text;
    EXPECT_NE(text.find("TFSPH_ETC"), std::string::npos) << text;
}

} // namespace
