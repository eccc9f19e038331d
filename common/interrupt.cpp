#include "common/interrupt.hpp"

#include <csignal>

namespace bendcap {
namespace {

// Written by the signal handler, read by the time loop: the only object a handler may portably
// touch is a volatile std::sig_atomic_t (C++20 [support.signal]).
volatile std::sig_atomic_t g_interrupt_signal = 0;

extern "C" void record_signal(int signal_number) { g_interrupt_signal = signal_number; }

// How many InterruptsDeferred are alive (the main thread's: safe points are outside parallel regions).
int g_deferrals = 0;

}  // namespace

void install_interrupt_handlers() {
  g_interrupt_signal = 0;
  struct sigaction action = {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: a second Ctrl-C gets the default action and ends the process at once, for a
  // user who does not want to wait for the step to finish. SA_RESTART: writes in progress resume.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() { return g_interrupt_signal; }

void request_interrupt(int signal_number) { g_interrupt_signal = signal_number; }

void stop_if_interrupted() {
  if (g_interrupt_signal != 0 && g_deferrals == 0) throw Interrupted();
}

InterruptsDeferred::InterruptsDeferred() { ++g_deferrals; }
InterruptsDeferred::~InterruptsDeferred() { --g_deferrals; }

}  // namespace bendcap
