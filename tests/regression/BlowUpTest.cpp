// Blow-up diagnosis: each failure is triggered on purpose and must stop the run with the step,
// the time, the particle (id, phase or wall set, position) and the field named, with the last
// good state written as VTK; the application exits 2 without a signal. Escaped particles are
// removed instead where the case asks for it.

#include "io/Case.h"
#include "io/VtkInput.h"
#include "solvers/RunControl.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <cstdlib>
#include <sys/wait.h>

using namespace tfsph;

namespace {

std::string coarseDamBreak(const std::string& name) {
    auto dir = test::copyTutorial("damBreak2D", name);
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
    return dir;
}

/// Runs the case in-process up to `maxSteps`; returns the RunError's message ("" if none).
std::string runError(const std::string& dir, long maxSteps,
                     const std::function<void(Solver&)>& tamper = {}) {
    Case c(dir);
    auto p = prepareRun(c);
    p.control.maxSteps = maxSteps;
    if (tamper) tamper(*p.solver);
    try {
        run(c, *p.solver, p.control);
    } catch (const RunError& e) {
        return e.what();
    }
    return "";
}

void expectAll(const std::string& text, const std::vector<std::string>& parts) {
    ASSERT_FALSE(text.empty()) << "the run did not stop";
    for (const auto& p : parts)
        EXPECT_NE(text.find(p), std::string::npos) << "missing '" << p << "' in:\n" << text;
}

TEST(BlowUp, NonFiniteValueInAnyFieldNamesStepParticleAndField) {
    auto dir = coarseDamBreak("blowUpNaN");
    Index id = -1;
    auto m = runError(dir, 20, [&](Solver& s) {
        auto& fluid = dynamic_cast<Scene<2>&>(s).phase();
        // A field no check of the old kind looked at: every field counts.
        fluid.addScalar("probe")[7] = std::nan("");
        id = fluid.id()[7];
    });
    expectAll(m, {"step 1 (from t = 0 s)", fmt::format("particle id {} of phase 'water' at (", id),
                  "field 'probe' is not finite (nan)", "reduce cfl",
                  "the last good state (step 0, t = 0 s) is written to"});
}

TEST(BlowUp, DensityCollapseNamesTheParticle) {
    auto dir = coarseDamBreak("blowUpDensity");
    test::setKey(dir, "system/controlDict", "diagnosis", "{minDensityRatio: 0.9999}");
    auto m = runError(dir, 400);
    expectAll(m, {"step ", "particle id", "of phase 'water' at (", "field 'density' collapsed to",
                  "below 999.9 kg/m^3", "diagnosis.minDensityRatio", "the last good state (step"});
}

TEST(BlowUp, TimeStepCollapseNamesTheLimitingParticles) {
    auto dir = coarseDamBreak("blowUpDt");
    // The hydrostatic start compresses the bottom, so the stable step is below the estimate.
    test::setKey(dir, "system/controlDict", "diagnosis", "{minTimeStepRatio: 0.99}");
    auto m = runError(dir, 10);
    expectAll(m, {"step 1 (from t = 0 s)", "the time step collapsed to",
                  "diagnosis.minTimeStepRatio (0.99)", "has the largest |acceleration|",
                  "has the largest |soundSpeed|", "of phase 'water' at ("});
}

std::string runApp(const std::string& dir, const std::string& args, int& status) {
    std::string cmd = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver -case " + dir + " " + args +
                      " > " + dir + "/out.txt 2>&1";
    status = std::system(cmd.c_str());
    return test::readFile(dir + "/out.txt");
}

TEST(BlowUp, EscapedParticleStopsTheApplicationWithTheLastGoodStateWritten) {
    auto dir = test::fallingColumn("blowUpEscape", "stop");
    int status = 0;
    auto out = runApp(dir, "-maxSteps 60", status);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal";
    EXPECT_EQ(WEXITSTATUS(status), 2) << out;
    expectAll(out, {"run error: step ", "particle id", "of phase 'water' at (", "left the domain",
                    "with velocity (", "escapedParticles: remove", "the last good state (step"});
    EXPECT_NE(test::readFile(dir + "/log.tfsphSolver").find("left the domain"), std::string::npos);
    // The .pvd ends with the last good state: a complete, readable, finite file.
    auto entries = readPvd(dir + "/VTK/blowUpEscape.pvd");
    ASSERT_GE(entries.size(), 2u);
    auto last = readVtp(dir + "/VTK/" + entries.back().file);
    EXPECT_EQ(last.points.size(), 200u);
    for (double v : last.arrays.at("density").second) EXPECT_TRUE(std::isfinite(v));
}

TEST(BlowUp, EscapedParticlesAreRemovedWhereTheCaseAsksForIt) {
    auto dir = test::fallingColumn("blowUpRemove", "remove");
    int status = 0;
    auto out = runApp(dir, "-maxSteps 60", status);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << out;
    EXPECT_NE(test::readFile(dir + "/log.tfsphSolver").find("that left the domain"),
              std::string::npos);
    auto entries = readPvd(dir + "/VTK/blowUpRemove.pvd");
    EXPECT_LT(readVtp(dir + "/VTK/" + entries.back().file).points.size(), 200u);
}

} // namespace
