// SHA-256, the one hash TunnelLab checks its stored data with (the database and calibration files).
#pragma once

#include <string>
#include <string_view>

namespace tl {

// The SHA-256 of the bytes, as 64 lowercase hex digits (as `sha256sum` prints it).
std::string sha256_hex(std::string_view bytes);

}  // namespace tl
