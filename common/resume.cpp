#include "common/resume.hpp"

#include <vector>

#include "common/checkpoint.hpp"
#include "common/config.hpp"
#include "common/output.hpp"
#include "common/time_steps.hpp"

namespace bendcap {
namespace fs = std::filesystem;
namespace {

/// OutputError unless the run in `file` is of this configuration: `differences` from it are none.
void require_same(const std::vector<ConfigDifference>& differences, const fs::path& file) {
  if (differences.empty()) return;
  const ConfigDifference& d = differences.front();
  throw OutputError("--resume: " + file.string() + " is a run of another configuration (" + d.key + " = " + d.before +
                    " there, " + d.after + " here" + (differences.size() > 1 ? ", and more" : "") +
                    "); choose another --out, or drop --resume and use --overwrite");
}

bool is_empty_dir(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename() != kOutputLockFile) return false;
  return true;
}

}  // namespace

ResumePlan plan_resume(const fs::path& out, SolverKind solver, const TimeParams& time,
                       const SavedConfigDifferences& differences) {
  std::error_code ec;
  // No directory, or not a directory (the output checks then say so): a plain start.
  if (!fs::is_directory(out, ec) || is_empty_dir(out)) return {};
  if (fs::exists(out / "last_good_checkpoint.bin", ec)) {
    return {ResumePlan::Action::failed, {},
            "the run in " + out.string() + " failed a check (its summary.json says why; the last good state is " +
                (out / "last_good_checkpoint.bin").string() + ")"};
  }
  const fs::path checkpoint_file = out / "checkpoint.bin";
  if (fs::exists(checkpoint_file, ec)) {
    const RunCheckpoint checkpoint = read_checkpoint(checkpoint_file);
    if (checkpoint.solver != solver) {
      throw OutputError("--resume: " + checkpoint_file.string() + " was written by the " +
                        std::string(name_of(checkpoint.solver)) + " solver");
    }
    require_same(differences(checkpoint.config_toml, checkpoint_file.string()), checkpoint_file);
    if (checkpoint.step >= step_count(time.t_end, time.dt)) {
      return {ResumePlan::Action::complete, {},
              out.string() + " holds the complete run (t = " + std::to_string(double(checkpoint.step) * checkpoint.dt) + ")"};
    }
    return {ResumePlan::Action::continue_checkpoint, checkpoint_file, {}};
  }
  const fs::path config_file = out / "config.toml";
  if (!fs::exists(config_file, ec)) {
    throw OutputError("--resume: " + out.string() + " is not empty and holds no bendcap run (no config.toml)");
  }
  require_same(differences(config_detail::read_config_file(config_file), config_file.string()), config_file);
  return {ResumePlan::Action::start_over, {}, {}};
}

}  // namespace bendcap
