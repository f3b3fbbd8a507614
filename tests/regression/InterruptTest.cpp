// Stopping a run: SIGINT/SIGTERM finish the step, write a checkpoint and the current VTK and
// exit 128 + signal with the command that resumes; the resumed run ends with the same files as
// an uninterrupted one. SIGKILL loses at most one checkpoint interval and leaves no file that a
// restart or a VTK reader trips on.

#include "core/Checkpoint.h"
#include "io/Case.h"
#include "io/CaseIdentity.h"
#include "io/VtkInput.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <regex>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace tfsph;

namespace {

namespace fs = std::filesystem;

const std::string kSolver = std::string(TFSPH_TEST_BIN_DIR) + "/tfsphSolver";

/// Starts tfsphSolver on `dir` with `args`, output to dir/out.txt; returns its pid.
pid_t launch(const std::string& dir, std::vector<std::string> args) {
    args.insert(args.begin(), {kSolver, "-case", dir, "-quiet"});
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string out = dir + "/out.txt";
        std::freopen(out.c_str(), "w", stdout);
        std::freopen(out.c_str(), "a", stderr);
        setenv("OMP_NUM_THREADS", "1", 1);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

int waitFor(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

/// Waits (at most 60 s) until `ready` holds, polling.
template <class F> bool eventually(F ready) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < end) {
        if (ready()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

std::string caseFor(const std::string& name) {
    auto dir = test::copyTutorial("damBreak2D", name);
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
    test::setKey(dir, "system/controlDict", "writeInterval", "0.002");
    return dir;
}

/// The last .vtp of each block listed in the case's .pvd, as bytes.
std::map<std::string, std::string> lastFiles(const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : readPvd(dir + "/VTK/" + fs::path(dir).filename().string() + ".pvd"))
        out[e.name] = test::readFile(dir + "/VTK/" + e.file);
    return out;
}

/// Runs `name` uninterrupted to step `steps` and compares its last files with `dir`'s.
void expectSameAsUninterrupted(const std::string& dir, const std::string& name, long steps) {
    auto ref = caseFor(name);
    ASSERT_EQ(waitFor(launch(ref, {"-maxSteps", std::to_string(steps)})), 0)
        << test::readFile(ref + "/out.txt");
    auto a = lastFiles(ref), b = lastFiles(dir);
    ASSERT_EQ(a.size(), 2u);
    for (const auto& [block, bytes] : a)
        EXPECT_TRUE(bytes == b[block]) << "block " << block << " differs at step " << steps;
}

long stepOf(const std::string& checkpoint) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(checkpoint, m, std::regex(R"(step_(\d+)\.ckpt)"))) << checkpoint;
    return m.empty() ? 0 : std::stol(m[1].str());
}

TEST(Interrupt, SigtermWritesCheckpointAndResumesBitwise) {
    auto dir = caseFor("interruptTerm");
    const pid_t pid = launch(dir, {});
    // Stop it once it is stepping (its first write exists), not while it reads the case.
    ASSERT_TRUE(eventually([&] { return fs::exists(dir + "/VTK/water/water_000001.vtp"); }));
    kill(pid, SIGTERM);
    const int status = waitFor(pid);
    const std::string out = test::readFile(dir + "/out.txt");
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping:\n" << out;
    EXPECT_EQ(WEXITSTATUS(status), 143) << out;
    EXPECT_NE(out.find("stopped by signal 15 (SIGTERM) after step"), std::string::npos) << out;
    EXPECT_NE(out.find("Resume with: tfsphSolver -case " + dir + " -restart latest"),
              std::string::npos)
        << out;
    const long stopped = stepOf(out);
    ASSERT_GT(stopped, 0);
    EXPECT_TRUE(fs::exists(CheckpointDirectory(dir).pathFor(stopped)));

    const long end = stopped + 40;
    ASSERT_EQ(waitFor(launch(dir, {"-restart", "latest", "-maxSteps", std::to_string(end)})), 0)
        << test::readFile(dir + "/out.txt");
    EXPECT_NE(test::readFile(dir + "/log.tfsphSolver").find("stopped by signal 15"),
              std::string::npos)
        << "the resumed run appends to the log";
    expectSameAsUninterrupted(dir, "interruptTermRef", end);
}

TEST(Interrupt, SigintExits130WithCheckpoint) {
    auto dir = caseFor("interruptInt");
    const pid_t pid = launch(dir, {});
    ASSERT_TRUE(eventually([&] { return fs::exists(dir + "/VTK/water/water_000001.vtp"); }));
    kill(pid, SIGINT);
    const int status = waitFor(pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_NO_THROW(CheckpointDirectory(dir).latest());
}

TEST(Interrupt, SigkillLosesAtMostOneIntervalAndLeavesNoTrap) {
    auto dir = caseFor("interruptKill");
    test::setKey(dir, "system/controlDict", "checkpoint", "{wallInterval: 0.05}");
    const pid_t pid = launch(dir, {});
    CheckpointDirectory checkpoints(dir);
    auto count = [&] {
        std::size_t n = 0;
        if (fs::is_directory(checkpoints.dir()))
            for (const auto& e : fs::directory_iterator(checkpoints.dir()))
                n += e.path().extension() == ".ckpt";
        return n;
    };
    ASSERT_TRUE(eventually([&] { return count() >= 2; }));
    kill(pid, SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(waitFor(pid)));

    // Whatever the moment of the kill: every checkpoint under its final name is complete and
    // every file the .pvd lists reads back.
    Case c(dir);
    for (const auto& e : fs::directory_iterator(checkpoints.dir())) {
        if (e.path().filename().string()[0] == '.') continue; // an unfinished temporary file
        EXPECT_NO_THROW(CheckpointReader::fromFile(e.path().string(), identityOf(c))) << e.path();
    }
    for (const auto& e : readPvd(dir + "/VTK/interruptKill.pvd"))
        EXPECT_NO_THROW(readVtp(dir + "/VTK/" + e.file)) << e.file;

    const long end = stepOf(checkpoints.latest()) + 30;
    ASSERT_EQ(waitFor(launch(dir, {"-restart", "latest", "-maxSteps", std::to_string(end)})), 0)
        << test::readFile(dir + "/out.txt");
    for (const auto& e : fs::directory_iterator(checkpoints.dir()))
        EXPECT_NE(e.path().filename().string()[0], '.') << "stale temporary file " << e.path();
    expectSameAsUninterrupted(dir, "interruptKillRef", end);
}

} // namespace
