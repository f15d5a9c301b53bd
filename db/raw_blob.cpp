// The raw scans of a point as one blob: its layout, writing and reading it back.
#include "db/raw_blob.hpp"

#include <bit>
#include <cstring>

#include "common/error.hpp"

namespace tl::db {

std::string encode_counts(std::span<const std::int32_t> counts) {
  std::string bytes(counts.size() * 4, '\0');
  if constexpr (std::endian::native == std::endian::little) {
    if (!counts.empty()) std::memcpy(bytes.data(), counts.data(), bytes.size());
  } else {
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const auto u = static_cast<std::uint32_t>(counts[i]);
      for (int b = 0; b < 4; ++b) bytes[4 * i + b] = static_cast<char>((u >> (8 * b)) & 0xFF);
    }
  }
  return bytes;
}

std::vector<std::int32_t> decode_counts(const void* bytes, std::size_t size) {
  if (size % 4 != 0)
    throw tl::StorageError("raw scan blob of " + std::to_string(size) +
                           " bytes is not a whole number of 4-byte counts");
  std::vector<std::int32_t> counts(size / 4);
  if constexpr (std::endian::native == std::endian::little) {
    if (size) std::memcpy(counts.data(), bytes, size);
  } else {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (std::size_t i = 0; i < counts.size(); ++i) {
      std::uint32_t u = 0;
      for (int b = 0; b < 4; ++b) u |= std::uint32_t{p[4 * i + b]} << (8 * b);
      counts[i] = static_cast<std::int32_t>(u);
    }
  }
  return counts;
}

}  // namespace tl::db
