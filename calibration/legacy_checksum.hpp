// The FNV-1a checksum of version-1 calibration files, kept only so that those files still load.
#pragma once

#include <string>
#include <string_view>

namespace tl::calibration {

// Why this exists: TunnelLab wrote calibration files of version 1 with the checksum
// "fnv1a64:<16 hex>" (FNV-1a 64 over payload.dump()) until the calibration file moved to the
// one hash of the program, SHA-256 (version 2). Labs keep version-1 files, and every database
// stores its calibrations as such documents; their sum can only be checked by FNV-1a, and a
// calibration must never be lost. Only payload_checksum calls this, only for version 1: nothing
// writes FNV-1a any more (tests sign version-1 payloads with it). Delete it when no version-1
// file or database is left. Returns "fnv1a64:<16 hex>" of the payload's dump.
std::string legacy_v1_checksum(std::string_view payload_dump);

}  // namespace tl::calibration
