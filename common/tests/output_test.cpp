// Tests of common/output: output directory, atomic writes, CSV, JSON.

#include "common/output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/json.hpp"

#include "common/solver_main.hpp"
#include "common/tests/scratch_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

namespace bendcap {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() { return testing_support::scratch_dir("output_test"); }
using testing_support::read_all;

/// Splits a CSV line at commas.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST(AtomicWrite, WritesTheWholeFileAndLeavesNoTmp) {
  const fs::path file = scratch_dir() / "summary.json";
  write_file_atomic(file, "first");
  write_file_atomic(file, "second, longer contents");
  EXPECT_EQ(read_all(file), "second, longer contents");
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator()), 1);
}

TEST(AtomicWrite, UnwritableTargetThrowsOutputError) {
  const fs::path dir = scratch_dir();
  EXPECT_THROW(write_file_atomic(dir / "missing_subdir" / "x.txt", "x"), OutputError);
}

TEST(CsvWriter, RowsReadBackExactly) {
  const fs::path file = scratch_dir() / "timeseries.csv";
  const std::vector<std::vector<double>> rows = {
      {0.0, 0.1, 1.0 / 3.0},
      {std::numbers::pi, -1e-300, 123456789.123456789},
      {std::nextafter(1.0, 2.0), 5e-324, -0.0},
  };
  {
    CsvWriter csv(file, {"t", "volume", "D"});
    EXPECT_EQ(csv.columns(), (std::vector<std::string>{"t", "volume", "D"}));
    for (const auto& r : rows) csv.row(r);
  }
  std::ifstream in(file);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "t,volume,D");
  for (const auto& r : rows) {
    ASSERT_TRUE(std::getline(in, line));
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), r.size()) << line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_EQ(std::strtod(cells[i].c_str(), nullptr), r[i]) << cells[i];
    }
  }
  EXPECT_FALSE(std::getline(in, line));
}

// The shortest text that reads back exactly: what a user typed comes back as typed.
TEST(CsvWriter, NumbersAreWrittenInTheirShortestExactForm) {
  EXPECT_EQ(csv_number(0.025), "0.025");
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(1e-300), "1e-300");
  EXPECT_EQ(csv_number(0.75 * 3), "2.25");
  EXPECT_EQ(csv_number(0.1 + 0.2), "0.30000000000000004");  // not 0.3: that is another double
}

TEST(CsvWriter, EachRowIsOnDiskBeforeTheNextIsWritten) {
  const fs::path file = scratch_dir() / "timeseries.csv";
  CsvWriter csv(file, {"t", "D"});
  const std::vector<double> row = {0.5, 0.25};
  csv.row(row);
  EXPECT_EQ(read_all(file), "t,D\n0.5,0.25\n");  // the writer is still open
}

TEST(CsvWriter, NonFiniteValuesAreWrittenAsNanAndInf) {
  const fs::path file = scratch_dir() / "t.csv";
  {
    CsvWriter csv(file, {"a", "b", "c"});
    const std::vector<double> row = {std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity()};
    csv.row(row);
  }
  EXPECT_EQ(read_all(file), "a,b,c\nnan,inf,-inf\n");
}

TEST(CsvWriter, WrongRowLengthThrows) {
  CsvWriter csv(scratch_dir() / "t.csv", {"t", "D"});
  const std::vector<double> short_row = {1.0};
  const std::vector<double> long_row = {1.0, 2.0, 3.0};
  EXPECT_THROW(csv.row(short_row), std::invalid_argument);
  EXPECT_THROW(csv.row(long_row), std::invalid_argument);
}

TEST(CsvWriter, ColumnNameWithCommaThrows) {
  EXPECT_THROW(CsvWriter(scratch_dir() / "t.csv", {"t", "a,b"}), std::invalid_argument);
}

TEST(WriteCsv, WritesHeaderAndRowsAtomically) {
  const fs::path file = scratch_dir() / "trace.csv";
  write_csv(file, {"x", "r"}, {{0.0, 1.0}, {0.5, 0.75}});
  EXPECT_EQ(read_all(file), "x,r\n0,1\n0.5,0.75\n");
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  EXPECT_THROW(write_csv(file, {"x", "r"}, {{0.0}}), std::invalid_argument);
}

TEST(OutputDir, CreatesMissingParents) {
  const fs::path dir = scratch_dir() / "a" / "b" / "run";
  const OutputDirLock lock = prepare_output_dir(dir, false);
  EXPECT_TRUE(fs::is_directory(dir));
  // the write probe is gone, the lock file stays
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_TRUE(fs::exists(dir / kOutputLockFile));
}

TEST(OutputDir, RefusesANonEmptyDirectoryWithoutOverwrite) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "old.csv") << "t\n";
  try {
    (void)prepare_output_dir(dir, false);
    FAIL() << "accepted a non-empty directory";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "output directory " + dir.string() + " is not empty (use --overwrite)");
  }
}

TEST(OutputDir, AcceptsANonEmptyDirectoryWithOverwrite) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "old.csv") << "t\n";
  EXPECT_NO_THROW((void)prepare_output_dir(dir, true));
  EXPECT_TRUE(fs::exists(dir / "old.csv"));  // nothing is deleted
}

// A run from t = 0 with --overwrite removes what an earlier run of either solver wrote (every
// snapshot kind, the 3D loads along z = 0 too) and nothing else.
TEST(OutputDir, StaleOutputsAreTheRunsFilesOnly) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "snapshots");
  for (const char* file : {"timeseries.csv", "summary.json", "checkpoint.bin", "notes.txt", "snapshots/meridian_t0.5000.csv",
                           "snapshots/trace_z0_t0.5000.csv", "snapshots/loads_z0_t0.5000.csv",
                           "snapshots/capsule_t0.5000.vtu", "snapshots/capsule.pvd", "snapshots/notes.txt"})
    std::ofstream(dir / file) << "x\n";
  remove_stale_outputs(dir, false);
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) left.push_back(fs::relative(e.path(), dir).string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"notes.txt", "snapshots/notes.txt"}));
}

// The writability probe never touches a file that is there, even one of the name it once used.
TEST(OutputDir, TheWriteProbeLeavesEveryFileThere) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / ".bendcap-write-test") << "a user's file\n";
  (void)prepare_output_dir(dir, true);
  EXPECT_EQ(read_all(dir / ".bendcap-write-test"), "a user's file\n");
  long entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename() != kOutputLockFile;
  EXPECT_EQ(entries, 1);  // no probe left behind
}

// One run at a time per directory: a second lock is refused, naming the holder's pid, while the
// first is held; the lock file of a finished (or dead) holder blocks nothing and is no output.
TEST(OutputDir, IsLockedForOneRunAtATime) {
  const fs::path dir = scratch_dir();
  {
    const OutputDirLock held = prepare_output_dir(dir, false);
    try {
      (void)prepare_output_dir(dir, true);
      FAIL() << "locked twice";
    } catch (const OutputError& e) {
      const std::string expected = "output directory " + dir.string() + " is in use by another run (pid " +
                                   std::to_string(::getpid()) + " on ";
      EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
    }
    EXPECT_THROW(OutputDirLock{dir}, OutputError);
  }
  EXPECT_NO_THROW((void)prepare_output_dir(dir, false));
  std::ofstream(dir / kOutputLockFile) << "999999 elsewhere\n";  // left by a run that is gone
  {
    const OutputDirLock held = prepare_output_dir(dir, false);
    EXPECT_EQ(read_all(dir / kOutputLockFile).rfind(std::to_string(::getpid()) + " ", 0), 0u);
  }
  fs::remove_all(dir);
}

TEST(OutputDir, UncreatableLocationIsAnErrorNamingIt) {
  const fs::path file = scratch_dir() / "plain_file";
  std::ofstream(file) << "x";
  const fs::path dir = file / "run";
  try {
    (void)prepare_output_dir(dir, false);
    FAIL() << "created a directory under a file";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)prepare_output_dir(file, true), OutputError);  // exists, not a directory
}

TEST(Json, EscapesStringsAndReplacesInvalidUtf8) {
  EXPECT_EQ(json_string("quote\" backslash\\ newline\n tab\t bell\x07 caf\xc3\xa9"),
            R"("quote\" backslash\\ newline\n tab\t bell\u0007 café")");
  EXPECT_EQ(json_string("bad \xff byte"), "\"bad \xef\xbf\xbd byte\"");  // U+FFFD, not an exception
}

TEST(Json, NonFiniteNumbersAreNull) {
  const Json j = {{"nan", std::numeric_limits<double>::quiet_NaN()},
                  {"inf", -std::numeric_limits<double>::infinity()},
                  {"list", std::vector<double>{1.5, std::numeric_limits<double>::quiet_NaN()}}};
  EXPECT_EQ(json_text(j, -1), R"({"nan":null,"inf":null,"list":[1.5,null]})");
}

TEST(Json, NumbersKeepTheirKindInTheShortestExactForm) {
  const Json j = {{"float", 1.0}, {"int", 3}, {"long", 10000000000LL}, {"tiny", 0.1}, {"sum", 0.1 + 0.2},
                  {"flag", false}};
  EXPECT_EQ(json_text(j, -1),
            R"({"float":1.0,"int":3,"long":10000000000,"tiny":0.1,"sum":0.30000000000000004,"flag":false})");
  EXPECT_EQ(Json::parse(json_text(j))["sum"].get<double>(), 0.1 + 0.2);  // reads back exactly
}

TEST(Json, KeepsInsertionOrderAndIndentsNestedObjects) {
  Json j;
  j["version"] = "bendcap 0.1.0";
  j["run"] = {{"steps", 10}};
  j["empty"] = Json::object();
  j["version"] = "bendcap 0.2.0";  // replaced in place
  EXPECT_EQ(json_text(j),
            "{\n"
            "  \"version\": \"bendcap 0.2.0\",\n"
            "  \"run\": {\n"
            "    \"steps\": 10\n"
            "  },\n"
            "  \"empty\": {}\n"
            "}");
}

TEST(XmlEscape, TheFiveSpecialCharacters) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(xml_escape("plain"), "plain");
}

}  // namespace
}  // namespace bendcap
