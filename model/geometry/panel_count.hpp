// The panel count "NTxNX" (panels around x along) as a person types it on a command line or in a file.
#pragma once

#include <string>

namespace tl::model {

struct PanelCount {
  int around = 0;  // NT
  int along = 0;   // NX
};

// "15x60", "15X60" or "15×60". Anything else, or a count that is not a positive whole number,
// is refused with a tl::InputError naming the file, line and field; the limits of a mesh
// (NT >= 3, ...) are checked later by model::validate.
PanelCount parse_panel_count(const std::string& text, const std::string& file = {}, int line = 0,
                             const std::string& field = "--panels");

}  // namespace tl::model
