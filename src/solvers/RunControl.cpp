#include "solvers/RunControl.h"

#include "core/Log.h"
#include "io/VtkOutput.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <omp.h>

namespace tfsph {

RunControl::RunControl(const Dictionary& d)
    : endTime(d.get<double>("endTime", allowed::positive())),
      writeInterval(d.get<double>("writeInterval", allowed::positive())),
      maxSteps(d.get<int>("maxSteps", allowed::atLeast(0))),
      progressInterval(d.get<double>("progressInterval", allowed::positive())) {
    d.get<std::string>("application", allowed::oneOf({"tfsphSolver"}));
}

PreparedRun prepareRun(const Case& c) {
    auto solver = makeSolver(c);
    RunControl control(c.controlDict());
    c.checkAllKeysUsed();
    return {std::move(solver), control};
}

double RunSummary::stepsPerSecond() const {
    return wallSeconds > 0 ? static_cast<double>(steps) / wallSeconds : 0.0;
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

RunSummary run(const Case& c, Solver& solver, const RunControl& control) {
    namespace fs = std::filesystem;
    for (const auto& line : sceneReport(c, solver, control)) info("{}", line);
    PvdCollection pvd((fs::path(c.dir()) / "VTK").string(), c.name());
    RunSummary s;
    solver.write(pvd, 0.0, s.writes++);
    double nextWrite = control.writeInterval, lastWrite = 0.0;
    const double eps = 1e-9 * control.writeInterval;
    const auto start = std::chrono::steady_clock::now();
    auto lastProgress = start;
    auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    while (s.time < control.endTime - eps &&
           (control.maxSteps == 0 || s.steps < control.maxSteps)) {
        const double dtMax = std::min(nextWrite, control.endTime) - s.time;
        const double dt = solver.advance(dtMax);
        s.time += dt;
        ++s.steps;
        if (s.time >= nextWrite - eps) {
            solver.write(pvd, s.time, s.writes++);
            lastWrite = s.time;
            nextWrite += control.writeInterval;
        }
        const auto now = std::chrono::steady_clock::now();
        const double interval = Log::instance().terminal() ? 0.5 : control.progressInterval;
        if (seconds(lastProgress, now) >= interval) {
            lastProgress = now;
            const double elapsed = seconds(start, now);
            const double rate = s.steps / elapsed;
            const double eta = elapsed * (control.endTime - s.time) / s.time;
            Log::instance().progress(fmt::format(
                "t = {:.5g} s ({:5.1f}%)  step {}  dt {:.3g} s  {:.0f} steps/s  ETA {}", s.time,
                100.0 * s.time / control.endTime, s.steps, dt, rate, clock(eta)));
        }
    }
    s.wallSeconds = seconds(start, std::chrono::steady_clock::now());
    if (s.time > lastWrite + eps) solver.write(pvd, s.time, s.writes++); // stopped by maxSteps
    Log::instance().endProgress();
    info("End: t = {:.6g} s after {} steps in {:.2f} s wall ({:.3g} particle-steps/s); {} writes "
         "to {}",
         s.time, s.steps, s.wallSeconds,
         s.stepsPerSecond() * static_cast<double>(solver.particleCount()), s.writes, pvd.pvdPath());
    return s;
}

} // namespace tfsph
