#pragma once
// Test helpers for file output: a fresh directory per test, removed when the test ends, and a
// whole file as a string.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace bendcap::testing_support {

/// Removes, when each test ends, the directories scratch_dir made for it (a GoogleTest event
/// listener, registered on the first use).
class ScratchCleaner : public ::testing::EmptyTestEventListener {
 public:
  static void remove_at_test_end(const std::filesystem::path& dir) {
    // GoogleTest owns and deletes the listener.
    static ScratchCleaner* const cleaner = [] {
      auto* c = new ScratchCleaner;
      ::testing::UnitTest::GetInstance()->listeners().Append(c);
      return c;
    }();
    cleaner->dirs_.push_back(dir);
  }
  void OnTestEnd(const ::testing::TestInfo&) override {
    std::error_code ignored;
    for (const std::filesystem::path& dir : dirs_) std::filesystem::remove_all(dir, ignored);
    dirs_.clear();
  }

 private:
  std::vector<std::filesystem::path> dirs_;
};

/// A fresh, empty directory named after the running test, TMP/bendcap_<prefix>_<suite>_<test>,
/// removed with everything in it when the test ends.
inline std::filesystem::path scratch_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "bendcap_" + prefix + "_" + info->test_suite_name() + "_" + info->name();
  std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: Prefix/Suite.Test/3
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ScratchCleaner::remove_at_test_end(dir);
  return dir;
}

inline std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bendcap::testing_support
