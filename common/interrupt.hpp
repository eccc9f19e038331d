#pragma once
// Interruption by SIGINT (Ctrl-C) or SIGTERM: the handler only records the signal (an
// async-signal-safe store to a volatile std::sig_atomic_t). Long computations poll it at safe
// points (before each velocity evaluation of a step, each GMRES iteration, each block of a model's
// setup) through stop_if_interrupted, so that a run stops within about a second even inside a
// long step; the time loop then abandons the step in progress, writes the checkpoint of the last
// whole step and returns. A second signal while the first is being handled ends the process at
// once (the handler resets itself to the default action).

#include <exception>

namespace bendcap {

/// Thrown by stop_if_interrupted at a safe point once a signal has asked the run to stop.
class Interrupted : public std::exception {
 public:
  const char* what() const noexcept override { return "interrupted"; }
};

/// Installs the handlers for SIGINT and SIGTERM and clears any earlier request.
void install_interrupt_handlers();

/// The signal that asked the run to stop (SIGINT or SIGTERM), or 0 when none has.
int interrupt_signal();

/// Records an interruption as the handler does (for tests, and for callers that stop a run).
void request_interrupt(int signal_number);

/// Throws Interrupted when a signal has asked the run to stop, unless an InterruptsDeferred is
/// alive. Costs one load: call it between pieces of work short enough (about 0.1 s) to keep a run
/// responsive, never inside an OpenMP parallel region (an exception may not leave one).
void stop_if_interrupted();

/// While one is alive, stop_if_interrupted does not throw (the signal stays recorded and is acted
/// on at the next safe point after it): for work that must finish once begun, such as writing the
/// outputs of a whole step (a 3D snapshot evaluates the velocity, whose GMRES has safe points).
class InterruptsDeferred {
 public:
  InterruptsDeferred();
  ~InterruptsDeferred();
  InterruptsDeferred(const InterruptsDeferred&) = delete;
  InterruptsDeferred& operator=(const InterruptsDeferred&) = delete;
};

}  // namespace bendcap
