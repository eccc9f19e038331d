#include "common/bounded_input.hpp"

#include <cstdint>
#include <fstream>
#include <system_error>

namespace bendcap {

namespace fs = std::filesystem;

BoundedInput read_bounded_input(const fs::path& file, const InputFileKind& kind) {
  const std::string name = file.string();
  const std::string expected = std::string(", expected ") + kind.expected;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) return {"", name + ": " + kind.missing};
  if (fs::is_directory(st)) return {"", name + ": is a directory" + expected};
  if (!fs::is_regular_file(st)) return {"", name + ": not a regular file (a FIFO, device or socket)" + expected};
  std::ifstream in(file, std::ios::binary);
  if (!in) return {"", name + ": cannot be read"};
  // Its size and one byte more, at most max_bytes + 1 (so that growth past the bound shows).
  const std::uintmax_t size = fs::file_size(file, ec);
  std::string bytes(ec || size > kind.max_bytes ? kind.max_bytes + 1 : static_cast<std::size_t>(size) + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.bad()) return {"", name + ": cannot be read"};
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() > kind.max_bytes) {
    const bool gib = kind.max_bytes >= (std::size_t{1} << 30);
    const std::string limit = std::to_string(kind.max_bytes >> (gib ? 30 : 20)) + (gib ? " GiB" : " MiB");
    return {"", name + ": larger than " + limit + ", too large for " + kind.kind};
  }
  return {std::move(bytes), ""};
}

}  // namespace bendcap
