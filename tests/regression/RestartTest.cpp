// Checkpoint and restart: a run stopped and resumed gives the same particles, bit for bit, as the
// uninterrupted run at the same step (2D with particles removed through the domain's faces, so
// the count changes before and after the checkpoint; 3D with the Verlet scheme, whose step
// counter is state outside the particles), through the Solver interface and through the time
// loop (VTK series included); a checkpoint of another case, build or dimension, or a damaged
// one, is refused with a message that says which.

#include "core/Checkpoint.h"
#include "io/Case.h"
#include "io/CaseIdentity.h"
#include "solvers/RunControl.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <limits>

using namespace tfsph;

namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

/// Every record a solver saves: equal bytes mean bitwise-equal particles and solver state.
std::string stateOf(const Solver& s) {
    CheckpointWriter w;
    s.saveState(w);
    return w.records();
}

void advance(Solver& s, int steps) {
    for (int k = 0; k < steps; ++k) s.advance(kNoLimit);
}

/// Runs `total` steps in one go and as `split` steps, a checkpoint file and a fresh solver;
/// returns the particle counts at 0, split and total.
std::vector<std::size_t> expectSameAfterRestart(const std::string& dir, int split, int total) {
    Case c(dir);
    auto whole = makeSolver(c);
    const std::size_t n0 = whole->particleCount();
    advance(*whole, total);

    auto first = makeSolver(c);
    advance(*first, split);
    const std::size_t nSplit = first->particleCount();
    CheckpointWriter w;
    first->saveState(w);
    const std::string file = dir + "/split.ckpt";
    w.writeFile(file, identityOf(c));
    first.reset();

    auto resumed = makeSolver(c);
    auto in = CheckpointReader::fromFile(file, identityOf(c));
    resumed->loadState(in);
    in.finish();
    advance(*resumed, total - split);
    EXPECT_EQ(resumed->particleCount(), whole->particleCount());
    EXPECT_TRUE(stateOf(*resumed) == stateOf(*whole))
        << "the resumed run differs from the uninterrupted one after " << total << " steps";
    return {n0, nSplit, whole->particleCount()};
}

TEST(Restart, ResumedSolverIsBitwiseIdentical2DWhileParticlesLeave) {
    auto dir = test::fallingColumn("restart2D", "remove");
    auto n = expectSameAfterRestart(dir, 25, 60);
    EXPECT_LT(n[1], n[0]) << "particles must have left before the checkpoint";
    EXPECT_LT(n[2], n[1]) << "and after it";
}

TEST(Restart, ResumedSolverIsBitwiseIdentical3DVerlet) {
    auto dir = test::copyTutorial("damBreak3D", "restart3D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0057");
    test::setKey(dir, "system/sphSchemes", "timeIntegration", "{type: Verlet, eulerEvery: 7}");
    expectSameAfterRestart(dir, 11, 30); // not a multiple of eulerEvery: the counter matters
}

// The soil solver adopts the same machinery: its stress fields and clock continue bit for bit.
TEST(Restart, ResumedSoilSceneIsBitwiseIdentical2D) {
    expectSameAfterRestart(test::soilColumn("restartSoil2D", 2), 23, 50);
}

// The Coulomb walls' friction acts after every rate from the restored state alone.
TEST(Restart, ResumedSoilSceneOnCoulombWallsIsBitwiseIdentical2D) {
    const std::string dir = test::soilColumn("restartSoilCoulomb2D", 2);
    test::setKey(dir, "constant/boundaryConditions", "walls",
                 "{type: dynamic, wallFriction: {type: Coulomb}}");
    expectSameAfterRestart(dir, 23, 50);
}

TEST(Restart, ResumedSoilSceneIsBitwiseIdentical3DVerlet) {
    expectSameAfterRestart(test::soilColumn("restartSoil3D", 3), 11, 25);
}

// The water-soil mixture: phi_l, its reinitialisation every 40 steps (the step counter is scene
// state: 23 is not a multiple of 40) and the mixture's grain density continue bit for bit.
TEST(Restart, ResumedMixtureSceneIsBitwiseIdentical2D) {
    expectSameAfterRestart(test::submergedColumn("restartMixture2D"), 23, 60);
}

// psi of the non-local phi_s: the average that the law's rates read continues from the restored
// state (the submerged collapse at dx = 10 mm, 6.4 passes).
TEST(Restart, ResumedMixtureSceneWithTheNonlocalDilatancyIsBitwiseIdentical2D) {
    const std::string dir = test::copyTutorial("submergedCollapse2D", "restartNonlocal2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.01");
    test::setKey(dir, "constant/phaseProperties", "phases.soil.dilatancy",
                 "{type: PailhaPouliquen, K3: 4.09, phiEq: 0.58, nonlocalLength: 0.02}");
    expectSameAfterRestart(dir, 23, 60);
}

/// The number of steps after which the scene in `dir` next changes its sets before a step (an
/// inlet inserts or an overflow removes), at least `from`.
int stepsBeforeTheSetsChange(const std::string& dir, int from) {
    Case c(dir);
    auto s = makeSolver(c);
    advance(*s, from);
    for (int k = from;; ++k) {
        const std::size_t n = s->particleCount();
        advance(*s, 1);
        if (s->particleCount() != n) return k;
    }
}

// psi of phi_eq(J) reads the shear rate of the last rate evaluation. Where an inlet or an
// overflow changes the sets before a step, the return runs before the step's first rate
// evaluation, on the rate of the step before: the checkpoint must carry it. The impinging jet at
// dx = 10 mm, its soil yielding under the jet, split just before a step whose inlet inserts.
TEST(Restart, ResumedJetSceneWithTheViscousNumberIsBitwiseIdentical2D) {
    const std::string dir = test::copyTutorial("impingingJet2D", "restartViscous2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.01");
    test::setKey(dir, "constant/phaseProperties", "phases.soil.dilatancy",
                 "{type: PailhaPouliquen, K3: 4.09, phiEq: 0.58, fluidViscosity: 1.0e-3}");
    const int split = stepsBeforeTheSetsChange(dir, 300);
    expectSameAfterRestart(dir, split, split + 20);
}

// A boundary condition that removes particles before each step (an overflow), and its counters.
TEST(Restart, ResumedSceneIsBitwiseIdenticalWhileAnOverflowRemoves) {
    auto n = expectSameAfterRestart(test::drainingColumn("restartOverflow"), 35, 70);
    EXPECT_LT(n[1], n[0]) << "particles must have been removed before the checkpoint";
    EXPECT_LT(n[2], n[1]) << "and after it";
}

// Image particles remade at every list rebuild (a mirror): the images and their lists continue
// bit for bit: water, soil and the mixture.
TEST(Restart, ResumedSceneIsBitwiseIdenticalWithAMirror) {
    expectSameAfterRestart(test::symmetricColumn("restartMirrorWater", "water", true), 37, 90);
    expectSameAfterRestart(test::symmetricColumn("restartMirrorSoil", "soil", true), 37, 90);
    expectSameAfterRestart(test::symmetricColumn("restartMirrorMixture", "mixture", true), 37, 90);
}

// An inlet inserting and an overflow removing: the buffer's place, the counters and the ids.
TEST(Restart, ResumedSceneIsBitwiseIdenticalWhileAnInletInserts) {
    auto n = expectSameAfterRestart(test::jetIntoPool("restartInlet"), 45, 100);
    EXPECT_GT(n[1], n[0]) << "particles must have entered before the checkpoint";
    EXPECT_GT(n[2], n[1]) << "and after it";
}

// Particle shifting after each step (Lind's, through its neighbour pass).
TEST(Restart, ResumedSceneIsBitwiseIdenticalWithShifting) {
    expectSameAfterRestart(test::submergedJet("restartShifting", 2.0, "{type: Lind}"), 17, 40);
}

/// The time loop: maxSteps `split`, then `-restart latest` to `total`, against one run to
/// `total` in another directory: same state, same .pvd, same last .vtp files.
TEST(Restart, ResumedTimeLoopWritesTheSameSeries) {
    auto once = test::fallingColumn("restartLoopOnce", "remove");
    auto twice = test::fallingColumn("restartLoopTwice", "remove");
    for (const auto& d : {once, twice}) {
        test::setKey(d, "system/controlDict", "writeInterval", "0.0005");
        test::setKey(d, "system/controlDict", "checkpoint", "{interval: 0.001, keep: 2}");
    }
    auto runTo = [](const std::string& dir, long steps, const std::string& restart) {
        Case c(dir);
        auto p = prepareRun(c);
        p.control.maxSteps = steps;
        p.control.restart = restart;
        auto summary = run(c, *p.solver, p.control);
        return std::make_pair(stateOf(*p.solver), summary);
    };
    const auto whole = runTo(once, 70, "none");
    const auto first = runTo(twice, 33, "none");
    EXPECT_EQ(first.second.steps, 33);
    EXPECT_NE(first.second.lastCheckpoint.find("step_000000033.ckpt"), std::string::npos);
    const auto resumed = runTo(twice, 70, "latest");
    EXPECT_EQ(resumed.second.steps, 70);
    EXPECT_EQ(resumed.second.time, whole.second.time);
    EXPECT_EQ(resumed.second.writes, whole.second.writes);
    EXPECT_TRUE(resumed.first == whole.first) << "state after the resumed run differs";
    const std::string a = test::readFile(once + "/VTK/restartLoopOnce.pvd");
    const std::string b = test::readFile(twice + "/VTK/restartLoopTwice.pvd");
    EXPECT_EQ(a, b);
    const std::string last = fmt::format("/VTK/water/water_{:06d}.vtp", whole.second.writes - 1);
    EXPECT_FALSE(test::readFile(once + last).empty());
    EXPECT_TRUE(test::readFile(once + last) == test::readFile(twice + last)) << last;
    // keep: 2 -> only the two newest checkpoints remain, and no temporary file.
    std::size_t files = 0;
    for (const auto& e : test::fs::directory_iterator(twice + "/checkpoint")) {
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
        ++files;
    }
    EXPECT_EQ(files, 2u);
}

/// A checkpoint written by the 2D falling column, and its case.
struct Written {
    std::string dir, file;
};
Written writeCheckpoint(const std::string& name) {
    Written w{test::fallingColumn(name, "stop"), ""};
    Case c(w.dir);
    auto p = prepareRun(c);
    p.control.maxSteps = 3;
    p.control.checkpoint.interval = 1.0;
    w.file = run(c, *p.solver, p.control).lastCheckpoint;
    return w;
}

std::string refusal(const std::string& dir, const std::string& file) {
    try {
        Case c(dir);
        auto p = prepareRun(c);
        p.control.restart = file;
        run(c, *p.solver, p.control);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Restart, CheckpointOfAnotherCaseIsRefused) {
    auto w = writeCheckpoint("refuseCase");
    test::setKey(w.dir, "constant/phaseProperties", "phases.water.rho0", "998");
    auto m = refusal(w.dir, w.file);
    EXPECT_NE(m.find("refusing to restart"), std::string::npos) << m;
    EXPECT_NE(m.find("constant/phaseProperties differs"), std::string::npos) << m;
    EXPECT_EQ(m.find("system/controlDict differs"), std::string::npos) << m;
}

TEST(Restart, RestartableKeysMayChange) {
    auto w = writeCheckpoint("allowedChange");
    test::setKey(w.dir, "system/controlDict", "endTime", "0.5");
    test::setKey(w.dir, "system/controlDict", "diagnosis", "{escapedParticles: remove}");
    EXPECT_EQ(refusal(w.dir, w.file), "");
}

TEST(Restart, CheckpointOfAnotherDimensionIsRefused) {
    auto w = writeCheckpoint("refuseDimension");
    auto dir3 = test::copyTutorial("damBreak3D", "refuseDimension3D");
    test::setKey(dir3, "constant/geometry", "particleSpacing", "0.0114");
    auto m = refusal(dir3, w.file);
    EXPECT_NE(m.find("written by a 2D run; this case is 3D"), std::string::npos) << m;
}

TEST(Restart, CheckpointOfAnotherBuildIsRefused) {
    auto w = writeCheckpoint("refuseBuild");
    Case c(w.dir);
    auto id = identityOf(c);
    id.build = "tfsph 0.0.1, build 0123abcd";
    auto in = CheckpointReader::fromFile(w.file, identityOf(c));
    CheckpointWriter copy;
    auto s = makeSolver(c);
    s->loadState(in);
    s->saveState(copy);
    copy.writeFile(w.dir + "/other.ckpt", id);
    auto m = refusal(w.dir, w.dir + "/other.ckpt");
    EXPECT_NE(m.find("written by tfsph 0.0.1, build 0123abcd; this is tfsph"), std::string::npos)
        << m;
}

TEST(Restart, FreshRunStartsANewSeries) {
    auto w = writeCheckpoint("freshSeries");
    ASSERT_TRUE(test::fs::exists(w.file));
    Case c(w.dir);
    auto p = prepareRun(c);
    p.control.maxSteps = 2;
    run(c, *p.solver, p.control);
    EXPECT_FALSE(test::fs::exists(w.file)) << "restart: latest would resume the earlier run";
}

TEST(Restart, DamagedOrMissingCheckpointIsRefused) {
    auto w = writeCheckpoint("refuseDamaged");
    std::string bytes = test::readFile(w.file);
    std::ofstream(w.dir + "/truncated.ckpt", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    EXPECT_NE(refusal(w.dir, "truncated.ckpt").find("damaged or truncated"), std::string::npos);
    bytes[bytes.size() - 20] ^= 1;
    std::ofstream(w.dir + "/flipped.ckpt", std::ios::binary) << bytes;
    EXPECT_NE(refusal(w.dir, "flipped.ckpt").find("checksum mismatch"), std::string::npos);
    test::writeFile(w.dir, "text.ckpt", "hello");
    EXPECT_NE(refusal(w.dir, "text.ckpt").find("not a tfsph checkpoint"), std::string::npos);
    auto fresh = test::fallingColumn("refuseNone", "stop");
    EXPECT_NE(refusal(fresh, "latest").find("holds no checkpoint"), std::string::npos);
}

} // namespace
