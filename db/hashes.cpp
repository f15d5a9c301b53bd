// The database's calibration checksum, on the one SHA-256 (common/sha256.hpp).
#include "db/hashes.hpp"

#include <bit>
#include <cstdint>

namespace tl::db {

std::string calibration_checksum(const tl::Matrix6& matrix, std::string_view cases_json) {
  std::string bytes;
  bytes.reserve(36 * 8 + cases_json.size());
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      const auto bits = std::bit_cast<std::uint64_t>(matrix(r, c));
      for (int b = 0; b < 8; ++b) bytes += static_cast<char>((bits >> (8 * b)) & 0xFF);
    }
  bytes.append(cases_json);
  return sha256_hex(bytes);
}

}  // namespace tl::db
