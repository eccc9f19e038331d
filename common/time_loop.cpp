#include "common/time_loop.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace bendcap {

namespace {

/// t as text with enough digits to tell neighbouring steps apart.
std::string time_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  return buf;
}

/// Seconds as "42 s", "12 min 5 s" or "3 h 20 min".
std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

}  // namespace

std::string trouble_message(long step, double t, const std::string& check, long good_step, double dt, double tolerance,
                            const std::filesystem::path& good_checkpoint, const std::filesystem::path& good_shape,
                            const std::string& resolution_key) {
  // With sub-steps (time.tolerance > 0) their error, not time.dt, is what a user turns down.
  const std::string time_cure = tolerance > 0.0 ? "a smaller time.tolerance (now " + time_text(tolerance) + ")"
                                                : "a smaller time.dt (now " + time_text(dt) +
                                                      "), time.integrator = \"rkc\" for stiff (bending-dominated) runs";
  return "step " + std::to_string(step) + " (t = " + time_text(t) + ") failed the check: " + check +
         "\n  last good state (step " + std::to_string(good_step) + ", t = " + time_text(good_step * dt) +
         "): " + good_checkpoint.string() + " (restartable with --restart), its shape in " + good_shape.string() +
         "/\n  likely cure: " + time_cure + ", or a finer mesh (" + resolution_key +
         ") for shapes the mesh no longer resolves";
}

std::string progress_line(double t, double t_end, long step, long steps, double dt, int stages, double D,
                          double eta_seconds) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "  t = %.4f / %.4f  step %ld / %ld  dt = %.3g (%d stage%s)  D = %.5f  ETA %s   ", t,
                t_end, step, steps, dt, stages, stages == 1 ? "" : "s", D, duration_text(eta_seconds).c_str());
  return buf;
}

ProgressDisplay::ProgressDisplay(bool shown, long first_step, double every)
    : terminal_(isatty(fileno(stderr)) != 0),
      every_(!shown ? 0.0 : terminal_ ? 1.0 : every),
      first_step_(first_step),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressDisplay::~ProgressDisplay() {
  if (terminal_ && every_.count() > 0) std::fprintf(stderr, "\r%100s\r", "");
}

void ProgressDisplay::update(double t, double t_end, long step, long steps, double dt, int stages, double D) {
  const auto now = std::chrono::steady_clock::now();
  if (every_.count() <= 0 || now - last_ <= every_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = elapsed * double(steps - step) / double(step - first_step_);
  std::string line = progress_line(t, t_end, step, steps, dt, stages, D, eta);
  if (terminal_) {
    std::fprintf(stderr, "\r%s", line.c_str());
  } else {  // a line of a log: without the padding that overwrites a terminal's last line
    line.erase(line.find_last_not_of(' ') + 1);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

}  // namespace bendcap
