// FNV-1a 64 of a version-1 calibration file's payload (see the header for why it stays).
#include "calibration/legacy_checksum.hpp"

#include <cinttypes>
#include <cstdint>
#include <cstdio>

namespace tl::calibration {

std::string legacy_v1_checksum(std::string_view payload_dump) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : payload_dump) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016" PRIx64, h);
  return buf;
}

}  // namespace tl::calibration
