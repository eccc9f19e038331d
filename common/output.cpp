#include "common/output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>
#include <thread>

namespace bendcap {

namespace fs = std::filesystem;

namespace {

/// "pid N on HOST" from the lock file open at fd, as its holder wrote it. The holder writes it
/// just after taking the lock: wait for it a moment.
std::string lock_holder(int fd) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    char buf[512] = {};
    const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
    std::istringstream in(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0));
    long pid = 0;
    std::string host;
    if (in >> pid >> host) return "pid " + std::to_string(pid) + " on " + host;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "pid not recorded";
}

}  // namespace

OutputDirLock::OutputDirLock(const fs::path& dir) {
  const fs::path file = dir / kOutputLockFile;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw OutputError("output directory " + dir.string() + " is not writable (cannot create " + file.string() +
                      ": " + std::strerror(errno) + ")");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? lock_holder(fd_) : "";
    ::close(fd_);
    if (err == EWOULDBLOCK) {
      throw OutputError("output directory " + dir.string() + " is in use by another run (" + holder + ", holding " +
                        file.string() + "); wait for it to end or choose another --out");
    }
    throw OutputError("cannot lock " + file.string() + ": " + std::strerror(err));
  }
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const std::string text = std::to_string(::getpid()) + " " + host + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const int err = errno;
    ::close(fd_);
    throw OutputError("cannot write " + file.string() + ": " + std::strerror(err));
  }
}

OutputDirLock::OutputDirLock(OutputDirLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

OutputDirLock::~OutputDirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

OutputDirLock prepare_output_dir(const fs::path& dir, bool overwrite) {
  const std::string name = dir.string();
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError("output path " + name + " exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create output directory " + name + ": " + ec.message());
  // The lock first: two runs started at once must not both find the directory empty.
  OutputDirLock lock(dir);
  const fs::directory_iterator entries(dir, ec);
  if (ec) throw OutputError("cannot read output directory " + name + ": " + ec.message());
  const auto is_output = [](const fs::directory_entry& e) { return e.path().filename() != kOutputLockFile; };
  if (!overwrite && std::any_of(fs::begin(entries), fs::end(entries), is_output)) {
    throw OutputError("output directory " + name + " is not empty (use --overwrite)");
  }
  // Being able to create the directory does not mean being able to write into it: try, with a file
  // of a fresh name (mkstemp creates it, never opens one that is there), so that no file of the
  // user's is touched.
  std::string probe = (dir / ".bendcap-write-test-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) throw OutputError("output directory " + name + " is not writable");
  ::close(fd);
  fs::remove(probe, ec);
  return lock;
}

void write_file_atomic(const fs::path& path, std::string_view contents) {
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw OutputError("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw OutputError("cannot rename " + tmp.string() + " to " + path.string());
  }
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // the shortest form that reads back exactly
  return std::string(buf, res.ptr);
}

namespace {

/// Throws std::invalid_argument unless every column name can stand unquoted in a CSV header.
void check_columns(const std::vector<std::string>& columns) {
  for (const std::string& c : columns) {
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument("bad CSV column name '" + c + "'");
    }
  }
}

/// Appends one CSV line (values joined by commas, then a newline).
template <class Item, class Format>
void append_line(std::string& out, std::span<const Item> items, Format format) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ',';
    out += format(items[i]);
  }
  out += '\n';
}

std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  append_line(line, std::span<const std::string>(columns), [](const std::string& c) { return c; });
  return line;
}

std::string row_line(std::span<const double> values, std::size_t column_count) {
  if (values.size() != column_count) {
    throw std::invalid_argument("CSV row has " + std::to_string(values.size()) + " values for " +
                                std::to_string(column_count) + " columns");
  }
  std::string line;
  append_line(line, values, csv_number);
  return line;
}

}  // namespace

CsvWriter::CsvWriter(const fs::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  check_columns(columns_);
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot create " + path_.string());
  contents_ = header_line(columns_);
  out_ << contents_ << std::flush;
  if (!out_) throw OutputError("cannot write " + path_.string());
}

CsvWriter::CsvWriter(const fs::path& path, std::vector<std::string> columns, const std::string& written)
    : path_(path), columns_(std::move(columns)), contents_(written) {
  check_columns(columns_);
  if (!contents_.starts_with(header_line(columns_))) {
    throw OutputError("cannot continue " + path_.string() + ": the rows to continue from have another header");
  }
  write_file_atomic(path_, contents_);
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw OutputError("cannot append to " + path_.string());
}

void CsvWriter::row(std::span<const double> values) {
  const std::string line = row_line(values, columns_.size());
  out_ << line << std::flush;
  if (!out_) throw OutputError("cannot write " + path_.string());
  contents_ += line;
}

void write_csv(const fs::path& path, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows) {
  check_columns(columns);
  std::string text = header_line(columns);
  for (const std::vector<double>& r : rows) text += row_line(r, columns.size());
  write_file_atomic(path, text);
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string snapshot_stamp(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t%.4f", t);
  return buf;
}

}  // namespace bendcap
