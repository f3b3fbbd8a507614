#include "core/StopSignal.h"

#include <csignal>

namespace tfsph {

namespace {
volatile std::sig_atomic_t received = 0;

extern "C" void onStopSignal(int sig) {
    if (received != 0) { // the second one: stop now, as if no handler were installed
        std::signal(sig, SIG_DFL);
        std::raise(sig);
        return;
    }
    received = sig;
}
} // namespace

void installStopHandlers() {
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART; // a signal must not make a write of a VTK file or checkpoint fail
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

int stopSignal() {
    return received;
}

void clearStopSignal() {
    received = 0;
}

} // namespace tfsph
