#pragma once
// SIGINT and SIGTERM ask a run to stop cleanly: the handler only records the signal (the one
// async-signal-safe thing to do); the time loop checks it after each step, writes a checkpoint
// and the current state and exits. A second signal kills the process the default way, so a run
// stuck inside a step can still be stopped.

namespace tfsph {

/// Installs the handlers for SIGINT and SIGTERM.
void installStopHandlers();
/// The signal that asked the run to stop, 0 if none.
int stopSignal();
/// Forgets a recorded signal (tests, and a solver that resumes in the same process).
void clearStopSignal();

} // namespace tfsph
