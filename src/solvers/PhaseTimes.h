#pragma once
// Wall-clock time of each phase of a solver's steps (neighbour lists, pair loops, the soil's
// constitutive law, integration, output). Each solver reports the phases it has: the water's wall
// and fluid loops, the soil's wall loop (the walls' Adami stress and mirrored velocity), soil
// loop (per-particle terms and the soil-soil and soil-wall sums) and law (stress rates). The clock
// is read a few times per rate evaluation, never per pair, so the timers are always on; a benchmark
// collects the totals by setting TFSPH_PHASE_TIMES=<file>, to which the solver appends one CSV line
// per phase when it is destroyed.

#include <array>
#include <chrono>
#include <cstddef>

namespace tfsph {

enum class Phase {
    neighbours,
    wallLoop,
    fluidLoop,
    soilLoop,
    soilLaw,
    mixtureLoop,
    integration,
    output
};

class PhaseTimes {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr int count = 8;

    void add(Phase p, Clock::time_point since) {
        add(p, std::chrono::duration<double>(Clock::now() - since).count());
    }
    void add(Phase p, double seconds) {
        seconds_[index(p)] += seconds;
        ++calls_[index(p)];
    }
    double seconds(Phase p) const { return seconds_[index(p)]; }
    /// The seconds of the rate evaluations: every phase but integration and output.
    double rateSeconds() const {
        return total() - seconds(Phase::integration) - seconds(Phase::output);
    }
    double total() const {
        double s = 0.0;
        for (double t : seconds_) s += t;
        return s;
    }
    long calls(Phase p) const { return calls_[index(p)]; }
    static const char* name(Phase p);

    /// Appends `label,phase,seconds,calls,particles,steps` lines to $TFSPH_PHASE_TIMES if set.
    void writeIfRequested(const char* label, std::size_t particles, long steps) const;

private:
    static int index(Phase p) { return static_cast<int>(p); }
    std::array<double, count> seconds_{};
    std::array<long, count> calls_{};
};

/// Adds the time from construction to destruction to one phase.
class ScopedPhase {
public:
    ScopedPhase(PhaseTimes& t, Phase p) : times_(t), phase_(p), start_(PhaseTimes::Clock::now()) {}
    ~ScopedPhase() { times_.add(phase_, start_); }
    ScopedPhase(const ScopedPhase&) = delete;
    ScopedPhase& operator=(const ScopedPhase&) = delete;

private:
    PhaseTimes& times_;
    Phase phase_;
    PhaseTimes::Clock::time_point start_;
};

} // namespace tfsph
