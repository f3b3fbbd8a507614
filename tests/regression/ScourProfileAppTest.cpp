// tfsphScourProfile end to end: a dry soil column collapsing in a tank (test::soilColumn) run by
// tfsphSolver, its VTK output read back. Reference: what a collapse does to a surface: the
// column's top comes down (scour where it stood), its foot runs out (a "dune" where the floor
// was bare). Metric: postProcessing/scour.csv has a row per write time, zero at the first, a
// positive depth inside the column and a positive crest beyond it at the last; a profile file per
// time. The erosion budget: the columns are there, zero at the first time, and at every time the
// budget closes within kBudgetTolerance of the column's volume with no particle lost; the collapse
// moves soil out of the column's region (eroded > 0) onto the floor (deposited > 0). The measures
// themselves are tested on cut beds in tests/unit/ScourProfileTest.cpp.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "io/ScourProfile.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace tfsph;

namespace {

std::vector<std::vector<double>> readCsv(const std::string& path, std::string& header) {
    std::ifstream in(path);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

} // namespace

TEST(ScourProfileApp, ACollapsingColumnScoursItsTopAndRunsOut) {
    namespace fs = std::filesystem;
    const std::string dir = test::soilColumn("scourProfileApp", 2);
    test::setKey(dir, "system/controlDict", "endTime", "0.15");
    test::setKey(dir, "system/controlDict", "writeInterval", "0.05");
    const std::string bin = TFSPH_TEST_BIN_DIR;
    ASSERT_EQ(
        std::system((bin + "/tfsphSolver -case " + dir + " > " + dir + "/solver.log 2>&1").c_str()),
        0);
    ASSERT_EQ(std::system((bin + "/tfsphScourProfile -case " + dir +
                           " --axis 0.05 --from 0 --to 0.3 > " + dir + "/scour.log 2>&1")
                              .c_str()),
              0);
    std::string header;
    const auto rows = readCsv(dir + "/postProcessing/scour.csv", header);
    EXPECT_EQ(header, "t,axisDepth,maxDepth,maxDepthAt,width,crestHeight,crestAt,"
                      "axisErosionDepth,maxErosionDepth,dropArea,riseArea,eroded,deposited,"
                      "settlement,suspended,lost,residual,residualFraction");
    ASSERT_EQ(rows.size(), 4u); // t = 0, 0.05, 0.1, 0.15
    for (int k : {1, 2, 4, 5}) EXPECT_EQ(rows.front()[k], 0.0) << "no scour at the start";
    const auto& last = rows.back();
    EXPECT_NEAR(last[0], 0.15, 1e-6);
    EXPECT_GT(last[2], 0.005) << "the column's top must have come down";
    EXPECT_LE(last[3], 0.1 + 0.008) << "where the column stood";
    EXPECT_GT(last[5], 0.0) << "its foot runs out over the bare floor";
    EXPECT_GT(last[6], last[3]) << "beyond the scour";
    for (const char* t : {"0", "0.05", "0.1", "0.15"})
        EXPECT_TRUE(fs::exists(dir + "/postProcessing/scourProfile_" + std::string(t) + ".csv"))
            << t;
    for (std::size_t k = 7; k < 18; ++k) EXPECT_EQ(rows.front()[k], 0.0) << "column " << k;
    for (const auto& row : rows) {
        EXPECT_EQ(row[15], 0.0) << "no soil lost at t = " << row[0];
        EXPECT_LT(std::abs(row[17]), kBudgetTolerance) << "the budget closes at t = " << row[0];
    }
    EXPECT_GT(last[11], 0.0) << "soil left the column's region";
    EXPECT_GT(last[12], 0.0) << "onto the floor";
    std::string profileHeader;
    readCsv(dir + "/postProcessing/scourProfile_0.15.csv", profileHeader);
    EXPECT_EQ(profileHeader, "x,surface,depth,settlement,erosionDepth");
}
