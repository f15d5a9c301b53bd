// Reading and writing the load-case CSV, with errors that name the line and the column.
#include "calibration/cases_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/read_file.hpp"
#include "common/text_encoding.hpp"

namespace tl::calibration {
namespace {

constexpr std::array<std::string_view, 13> kColumns = {"case", "l1", "l2", "l3", "l4", "l5", "l6",
                                                       "fx",   "fy", "fz", "mx", "my", "mz"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

// "# units: force=N length=m" (either key may be omitted).
void parse_units_comment(std::string_view body, LoadUnits& units, const std::string& file,
                         int line) {
  std::string force = units.force, length = units.length;
  std::istringstream in{std::string(body)};
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos)
      throw InputError(file, line, "units",
                       "expected key=value (force=lb length=in), got '" + token + "'");
    const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
    if (key == "force")
      force = value;
    else if (key == "length")
      length = value;
    else
      throw InputError(file, line, "units", "unknown key '" + key + "' (expected force or length)");
  }
  units = make_load_units(force, length, file, line);
}

}  // namespace

CasesTable parse_cases_csv(std::string_view text, const std::string& file_name,
                           const LoadUnits& unstated) {
  // Spreadsheets save "CSV UTF-8" with a byte-order mark, invisible in the header's first name.
  text = without_bom(text);
  CasesTable table;
  table.units = unstated;
  std::array<int, 13> column_of{};  // kColumns index → field index
  bool have_header = false;
  std::set<std::string> names;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == text.npos ? text.npos : nl - pos);
    pos = nl == text.npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::string_view body = trim(line.substr(1));
      if (body.substr(0, 6) == "units:") {
        if (!table.cases.empty())
          throw InputError(file_name, line_no, "units", "must come before the first case");
        parse_units_comment(trim(body.substr(6)), table.units, file_name, line_no);
      }
      continue;
    }
    const auto fields = split(line);
    if (!have_header) {
      std::map<std::string, int> seen;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string name = lower(fields[i]);
        bool known = false;
        for (auto c : kColumns) known = known || c == name;
        if (!known)
          throw InputError(file_name, line_no, std::string(fields[i]),
                           "unknown column; expected case,l1,l2,l3,l4,l5,l6,fx,fy,fz,mx,my,mz");
        if (!seen.emplace(name, static_cast<int>(i)).second)
          throw InputError(file_name, line_no, name, "column appears twice");
      }
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        auto it = seen.find(std::string(kColumns[c]));
        if (it == seen.end())
          throw InputError(file_name, line_no, std::string(kColumns[c]),
                           "column is missing from the header");
        column_of[c] = it->second;
      }
      have_header = true;
      continue;
    }
    if (fields.size() != kColumns.size())
      throw InputError(
          file_name, line_no, "",
          "expected 13 comma-separated fields, found " + std::to_string(fields.size()));
    LoadCase lc;
    std::string_view name = fields[static_cast<std::size_t>(column_of[0])];
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    if (name.empty()) throw InputError(file_name, line_no, "case", "the case name is empty");
    lc.name = as_utf8(name);
    if (!names.insert(lc.name).second)
      throw InputError(file_name, line_no, "case", "case '" + lc.name + "' appears twice");
    for (std::size_t c = 1; c < kColumns.size(); ++c) {
      const std::string_view f = fields[static_cast<std::size_t>(column_of[c])];
      double v = 0.0;
      const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || res.ec != std::errc() || res.ptr != f.data() + f.size() || !std::isfinite(v))
        throw InputError(file_name, line_no, std::string(kColumns[c]),
                         "expected a finite number, got '" + std::string(f) + "'");
      if (c <= 6)
        lc.readings(static_cast<Eigen::Index>(c - 1)) = v;
      else
        lc.applied(static_cast<Eigen::Index>(c - 7)) = v;
    }
    table.cases.push_back(std::move(lc));
  }
  if (!have_header)
    throw InputError(file_name, 0, "header",
                     "no header line: expected case,l1,l2,l3,l4,l5,l6,fx,fy,fz,mx,my,mz");
  if (table.cases.empty()) throw InputError(file_name, 0, "", "the file has a header but no cases");
  return table;
}

CasesTable read_cases_csv(const std::filesystem::path& path, const LoadUnits& unstated) {
  return parse_cases_csv(read_file(path, "cannot open the cases file"), path.string(), unstated);
}

std::string format_cases_csv(const CasesTable& table) {
  std::ostringstream out;
  out << "# units: force=" << table.units.force << " length=" << table.units.length << "\n";
  out << "case,l1,l2,l3,l4,l5,l6,fx,fy,fz,mx,my,mz\n";
  for (const auto& c : table.cases) {
    out << c.name;
    for (int j = 0; j < 6; ++j) out << ',' << format_significant(c.readings(j), 17);
    for (int j = 0; j < 6; ++j) out << ',' << format_significant(c.applied(j), 17);
    out << '\n';
  }
  return out.str();
}

}  // namespace tl::calibration
