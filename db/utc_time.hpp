// The current time as the ISO-8601 UTC text every TunnelLab timestamp is stored in.
#pragma once

#include <chrono>
#include <string>

namespace tl::db {

// e.g. "2026-12-13T11:48:34.123Z": sorts as text in time order, readable in the sqlite3 shell.
std::string utc_now_iso8601();
// The same text for a given moment (a point's first scan).
std::string utc_iso8601(std::chrono::system_clock::time_point when);

// Seconds from `earlier` to `later`, two such texts (fractions of a second optional); NaN when
// either is not one.
double seconds_between(const std::string& earlier, const std::string& later);

}  // namespace tl::db
