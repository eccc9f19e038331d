// The thread governor (common/thread_governor.hpp) fed with the evaluation times of a machine
// whose cost per thread count is given: it must run the faster count, pay little for its probes,
// not be fooled by evaluations that are mostly fast and sometimes lose a time slice, and follow a
// change of the load; and the one-thread setup before it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "common/thread_governor.hpp"

namespace bendcap {
namespace {

constexpr int kAll = 2;

struct Outcome {
  double seconds = 0.0;       // the simulated run
  double best_seconds = 0.0;  // the same evaluations, each with the faster count
  std::vector<int> threads;   // the count of each evaluation
  std::vector<double> starts; // the simulated time at its start
};

// `evaluations` evaluations; evaluation i with `threads`, starting at simulated time t, takes
// cost(threads, i, t) seconds.
Outcome simulate(ThreadGovernor& governor, long evaluations, const std::function<double(int, long, double)>& cost) {
  Outcome out;
  for (long i = 0; i < evaluations; ++i) {
    const int threads = governor.next_threads();
    const double seconds = cost(threads, i, out.seconds);
    out.starts.push_back(out.seconds);
    out.best_seconds += std::min(cost(1, i, out.seconds), cost(kAll, i, out.seconds));
    out.seconds += seconds;
    out.threads.push_back(threads);
    governor.record(seconds);
  }
  const long with_one = std::count(out.threads.begin(), out.threads.end(), 1);
  EXPECT_EQ(governor.evaluations_with_one(), with_one);
  EXPECT_EQ(governor.evaluations_with_all(), evaluations - with_one);
  return out;
}

TEST(ThreadGovernor, OneThreadHasNothingToChoose) {
  ThreadGovernor governor(1);
  const Outcome out = simulate(governor, 100, [](int threads, long, double) { return threads == 1 ? 1e-3 : 1e-4; });
  EXPECT_EQ(governor.evaluations_with_one(), 100);
}

// A run shorter than the warm-up (178 evaluations of 1 ms: an axisym near-sphere under bending at
// 64 elements, rkc dt = 1e-3 to t = 0.02) runs on one thread throughout, whatever the machine.
TEST(ThreadGovernor, ShortRunsStayOnOneThread) {
  for (double all_over_one : {0.5, 2.0}) {
    ThreadGovernor governor(kAll);
    simulate(governor, 178, [=](int threads, long, double) { return threads == 1 ? 1e-3 : all_over_one * 1e-3; });
    EXPECT_EQ(governor.evaluations_with_one(), 178) << all_over_one;
  }
}

// Runs of 10 s of 1 ms evaluations on an idle machine (all threads twice as fast) and loaded ones
// (all threads 2x and 30x slower). Beyond the warm-up on one thread, each probe wastes at most its
// block with the slower count (at least kProbeSeconds and kProbeEvaluations evaluations), one part
// in 1 + kFirstRatio of the first period and less later: 3 % of the run at most; the simulation
// gives 0.50 % (idle), 0.35 % (2x) and 1.45 % (30x: each probe pays for one evaluation 30 times
// too slow).
TEST(ThreadGovernor, RunsTheFasterCountWithinAFewPerCent) {
  for (double all_over_one : {0.5, 2.0, 30.0}) {
    ThreadGovernor governor(kAll);
    const Outcome out =
        simulate(governor, 10000, [=](int threads, long, double) { return threads == 1 ? 1e-3 : all_over_one * 1e-3; });
    const double warmup_loss = ThreadGovernor::kWarmupSeconds * std::max(0.0, 1.0 - all_over_one);
    EXPECT_LE(out.seconds - warmup_loss, 1.03 * out.best_seconds) << "all/one " << all_over_one;
    const long faster = std::count(out.threads.begin(), out.threads.end(), all_over_one < 1.0 ? kAll : 1);
    EXPECT_GT(faster, 0.8 * 10000) << "all/one " << all_over_one;
  }
}

// A loaded machine as it looks to one evaluation of 0.5 ms: with all threads most evaluations take
// half the time of one thread, but every fifth waits out a 4 ms time slice of the partner thread,
// so that all threads are slower on the mean (1.0 ms against 0.5). A governor that compared single
// evaluations, or the fastest of a few, would choose all threads.
TEST(ThreadGovernor, IsNotFooledByEvaluationsThatSometimesLoseATimeSlice) {
  ThreadGovernor governor(kAll);
  const Outcome out = simulate(governor, 4000, [](int threads, long i, double) {
    if (threads == 1) return 0.5e-3;
    return i % 5 == 0 ? 4.0e-3 : 0.25e-3;
  });
  const long with_one = std::count(out.threads.begin(), out.threads.end(), 1);
  EXPECT_GT(with_one, 0.9 * 4000);
}

// The machine becomes loaded after 5 s and idle again after 15 s: the governor follows within the
// longest period and its probe.
TEST(ThreadGovernor, FollowsAChangeOfTheLoad) {
  ThreadGovernor governor(kAll);
  const auto loaded = [](double t) { return t >= 5.0 && t < 15.0; };
  const Outcome out = simulate(governor, 25000, [&](int threads, long, double t) {
    return (threads == kAll) == !loaded(t) ? 1e-3 : 2e-3;
  });
  // A probe is two blocks of about kProbeSeconds; the last period before a change may have just begun.
  const double settle = (ThreadGovernor::kLongestRatio + 1.0) * 2.5 * ThreadGovernor::kProbeSeconds;
  ASSERT_LT(settle, 5.0);
  for (double change : {5.0, 15.0}) {
    long wrong = 0, counted = 0;
    for (std::size_t i = 0; i < out.starts.size(); ++i) {
      const double t = out.starts[i];
      if (t < change + settle || t >= change + 5.0) continue;
      ++counted;
      wrong += (out.threads[i] == kAll) == loaded(t);
    }
    EXPECT_GT(counted, 0) << change;
    EXPECT_LE(wrong, 0.05 * double(counted)) << "after the change at t = " << change;
  }
}

// The model's setup runs on one thread unless OMP_NUM_THREADS fixes the count; the count before it
// comes back afterwards.
TEST(OneThreadSetup, RunsOneThreadUnlessOmpNumThreadsIsSetAndGivesTheCountBack) {
#ifdef _OPENMP
  const char* set = std::getenv("OMP_NUM_THREADS");
  const std::optional<std::string> saved = set ? std::optional<std::string>(set) : std::nullopt;
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  unsetenv("OMP_NUM_THREADS");
  {
    const OneThreadSetup setup;
    EXPECT_EQ(omp_get_max_threads(), 1);
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
  setenv("OMP_NUM_THREADS", "3", 1);
  {
    const OneThreadSetup setup;
    EXPECT_EQ(omp_get_max_threads(), 3);
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
  if (saved)
    setenv("OMP_NUM_THREADS", saved->c_str(), 1);
  else
    unsetenv("OMP_NUM_THREADS");
  omp_set_num_threads(before);
#else
  GTEST_SKIP() << "built without OpenMP: there is one thread";
#endif
}

}  // namespace
}  // namespace bendcap
