// Parsing "NTxNX".
#include "model/geometry/panel_count.hpp"

#include <charconv>
#include <string_view>

#include "common/error.hpp"

namespace tl::model {

PanelCount parse_panel_count(const std::string& text, const std::string& file, int line,
                             const std::string& field) {
  std::string_view all(text);
  std::size_t sep = all.find_first_of("xX"), sep_len = 1;
  if (sep == std::string_view::npos) {
    sep = all.find("\u00d7");  // ×, two bytes in UTF-8
    sep_len = 2;
  }
  auto whole = [](std::string_view s, int& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  PanelCount p;
  if (sep == std::string_view::npos || !whole(all.substr(0, sep), p.around) ||
      !whole(all.substr(sep + sep_len), p.along))
    throw InputError(file, line, field,
                     "expected NTxNX (panels around x along), e.g. 15x60, found '" + text + "'");
  if (p.around <= 0 || p.along <= 0)
    throw InputError(file, line, field, "panel counts must be positive, found '" + text + "'");
  return p;
}

}  // namespace tl::model
