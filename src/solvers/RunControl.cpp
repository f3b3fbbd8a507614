#include "solvers/RunControl.h"

#include "core/Checkpoint.h"
#include "core/Log.h"
#include "core/StopSignal.h"
#include "io/CaseIdentity.h"
#include "io/VtkOutput.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>

#include <omp.h>

namespace tfsph {

RunControl::RunControl(const Dictionary& d)
    : endTime(d.get<double>("endTime", allowed::positive())),
      writeInterval(d.get<double>("writeInterval", allowed::positive())),
      maxSteps(d.get<int>("maxSteps", allowed::atLeast(0))),
      progressInterval(d.get<double>("progressInterval", allowed::positive())),
      restart(d.get<std::string>("restart")) {
    d.get<std::string>("application", allowed::oneOf({"tfsphSolver"}));
    Dictionary cp = d.sub("checkpoint");
    const Allowed<double> nonNegative{[](const double& v) { return v >= 0; }, ">= 0"};
    checkpoint = {cp.get<double>("interval", nonNegative),
                  cp.get<double>("wallInterval", nonNegative),
                  cp.get<int>("keep", allowed::atLeast(1))};
    Dictionary diag = d.sub("diagnosis");
    minTimeStepRatio = diag.get<double>("minTimeStepRatio", allowed::range(0.0, 1.0, false, true));
    lastGoodEvery = diag.get<int>("lastGoodStateEvery", allowed::atLeast(0));
}

PreparedRun prepareRun(const Case& c) {
    auto solver = makeSolver(c);
    RunControl control(c.controlDict());
    c.checkAllKeysUsed();
    return {std::move(solver), control};
}

namespace {
std::string clock(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
    auto s = static_cast<long>(seconds + 0.5);
    return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

/// Pair-loop passes per particle and second on one thread, and the share of a further thread
/// that the run gains, from the dam-break benchmark (benchmarks/damBreak2D.py,
/// docs/benchmarks.md: about 1e6 symplectic particle-steps/s on 1 thread, 1.7x on 2).
constexpr double kParticlePassesPerSecond = 2.0e6;
constexpr double kParallelEfficiency = 0.7;
} // namespace

std::vector<std::string> sceneReport(const Case& c, const Solver& solver,
                                     const RunControl& control) {
    std::vector<std::string> out = solver.describe();
    for (const auto& b : solver.blocks())
        out.push_back(
            fmt::format("  block {:<12} {:<22} {:>10} particles", b.name, b.kind, b.particles));
    const double dt = solver.estimatedTimeStep();
    const double steps = std::ceil(control.endTime / dt);
    const double pairSteps = steps * static_cast<double>(solver.particleCount());
    const int threads = omp_get_max_threads();
    const double rate = kParticlePassesPerSecond * (1.0 + kParallelEfficiency * (threads - 1)) /
                        solver.rateEvaluationsPerStep();
    out.push_back(fmt::format(
        "  total {} particles; estimated dt {:.4g} s, about {:.0f} steps to endTime {} s",
        solver.particleCount(), dt, steps, control.endTime));
    out.push_back(
        fmt::format("  cost to endTime: {:.3g} particle-steps, about {:.1f} min on {} thread(s)",
                    pairSteps, pairSteps / rate / 60.0, threads));
    out.push_back(fmt::format("  output: {}/VTK/{}.pvd every {} s", c.dir(), c.name(),
                              control.writeInterval));
    return out;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

/// One run of the time loop, fresh or resumed: the loop's own state beside the solver's.
class TimeLoop {
public:
    TimeLoop(const Case& c, Solver& solver, const RunControl& control)
        : c_(c), solver_(solver), control_(control),
          pvd_((std::filesystem::path(c.dir()) / "VTK").string(), c.name()), checkpoints_(c.dir()),
          identity_(identityOf(c)), dtEstimate_(solver.estimatedTimeStep()),
          eps_(1e-9 * control.writeInterval) {}

    RunSummary run();

private:
    void start();
    void resume(const std::string& path);
    void step();
    void afterStep(double dt, double dtMax);
    bool checkpointDue(Clock::time_point now) const;
    void writeCheckpoint();
    void write() {
        solver_.write(pvd_, s_.time, s_.writes++);
        lastWrite_ = s_.time;
    }
    void progress(double dt);
    /// Stops the run: `what` went wrong in step `step`, which started at `from` [s].
    [[noreturn]] void blowUp(const std::string& what, long step, double from);
    [[noreturn]] void interrupt(int sig);

    const Case& c_;
    Solver& solver_;
    const RunControl& control_;
    PvdCollection pvd_;
    CheckpointDirectory checkpoints_;
    CheckpointIdentity identity_;
    const double dtEstimate_, eps_;
    RunSummary s_;
    double nextWrite_ = 0.0, lastWrite_ = 0.0, nextCheckpoint_ = 0.0;
    long checkpointStep_ = -1, startStep_ = 0;
    double startTime_ = 0.0;
    Clock::time_point start_ = Clock::now(), lastProgress_ = start_, lastCheckpoint_ = start_;
    CheckpointWriter lastGood_; ///< the state before a recent step, for a blow-up report
    long lastGoodStep_ = -1;
    double lastGoodTime_ = 0.0;
};

void TimeLoop::start() {
    nextWrite_ = control_.writeInterval;
    if (control_.restart == "none") {
        // Checkpoints of an earlier run belong to another series: restart: latest must not
        // pick one of them after this run.
        if (const auto n = checkpoints_.clear())
            info("Removed {} checkpoint(s) of an earlier run from {}", n, checkpoints_.dir());
        write();
    } else {
        namespace fs = std::filesystem;
        const fs::path named(control_.restart);
        resume(control_.restart == "latest" ? checkpoints_.latest()
               : named.is_absolute()        ? named.string()
                                            : c_.path(control_.restart));
    }
    // Checkpoints on multiples of the interval, so a resumed run writes them where the
    // uninterrupted one would; they do not shorten any step (that would change the result).
    const double ci = control_.checkpoint.interval;
    nextCheckpoint_ = ci > 0 ? (std::floor(s_.time / ci + 1e-9) + 1) * ci
                             : std::numeric_limits<double>::infinity();
}

void TimeLoop::resume(const std::string& path) {
    auto in = CheckpointReader::fromFile(path, identity_);
    solver_.loadState(in);
    pvd_.loadState(in);
    s_.time = in.scalar("run.time");
    s_.steps = in.integer("run.steps");
    s_.writes = static_cast<int>(in.integer("run.writes"));
    nextWrite_ = in.scalar("run.nextWrite");
    lastWrite_ = in.scalar("run.lastWrite");
    in.finish();
    checkpointStep_ = startStep_ = s_.steps;
    startTime_ = s_.time;
    s_.lastCheckpoint = path;
    info("Resuming from {}: step {}, t = {:.6g} s, {} particles", path, s_.steps, s_.time,
         solver_.particleCount());
}

void TimeLoop::writeCheckpoint() {
    if (checkpointStep_ == s_.steps) return;
    CheckpointWriter out;
    solver_.saveState(out);
    pvd_.saveState(out);
    out.scalar("run.time", s_.time);
    out.integer("run.steps", s_.steps);
    out.integer("run.writes", s_.writes);
    out.scalar("run.nextWrite", nextWrite_);
    out.scalar("run.lastWrite", lastWrite_);
    s_.lastCheckpoint = checkpoints_.pathFor(s_.steps);
    out.writeFile(s_.lastCheckpoint, identity_);
    checkpoints_.prune(s_.steps, control_.checkpoint.keep);
    checkpointStep_ = s_.steps;
    lastCheckpoint_ = Clock::now();
    Log::instance().writeFileOnly(
        fmt::format("Checkpoint {} (step {}, t = {:.6g} s)", s_.lastCheckpoint, s_.steps, s_.time));
}

bool TimeLoop::checkpointDue(Clock::time_point now) const {
    const double wall = control_.checkpoint.wallInterval;
    return s_.time >= nextCheckpoint_ - eps_ || (wall > 0 && seconds(lastCheckpoint_, now) >= wall);
}

void TimeLoop::step() {
    const long every = control_.lastGoodEvery;
    if (every > 0 && s_.steps % every == 0) {
        lastGood_.clear();
        solver_.saveState(lastGood_);
        lastGoodStep_ = s_.steps;
        lastGoodTime_ = s_.time;
    }
    const double dtMax = std::min(nextWrite_, control_.endTime) - s_.time;
    double dt = 0.0;
    try {
        dt = solver_.advance(dtMax);
    } catch (const RunError& e) {
        blowUp(e.what(), s_.steps + 1, s_.time);
    }
    s_.time += dt;
    ++s_.steps;
    afterStep(dt, dtMax);
}

void TimeLoop::afterStep(double dt, double dtMax) {
    // A step shorter than dtMax is the stable one; one cut to reach a write time says nothing.
    if (dt < dtMax && dt < control_.minTimeStepRatio * dtEstimate_)
        blowUp(fmt::format("the time step collapsed to {:.3g} s, below diagnosis.minTimeStepRatio "
                           "({}) times the initial estimate {:.3g} s (system/controlDict): {}",
                           dt, control_.minTimeStepRatio, dtEstimate_, solver_.timeStepLimit()),
               s_.steps, s_.time - dt);
    if (s_.time >= nextWrite_ - eps_) {
        write();
        nextWrite_ += control_.writeInterval;
    }
    const auto now = Clock::now();
    if (checkpointDue(now)) {
        writeCheckpoint();
        while (nextCheckpoint_ <= s_.time + eps_) nextCheckpoint_ += control_.checkpoint.interval;
    }
    progress(dt);
    if (const int sig = stopSignal()) interrupt(sig);
}

void TimeLoop::progress(double dt) {
    const auto now = Clock::now();
    const double interval = Log::instance().terminal() ? 0.5 : control_.progressInterval;
    if (seconds(lastProgress_, now) < interval) return;
    lastProgress_ = now;
    const double elapsed = seconds(start_, now);
    const double eta = elapsed * (control_.endTime - s_.time) / (s_.time - startTime_);
    Log::instance().progress(
        fmt::format("t = {:.5g} s ({:5.1f}%)  step {}  dt {:.3g} s  {:.0f} steps/s  ETA {}",
                    s_.time, 100.0 * s_.time / control_.endTime, s_.steps, dt,
                    (s_.steps - startStep_) / elapsed, clock(eta)));
}

void TimeLoop::blowUp(const std::string& what, long step, double from) {
    Log::instance().endProgress();
    std::string lastGood = fmt::format("the last state written is t = {:.6g} s", lastWrite_);
    if (lastGoodStep_ >= 0) {
        CheckpointReader in(lastGood_.records(), "the last good state");
        solver_.loadState(in);
        s_.time = lastGoodTime_;
        write();
        lastGood = fmt::format("the last good state (step {}, t = {:.6g} s) is written to {} as "
                               "write {}",
                               lastGoodStep_, lastGoodTime_, pvd_.pvdPath(), s_.writes - 1);
    }
    runError("step {} (from t = {:.6g} s): {}\n{}", step, from, what, lastGood);
}

void TimeLoop::interrupt(int sig) {
    writeCheckpoint();
    if (s_.time > lastWrite_ + eps_) write();
    Log::instance().endProgress();
    throw Interrupted(
        fmt::format("stopped by signal {} ({}) after step {}, t = {:.6g} s; checkpoint {} and VTK "
                    "written.\nResume with: tfsphSolver -case {} -restart latest",
                    sig, sig == SIGINT ? "SIGINT" : "SIGTERM", s_.steps, s_.time, s_.lastCheckpoint,
                    c_.dir()),
        sig);
}

RunSummary TimeLoop::run() {
    for (const auto& line : sceneReport(c_, solver_, control_)) info("{}", line);
    start();
    while (s_.time < control_.endTime - eps_ &&
           (control_.maxSteps == 0 || s_.steps < control_.maxSteps))
        step();
    s_.wallSeconds = seconds(start_, Clock::now());
    // The checkpoint first: it lists the writes so far, so a resumed run numbers its writes as
    // the uninterrupted one does and overwrites the extra last-state file below.
    if (control_.checkpoint.enabled()) writeCheckpoint();
    if (s_.time > lastWrite_ + eps_) write(); // stopped by maxSteps
    Log::instance().endProgress();
    const long steps = s_.steps - startStep_;
    info("End: t = {:.6g} s after {} steps in {:.2f} s wall ({:.3g} particle-steps/s); {} writes "
         "to {}",
         s_.time, steps, s_.wallSeconds,
         s_.wallSeconds > 0 ? steps / s_.wallSeconds * static_cast<double>(solver_.particleCount())
                            : 0.0,
         s_.writes, pvd_.pvdPath());
    return s_;
}

} // namespace

RunSummary run(const Case& c, Solver& solver, const RunControl& control) {
    return TimeLoop(c, solver, control).run();
}

} // namespace tfsph
