#include "common/resume.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "common/bounded_input.hpp"
#include "common/checkpoint.hpp"
#include "common/config.hpp"
#include "common/output.hpp"
#include "common/time_steps.hpp"

namespace bendcap {
namespace fs = std::filesystem;
namespace {

/// "section.key = X" lines of a to_toml text, each with its section.
std::vector<std::string> keyed_lines(const std::string& toml) {
  std::vector<std::string> out;
  std::istringstream in(toml);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = line.substr(1, line.size() - 2);
      continue;
    }
    out.push_back(section + "." + line);
  }
  return out;
}

/// The first setting in which two to_toml texts differ: "section.key = A in this configuration,
/// section.key = B in the directory's".
std::string first_difference(const std::string& here, const std::string& there) {
  const std::vector<std::string> a = keyed_lines(here), b = keyed_lines(there);
  const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  const std::string mine = ia == a.end() ? "nothing" : *ia, theirs = ib == b.end() ? "nothing" : *ib;
  return mine + " in this configuration, " + theirs + " in the directory's";
}

void require_same(const std::string& here, const std::string& there, const fs::path& file) {
  if (here == there) return;
  throw OutputError("--resume: " + file.string() + " is a run of another configuration (" +
                    first_difference(here, there) + "); choose another --out, or drop --resume and use --overwrite");
}

bool is_empty_dir(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename() != kOutputLockFile) return false;
  return true;
}

}  // namespace

ResumePlan plan_resume(const fs::path& out, const RunParams& params, SolverKind solver) {
  std::error_code ec;
  // No directory, or not a directory (the output checks then say so): a plain start.
  if (!fs::is_directory(out, ec) || is_empty_dir(out)) return {};
  const std::string config = to_toml(params);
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
    require_same(config, checkpoint.config_toml, checkpoint_file);
    if (checkpoint.step >= step_count(params.time.t_end, params.time.dt)) {
      return {ResumePlan::Action::complete, {},
              out.string() + " holds the complete run (t = " + std::to_string(double(checkpoint.step) * checkpoint.dt) + ")"};
    }
    return {ResumePlan::Action::continue_checkpoint, checkpoint_file, {}};
  }
  const fs::path config_file = out / "config.toml";
  if (!fs::exists(config_file, ec)) {
    throw OutputError("--resume: " + out.string() + " is not empty and holds no bendcap run (no config.toml)");
  }
  const BoundedInput written =
      read_bounded_input(config_file, {"a TOML file", "no such file", "a configuration file", kMaxConfigBytes});
  if (!written.problem.empty()) throw OutputError("--resume: " + written.problem);
  require_same(config, written.bytes, config_file);
  return {ResumePlan::Action::start_over, {}, {}};
}

}  // namespace bendcap
