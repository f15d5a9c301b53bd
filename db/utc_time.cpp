// Times as the notebook writes them: UTC, ISO 8601, sortable.
#include "db/utc_time.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <limits>

namespace tl::db {

std::string utc_now_iso8601() { return utc_iso8601(std::chrono::system_clock::now()); }

std::string utc_iso8601(std::chrono::system_clock::time_point now) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[96];  // room for any int the format could print, so it never truncates
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(millis));
  return text;
}

namespace {

// Seconds since the epoch of "YYYY-MM-DDTHH:MM:SS[.fff]Z", or NaN.
double epoch_seconds(const std::string& text) {
  std::tm t{};
  double seconds = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf", &t.tm_year, &t.tm_mon, &t.tm_mday,
                  &t.tm_hour, &t.tm_min, &seconds) != 6)
    return std::numeric_limits<double>::quiet_NaN();
  t.tm_year -= 1900;
  t.tm_mon -= 1;
  return static_cast<double>(timegm(&t)) + seconds;
}

}  // namespace

double seconds_between(const std::string& earlier, const std::string& later) {
  return epoch_seconds(later) - epoch_seconds(earlier);
}

}  // namespace tl::db
