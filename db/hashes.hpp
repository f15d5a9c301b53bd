// The hashes that make stored geometry and calibrations checkable: SHA-256 in lowercase hex.
#pragma once

#include <string>
#include <string_view>

#include "common/load.hpp"
#include "common/sha256.hpp"

namespace tl::db {

// A calibration's checksum: SHA-256 of the 36 matrix elements row by row as little-endian IEEE
// doubles, followed by the bytes of cases_json. Changes if any element changes by one ulp.
std::string calibration_checksum(const tl::Matrix6& matrix, std::string_view cases_json);

}  // namespace tl::db
