// The one way an input file is read whole: bytes as they are, with a refusal that names it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include "common/error.hpp"

namespace tl {

// The file's bytes, or nothing when it cannot be opened (for callers whose message names a
// line of another file). At most max_bytes + 1 bytes are read, so a file that grows or a pipe
// cannot exhaust memory; the caller compares the size with its limit.
inline std::optional<std::string> read_file_if_readable(
    const std::filesystem::path& path,
    std::size_t max_bytes = std::numeric_limits<std::size_t>::max() - 1) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= max_bytes && in.read(buffer, sizeof buffer).gcount() > 0)
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_bytes + 1) text.resize(max_bytes + 1);
  return text;
}

// The file's bytes; tl::InputError naming the file with `refusal` when it cannot be opened, and
// "is larger than N bytes" beyond max_bytes.
inline std::string read_file(const std::filesystem::path& path,
                             const std::string& refusal = "cannot read the file",
                             std::size_t max_bytes = std::numeric_limits<std::size_t>::max() - 1) {
  std::optional<std::string> text = read_file_if_readable(path, max_bytes);
  if (!text) throw InputError(path.string(), 0, "", refusal);
  if (text->size() > max_bytes)
    throw InputError(path.string(), 0, "",
                     "is larger than " + std::to_string(max_bytes) + " bytes");
  return std::move(*text);
}

}  // namespace tl
