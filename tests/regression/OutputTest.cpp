// Output and user experience: the solver writes VTK/<case>.pvd listing one named block per
// phase and wall set, each .vtp readable by VTK's reader with the documented arrays (velocity
// as a 3-vector, pressure, density, mass, id), no temporary files left behind, a log file,
// plain progress lines when the output is not a terminal and one line rewritten in place on a
// terminal.

#include "io/VtkInput.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace tfsph;

namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(Output, PvdBlocksAndArraysReadBackWithVtk) {
    auto dir = test::copyTutorial("damBreak2D", "output");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
    test::setKey(dir, "system/controlDict", "writeInterval", "0.001");
    test::setKey(dir, "system/controlDict", "endTime", "0.002");
    test::setKey(dir, "system/controlDict", "progressInterval", "1e-9");
    std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " + dir + " > " + dir +
                      "/stdout.txt 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readAll(dir + "/stdout.txt");

    auto entries = readPvd(dir + "/VTK/output.pvd");
    std::set<std::string> names;
    std::set<double> times;
    for (const auto& e : entries) {
        names.insert(e.name);
        times.insert(e.time);
    }
    EXPECT_EQ(names, (std::set<std::string>{"water", "walls"}));
    ASSERT_EQ(times.size(), 3u) << "t = 0, 0.001, 0.002";
    EXPECT_NEAR(*times.rbegin(), 0.002, 1e-12);
    for (const auto& e : entries) {
        VtpData d = readVtp(dir + "/VTK/" + e.file);
        ASSERT_GT(d.points.size(), 100u);
        for (const char* a : {"pressure", "density", "mass", "id"}) {
            ASSERT_TRUE(d.arrays.count(a)) << a << " in " << e.file;
            EXPECT_EQ(d.arrays[a].first, 1);
            EXPECT_EQ(d.arrays[a].second.size(), d.points.size());
        }
        ASSERT_TRUE(d.arrays.count("velocity"));
        EXPECT_EQ(d.arrays["velocity"].first, 3);
        if (e.name == "water") {
            EXPECT_EQ(d.points.size(), 800u);
            EXPECT_NEAR(d.arrays["density"].second[0], 1000.0, 20.0);
        }
    }
    for (const auto& f : test::fs::recursive_directory_iterator(dir + "/VTK"))
        EXPECT_EQ(f.path().filename().string().find(".tmp"), std::string::npos) << f.path();

    const std::string log = readAll(dir + "/log.tfsphSolver");
    EXPECT_NE(log.find("Scene: 2D"), std::string::npos);
    EXPECT_NE(log.find("active terms"), std::string::npos);
    EXPECT_NE(log.find("estimated dt"), std::string::npos);
    const std::string out = readAll(dir + "/stdout.txt");
    EXPECT_NE(out.find("ETA"), std::string::npos) << "plain progress lines off a terminal";
    EXPECT_EQ(out.find('\r'), std::string::npos) << "no carriage returns off a terminal";
}

// A phase is named by the case: its blocks, its output block and its schemes use that name.
TEST(Output, ThePhaseNameOfTheCaseNamesItsOutputBlock) {
    auto dir = test::copyTutorial("damBreak2D", "phaseName");
    for (const char* f : {"/constant/phaseProperties", "/system/sphSchemes"}) {
        std::string text = readAll(dir + f);
        const auto at = text.find("  water:");
        ASSERT_NE(at, std::string::npos) << f;
        std::ofstream(dir + f) << text.replace(at, 8, "  seawater:");
    }
    test::setKey(dir, "constant/geometry", "blocks[0].phase", "seawater");
    test::setKey(dir, "system/sphSchemes", "phases.seawater.artificialViscosity",
                 "{type: Monaghan, alpha: 0.2}");
    const std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " + dir +
                            " -maxSteps 2 > " + dir + "/stdout.txt 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readAll(dir + "/stdout.txt");
    std::set<std::string> names;
    for (const auto& e : readPvd(dir + "/VTK/phaseName.pvd")) names.insert(e.name);
    EXPECT_EQ(names, (std::set<std::string>{"seawater", "walls"}));
    const std::string log = readAll(dir + "/log.tfsphSolver");
    EXPECT_NE(log.find("phases: seawater (weaklyCompressible)"), std::string::npos) << log;
    EXPECT_NE(log.find("alpha 0.2"), std::string::npos) << "the phase's own schemes are read";
}

// vtkFormat: binary (the default) stores every array inline as base64, which Debian 12's
// ParaView reads (tests/paraview checks it with the real client); appended stores raw bytes
// after the XML. VTK's own reader reads both to the same values.
TEST(Output, VtkFormatBinaryIsInlineAndAppendedIsRaw) {
    std::map<std::string, VtpData> read;
    for (const std::string format : {"binary", "appended"}) {
        auto dir = test::copyTutorial("damBreak2D", "format_" + format);
        test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
        test::setKey(dir, "system/controlDict", "endTime", "0.001");
        test::setKey(dir, "system/controlDict", "writeInterval", "0.001");
        if (format == "appended") test::setKey(dir, "system/controlDict", "vtkFormat", format);
        std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " + dir + " > " +
                          dir + "/stdout.txt 2>&1";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << readAll(dir + "/stdout.txt");
        const std::string file = dir + "/VTK/water/water_000001.vtp";
        const std::string text = readAll(file);
        if (format == "binary") {
            EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
            EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
        } else {
            EXPECT_NE(text.find("<AppendedData encoding=\"raw\""), std::string::npos);
        }
        EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
        read[format] = readVtp(file);
    }
    EXPECT_EQ(read["binary"].points, read["appended"].points);
    EXPECT_EQ(read["binary"].arrays, read["appended"].arrays);
}

TEST(Output, ProgressLineIsRewrittenInPlaceOnATerminal) {
    if (std::system("command -v script > /dev/null") != 0) GTEST_SKIP() << "no script(1)";
    auto dir = test::copyTutorial("damBreak2D", "terminal");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
    std::string cmd = "script -qc '" + std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " +
                      dir + " -maxSteps 1500' " + dir + "/tty.txt > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string tty = readAll(dir + "/tty.txt");
    EXPECT_NE(tty.find("\rt = "), std::string::npos) << "progress starts with a carriage return";
    EXPECT_NE(tty.find("\x1b[K"), std::string::npos) << "and clears the rest of the line";
    const std::string log = readAll(dir + "/log.tfsphSolver");
    EXPECT_EQ(log.find("ETA"), std::string::npos) << "the in-place line is not copied to the log";
    EXPECT_NE(log.find("End: t = "), std::string::npos);
}

TEST(Output, ListModelsShowsEveryCategoryAndOrigin) {
    auto dir = test::scratchDir("listModels");
    std::string cmd =
        std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -listModels > " + dir + "/models.txt";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string text = readAll(dir + "/models.txt");
    for (const char* s : {"kernel", "WendlandC2", "CubicSpline", "eos", "Tait", "linear",
                          "densityDiffusion", "Fourtakas", "timeIntegration", "Verlet",
                          "Symplectic", "boundaryCondition", "dynamic", "built-in"})
        EXPECT_NE(text.find(s), std::string::npos) << s;
}

TEST(Output, CheckCaseReportsCountsTermsAndCost) {
    auto dir = test::copyTutorial("damBreak2D", "checkCase");
    std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphCheckCase -case " + dir + " > " +
                      dir + "/check.txt";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string text = readAll(dir + "/check.txt");
    for (const char* s : {"all dictionaries valid", "3200 particles", "active terms",
                          "water fields: density [kg/m^3] (integrated, written), pressure [Pa]",
                          "acceleration vector [m/s^2] (not checkpointed)", "estimated dt",
                          "particle-steps", "min on"})
        EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
    EXPECT_FALSE(test::fs::exists(dir + "/VTK")) << "the checker writes no output";
}

TEST(Output, CheckCaseWarnsWhereThePoreWaterSetsTheConsolidation) {
    // saturatedColumn2D: E = 10 MPa, nu = 0.3 (m_v = 1 / (K + 4G/3) = 7.43e-8 1/Pa), phi_l = 0.4;
    // at c0 = 20 m/s the water (phi_l / (rho0 c0^2) = 1e-6 1/Pa) is 13.5 times as compressible:
    // warned, with the c0 that would do (73.4 m/s); at 80 m/s the ratio is 0.84: silent.
    auto check = [](const std::string& name, const std::string& c0) {
        auto dir = test::copyTutorial("saturatedColumn2D", name);
        test::setKey(dir, "constant/phaseProperties", "phases.water.c0", c0);
        std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphCheckCase -case " + dir + " > " +
                          dir + "/check.txt";
        EXPECT_EQ(std::system(cmd.c_str()), 0);
        return readAll(dir + "/check.txt");
    };
    const std::string soft = check("checkCaseSoftWater", "20");
    for (const char* s : {"Warning: constant/phaseProperties: the pore water", "13.5 times",
                          "B = 0.07", "c0 >= 73.4 m/s"})
        EXPECT_NE(soft.find(s), std::string::npos) << s << "\n" << soft;
    const std::string stiff = check("checkCaseStiffWater", "80");
    EXPECT_EQ(stiff.find("the pore water"), std::string::npos) << stiff;
}

} // namespace
