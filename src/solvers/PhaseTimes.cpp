#include "solvers/PhaseTimes.h"

#include <cstdio>
#include <cstdlib>

namespace tfsph {

const char* PhaseTimes::name(Phase p) {
    static const char* names[count] = {"neighbours", "wallLoop",    "fluidLoop",   "soilLoop",
                                       "soilLaw",    "mixtureLoop", "integration", "output"};
    return names[index(p)];
}

void PhaseTimes::writeIfRequested(const char* label, std::size_t particles, long steps) const {
    const char* path = std::getenv("TFSPH_PHASE_TIMES");
    if (!path || !*path) return;
    std::FILE* f = std::fopen(path, "a");
    if (!f) return; // a benchmark-only channel: never fail a run for it
    for (int k = 0; k < count; ++k)
        std::fprintf(f, "%s,%s,%.9g,%ld,%zu,%ld\n", label, name(static_cast<Phase>(k)), seconds_[k],
                     calls_[k], particles, steps);
    std::fclose(f);
}

} // namespace tfsph
