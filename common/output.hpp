#pragma once
// Output helpers shared by the solver binaries: the output directory, crash-safe file writes,
// CSV tables (JSON: common/json.hpp). Every failure to create, open or write
// is an OutputError naming the path.

#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bendcap {

/// A failure to prepare or write an output; what() names the path concerned.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The lock file of an output directory (DIR/.bendcap.lock): it holds "PID HOST" of the run that
/// holds the lock. It stays after the run; a directory holding nothing else counts as empty.
inline constexpr std::string_view kOutputLockFile = ".bendcap.lock";

/// An exclusive lock on an output directory for the lifetime of the object:
/// flock(LOCK_EX | LOCK_NB) on DIR/.bendcap.lock. The kernel releases it when the process ends,
/// however it ends, so the lock file of a dead run never blocks. Move-only.
class OutputDirLock {
 public:
  /// Takes the lock (creating the lock file) and writes this process's pid and host into it.
  /// OutputError "output directory DIR is in use by another run (pid N on HOST, ...)" when another
  /// process holds it; OutputError naming the file when it cannot be created.
  explicit OutputDirLock(const std::filesystem::path& dir);
  OutputDirLock(OutputDirLock&& other) noexcept;
  OutputDirLock& operator=(OutputDirLock&&) = delete;
  ~OutputDirLock();

 private:
  int fd_ = -1;
};

/// Prepares an output directory: creates it (with parents), locks it (OutputDirLock), then, if it
/// is non-empty (the lock file aside) and !overwrite, throws "output directory DIR is not empty
/// (use --overwrite)". With overwrite the existing files are kept (and overwritten one by one as
/// the run writes them). A location that cannot be created or written is an OutputError naming
/// it. The run holds the returned lock for as long as it writes into DIR.
[[nodiscard]] OutputDirLock prepare_output_dir(const std::filesystem::path& dir, bool overwrite);

/// Writes a whole file atomically: to "path.tmp", then renames it to path, so that a crash never
/// leaves a half-written file under the final name.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// A number as CSV text: the shortest form that reads back to the same double (0.025, not
/// 0.025000000000000001); nan, inf, -inf otherwise.
std::string csv_number(double v);

/// A CSV file written row by row: the header on construction, then one line per row(), flushed
/// after each row so that a crash loses nothing already written.
class CsvWriter {
 public:
  /// Creates (truncates) the file and writes the header. Column names must be non-empty and
  /// contain no comma, quote or line break (std::invalid_argument).
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  /// Continues a table from a checkpoint: writes `written` (header and rows, as contents()
  /// returned them) atomically, replacing whatever the file held, then appends. OutputError
  /// unless `written` starts with this header line.
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, const std::string& written);

  /// Appends one row; values.size() must equal the column count, else std::invalid_argument.
  void row(std::span<const double> values);
  const std::vector<std::string>& columns() const { return columns_; }
  /// Everything written so far, header included, exactly as on disk.
  const std::string& contents() const { return contents_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::string contents_;
};

/// Writes a whole table (header + rows) atomically; every row must have one value per column
/// (std::invalid_argument).
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows);

/// s with the five XML special characters (& < > " ') escaped: for XML and HTML text and
/// attribute values.
std::string xml_escape(std::string_view s);

/// The time in snapshot file names, "t0.2500" (both solvers: meridian_t0.2500.csv,
/// trace_z0_t0.2500.csv, ...). It keeps 4 decimals: the configuration refuses snapshot times
/// whose steps would share a name.
std::string snapshot_stamp(double t);

}  // namespace bendcap
