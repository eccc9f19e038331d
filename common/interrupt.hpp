#pragma once
// Interruption by SIGINT (Ctrl-C) or SIGTERM: the handler only records the signal (an
// async-signal-safe store to a volatile std::sig_atomic_t); the time loop polls it after each
// whole step, writes a checkpoint and returns. A second signal while the first is being
// handled ends the process at once (the handler resets itself to the default action).

namespace bendcap {

/// Installs the handlers for SIGINT and SIGTERM and clears any earlier request.
void install_interrupt_handlers();

/// The signal that asked the run to stop (SIGINT or SIGTERM), or 0 when none has.
int interrupt_signal();

/// Records an interruption as the handler does (for tests, and for callers that stop a run).
void request_interrupt(int signal_number);

}  // namespace bendcap
