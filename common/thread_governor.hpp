#pragma once
// How many OpenMP threads a run uses, chosen by measurement.
//
// On a machine where another process keeps a core busy, the threads of a parallel loop wait at
// its end for a partner that the scheduler has taken off its core for a time slice (milliseconds),
// and the default thread count (all cores) can be several times slower than one thread
// (docs/performance.md, "Contention"). The results do not depend on the thread count (every
// parallel loop writes disjoint outputs, in blocks fixed in size where it sums; its reductions are
// min and logical and; tested by common/tests/thread_count_test.sh), so the count is free to
// change from one velocity evaluation to the next.
//
// The governor runs the first kWarmupSeconds of evaluations with one thread: where a run is that
// short, the threads would gain little, and on a loaded machine a probe's one evaluation with all
// threads costs a time slice at each of its parallel loops.
// The model's setup before it runs on one thread too (OneThreadSetup).
// Then it runs a block of evaluations with one thread and a block with all, each at least
// kProbeSeconds of wall time and kProbeEvaluations evaluations, and compares their mean times per
// evaluation, each evaluation timed from its start to the start of the next so that the time
// loop's work in between counts too. (Single evaluations are no measure: on a loaded machine most
// are faster with all threads and a few lose a whole time slice.) All threads must be
// kRequiredSpeedup faster to be chosen. The choice runs for kFirstRatio times the probe's
// duration, doubling up to kLongestRatio while it holds and starting over when it changes; then
// the governor probes again. A probe wastes at most its block with the slower count, so a run is
// at most about 1/(1 + ratio) slower than with the faster count: 1/9 in the first period, 1/129
// later; a change of the load is followed within kLongestRatio + 1 probe durations.

#include <chrono>
#include <optional>

namespace bendcap {

/// For its lifetime, OpenMP runs one thread unless OMP_NUM_THREADS fixes the count: the model's
/// setup, before the governor's first choice. On a loaded machine each parallel loop of the setup
/// could lose a time slice, and the setup is a small part of any run, even at level 5 where it
/// takes longest (docs/performance.md, "Contention").
class OneThreadSetup {
 public:
  OneThreadSetup();
  ~OneThreadSetup();  ///< gives back the count before it
  OneThreadSetup(const OneThreadSetup&) = delete;
  OneThreadSetup& operator=(const OneThreadSetup&) = delete;

 private:
  int threads_before_;
};

class ThreadGovernor {
 public:
  static constexpr double kWarmupSeconds = 1.0;
  static constexpr double kProbeSeconds = 0.01;
  static constexpr long kProbeEvaluations = 2;
  /// All threads are chosen only if they take less than this fraction of one thread's time: where
  /// the two are close, one thread leaves the other cores to the rest of the machine.
  static constexpr double kRequiredSpeedup = 1.1;
  static constexpr double kFirstRatio = 8.0;
  static constexpr double kLongestRatio = 128.0;

  /// Chooses between 1 and max_threads (at least 1; 1 means there is nothing to choose). Sets the
  /// warm-up's one thread for everything that follows, evaluations or not, until the next choice.
  explicit ThreadGovernor(int max_threads);

  /// The governor of a run: OMP_NUM_THREADS, where the user set it, fixes the count (nothing is
  /// chosen: benchmarks, the tests, the harness's one thread a run); else it chooses between one
  /// thread and OpenMP's default (all cores).
  static ThreadGovernor for_this_run();
  /// Gives the program max_threads back.
  ~ThreadGovernor();
  ThreadGovernor(const ThreadGovernor&) = delete;
  ThreadGovernor& operator=(const ThreadGovernor&) = delete;

  /// Before each velocity evaluation: records the time since the last call (the evaluation then
  /// and the work of the time loop that followed it, both run with the count chosen for it) and
  /// sets the count for this one (omp_set_num_threads).
  void begin_evaluation();

  /// The thread count for the next evaluation.
  int next_threads() const;
  /// How long the evaluation with next_threads() took, in seconds.
  void record(double seconds);

  int max_threads() const { return max_threads_; }
  /// Evaluations run with one thread and with max_threads.
  long evaluations_with_one() const { return with_one_; }
  long evaluations_with_all() const { return with_all_; }

 private:
  enum class Phase { warmup, probe_one, probe_all, run };
  struct Block {
    double seconds = 0.0;
    long evaluations = 0;
    double mean() const { return seconds / double(evaluations); }
    bool complete() const { return seconds >= kProbeSeconds && evaluations >= kProbeEvaluations; }
  };

  struct Fixed {};
  ThreadGovernor(int threads, Fixed);
  static int openmp_thread_count();  // omp_get_max_threads(), 1 without OpenMP

  int max_threads_;
  bool fixed_ = false;  // max_threads_ always
  Phase phase_ = Phase::warmup;
  Block one_, all_;             // this probe's blocks
  bool decided_ = false;        // a probe has chosen
  bool all_chosen_ = false;
  double ratio_ = kFirstRatio;  // the period over the probe's duration
  double left_in_period_ = kWarmupSeconds;  // of this phase (warmup, run), in seconds
  long with_one_ = 0, with_all_ = 0;
  std::optional<std::chrono::steady_clock::time_point> last_start_;
};

}  // namespace bendcap
