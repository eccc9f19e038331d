#include "common/thread_governor.hpp"

#include <algorithm>
#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bendcap {
namespace {

/// Where the user set OMP_NUM_THREADS, that count holds everywhere: nothing is chosen.
bool thread_count_set_by_user() { return std::getenv("OMP_NUM_THREADS") != nullptr; }

}  // namespace

OneThreadSetup::OneThreadSetup() : threads_before_(0) {
#ifdef _OPENMP
  threads_before_ = omp_get_max_threads();
  if (!thread_count_set_by_user()) omp_set_num_threads(1);
#endif
}

OneThreadSetup::~OneThreadSetup() {
#ifdef _OPENMP
  omp_set_num_threads(threads_before_);
#endif
}

ThreadGovernor::ThreadGovernor(int max_threads) : max_threads_(std::max(1, max_threads)) {
#ifdef _OPENMP
  omp_set_num_threads(next_threads());
#endif
}

ThreadGovernor::~ThreadGovernor() {
#ifdef _OPENMP
  omp_set_num_threads(max_threads_);
#endif
}

ThreadGovernor::ThreadGovernor(int threads, Fixed) : max_threads_(std::max(1, threads)), fixed_(true) {}

ThreadGovernor ThreadGovernor::for_this_run() {
  if (thread_count_set_by_user()) return ThreadGovernor(openmp_thread_count(), Fixed{});
  return ThreadGovernor(openmp_thread_count());
}

int ThreadGovernor::openmp_thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int ThreadGovernor::next_threads() const {
  if (fixed_) return max_threads_;
  switch (phase_) {
    case Phase::warmup:
    case Phase::probe_one: return 1;
    case Phase::probe_all: return max_threads_;
    case Phase::run: break;
  }
  return all_chosen_ ? max_threads_ : 1;
}

void ThreadGovernor::record(double seconds) {
  (next_threads() == 1 ? with_one_ : with_all_) += 1;
  if (max_threads_ == 1 || fixed_) return;
  switch (phase_) {
    case Phase::warmup:
      left_in_period_ -= seconds;
      if (left_in_period_ <= 0.0) phase_ = Phase::probe_one;
      return;
    case Phase::probe_one:
      one_.seconds += seconds, ++one_.evaluations;
      if (one_.complete()) phase_ = Phase::probe_all;
      return;
    case Phase::probe_all: {
      all_.seconds += seconds, ++all_.evaluations;
      // Done when complete, or when all threads have taken as long as the one-thread block in no
      // more evaluations: their mean can only be the larger.
      if (!all_.complete() && (all_.seconds < one_.seconds || all_.evaluations > one_.evaluations)) return;
      const bool all = kRequiredSpeedup * all_.mean() < one_.mean();
      ratio_ = decided_ && all == all_chosen_ ? std::min(2.0 * ratio_, kLongestRatio) : kFirstRatio;
      all_chosen_ = all;
      decided_ = true;
      left_in_period_ = ratio_ * (one_.seconds + all_.seconds);
      phase_ = Phase::run;
      return;
    }
    case Phase::run:
      left_in_period_ -= seconds;
      if (left_in_period_ > 0.0) return;
      one_ = all_ = Block{};
      phase_ = Phase::probe_one;
      return;
  }
}

void ThreadGovernor::begin_evaluation() {
  const auto now = std::chrono::steady_clock::now();
  if (last_start_) record(std::chrono::duration<double>(now - *last_start_).count());
  last_start_ = now;
#ifdef _OPENMP
  omp_set_num_threads(next_threads());
#endif
}

}  // namespace bendcap
