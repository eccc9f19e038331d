#include "validation/solver_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

extern char** environ;

namespace bendcap {

SolverProcessRun run_solver_process(const std::filesystem::path& binary, std::vector<std::string> args,
                                    const std::filesystem::path& out, bool one_thread) {
  std::filesystem::remove_all(out);
  args.insert(args.begin(), binary.string());
  for (const char* a : {"--out", out.c_str(), "--quiet"}) args.emplace_back(a);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env_text.emplace_back(*e);
  if (one_thread) env_text.emplace_back("OMP_NUM_THREADS=1");
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bendcap-bench: cannot fork a solver");
  if (pid == 0) {
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  SolverProcessRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove_all(out);
    throw std::runtime_error("bendcap-bench: " + binary.string() + " failed (" + std::to_string(status) + ")");
  }
  std::ifstream summary(out / "summary.json");
  run.summary = Json::parse(summary);
  std::filesystem::remove_all(out);
  return run;
}

}  // namespace bendcap
