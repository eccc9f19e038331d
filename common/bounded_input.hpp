#pragma once
// Reading a whole input file a user names (a configuration, a checkpoint): only a regular file
// (status() follows symbolic links; a FIFO, a device such as /dev/zero or a socket could block or
// never end, so it is refused unopened), and no more than a bound, whatever the file grows to
// while it is read.

#include <cstddef>
#include <filesystem>
#include <string>

namespace bendcap {

/// What an input file is, for the messages: `expected` names it after "expected" ("a TOML file"),
/// `missing` says it is not there ("no such file"), `kind` after "too large for" ("a
/// configuration file").
struct InputFileKind {
  const char* expected;
  const char* missing;
  const char* kind;
  std::size_t max_bytes;  ///< a power of two of at least 1 MiB (named in MiB or GiB)
};

/// The contents of a file, or in `problem` why it was not read: "PATH: no such file", "PATH: is a
/// directory, expected ...", "PATH: not a regular file (a FIFO, device or socket), expected ...",
/// "PATH: cannot be read" or "PATH: larger than N MiB, too large for ...", for the caller to
/// raise as its own error.
struct BoundedInput {
  std::string bytes;
  std::string problem;  ///< empty when the file was read
};

BoundedInput read_bounded_input(const std::filesystem::path& file, const InputFileKind& kind);

}  // namespace bendcap
