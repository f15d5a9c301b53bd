// The thesis's .inp vehicle file (§3.2, Appendix E INPUTVEHICLE), read as its Fortran READs did.
#include "model/io/inp_reader.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "model/io/list_directed.hpp"
#include "model/geometry/panelizer.hpp"
#include "common/read_file.hpp"
#include "common/text_encoding.hpp"

namespace tl::model {
namespace {

std::string indexed(const char* name, int i) {
  std::string s = name;  // appended: GCC 12 mis-warns (-Wrestrict) on "literal" + string&&
  s += '(';
  s += std::to_string(i);
  s += ')';
  return s;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\f\v");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\f\v");
  return s.substr(b, e - b + 1);
}

EndCondition end_condition(int code, double slope_deg) {
  switch (code) {
    case 0:
      return EndCondition::natural();
    case 1:
      return EndCondition::extrapolated();
    case 2:
      return EndCondition::slope(slope_deg);
    default:
      return EndCondition::vertical();
  }
}

}  // namespace

std::string read_text_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, 0, "", "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, 0, "", "is a folder, not a file");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes) {
    throw InputError(path, 0, "",
                     "is " + std::to_string(size) + " bytes; a vehicle file is at most " +
                         std::to_string(kMaxInputFileBytes) + " bytes (is it the right file?)");
  }
  const std::string text = read_file(path, "cannot be opened for reading", kMaxInputFileBytes);
  const auto nul = text.find('\0');
  if (nul != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + nul, '\n'));
    throw InputError(path, line, "",
                     "is a binary file (it holds NUL bytes), not a text vehicle file");
  }
  return text;
}

Vehicle parse_inp(std::string_view text, const std::string& file, const InpUnits& units) {
  const auto unit = tl::units::length_unit(units.length_unit);
  if (!unit) {
    throw InputError(file, 0, "length unit",
                     "'" + units.length_unit + "' is not one of m, ft, in, cm, mm");
  }
  double density_factor = 0.0;
  if (units.density_unit == "slug/ft3") {
    density_factor = tl::units::kSlugPerCubicFoot;
  } else if (units.density_unit == "kg/m3") {
    density_factor = 1.0;
  } else {
    throw InputError(file, 0, "density unit",
                     "'" + units.density_unit + "' is not slug/ft3 or kg/m3");
  }
  bool blank = true;
  for (char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c))) {
      blank = false;
      break;
    }
  }
  if (blank) {
    throw InputError(file, 0, "", "the file is empty; expected a panelizer input file (§3.2)");
  }
  if (text.find('\0') != std::string_view::npos) {
    throw InputError(file, 0, "", "is a binary file (it holds NUL bytes), not a text vehicle file");
  }

  text = without_bom(text);
  ListDirectedReader rd(text, file);
  auto fail = [&](int line, const std::string& field, const std::string& what) {
    throw InputError(file, line, field, what);
  };
  // Fortran ignores the rest of a record's last line; numbers there (before any comment) are
  // values the file meant to give, most often a decimal comma ("12,4" reads as 12 and 4).
  auto end_record = [&](const char* fields) {
    if (const int extra = rd.numbers_left_on_line(); extra > 0)
      fail(rd.line(), fields,
           "the line holds " + std::to_string(extra) + " more number(s) than " + fields +
               ": is a decimal comma in it? Fortran reads ',' as a separator between values "
               "(write 12.4, not 12,4)");
    rd.next_record();
  };
  const double u = *unit;
  Vehicle v;
  v.source = file;
  v.length_unit = units.length_unit;
  v.unit_to_m = u;
  v.name = as_utf8(trim(rd.read_line()));
  if (v.name.empty()) v.name = as_utf8(std::filesystem::path(file).stem().string());

  // READ KN, NT, NX, KODE, H, RHO, NPITCH, PITCH
  rd.next_record();
  const int kn = rd.read_int("KN");
  const int kn_line = rd.line();
  if (kn < 3) fail(kn_line, "KN", "must be at least 3 offsets, got " + std::to_string(kn));
  // Far more stations than any outline needs; the cap keeps a corrupt KN from reading forever.
  if (kn > 100000) fail(kn_line, "KN", "must be at most 100000, got " + std::to_string(kn));
  v.nt = rd.read_int("NT");
  const int nt_line = rd.line();
  if (v.nt < 3) {
    fail(rd.line(), "NT", "panels around must be at least 3, got " + std::to_string(v.nt));
  }
  if (v.nt > kMaxPanelsAround) {
    fail(rd.line(), "NT", "panels around must be at most " + std::to_string(kMaxPanelsAround));
  }
  v.nx = rd.read_int("NX");
  if (v.nx < 2) {
    fail(rd.line(), "NX", "panels along must be at least 2, got " + std::to_string(v.nx));
  }
  if (v.nx > kMaxPanelsAlong) {
    fail(rd.line(), "NX", "panels along must be at most " + std::to_string(kMaxPanelsAlong));
  }
  if (static_cast<long>(v.nt) * v.nx > kMaxPanels) {
    fail(rd.line(), "NX",
         "NT x NX = " + std::to_string(static_cast<long>(v.nt) * v.nx) + " panels is more than " +
             std::to_string(kMaxPanels));
  }
  const int kode = rd.read_int("KODE");
  if (kode != 0 && kode != 1) {
    fail(rd.line(), "KODE",
         "must be 0 (no wall) or 1 (a wall H below the axis), got " + std::to_string(kode));
  }
  const double h = rd.read_real("H");
  const int h_line = rd.line();
  const double rho = rd.read_real("RHO");
  if (!(rho > 0.0))
    fail(rd.line(), "RHO", "the density must be positive, got " + short_number(rho));
  const int npitch = rd.read_int("NPITCH");
  if (npitch != 0 && npitch != 1) {
    fail(rd.line(), "NPITCH",
         "must be 0 (no pitch) or 1 (pitch PITCH degrees), got " + std::to_string(npitch));
  }
  const double pitch = rd.read_real("PITCH");
  if (npitch == 1 && !(std::abs(pitch) < 90.0)) {
    fail(rd.line(), "PITCH",
         "must lie strictly between -90 and 90 degrees, got " + short_number(pitch));
  }
  if (kode == 1) {
    if (!(h > 0.0)) fail(h_line, "H", "the wall height must be positive, got " + short_number(h));
    v.placement.wall_height = h * u;
  }
  v.placement.pitch = npitch == 1 ? pitch * std::numbers::pi / 180.0 : 0.0;
  v.density = rho * density_factor;

  // READ ICODE, ECCENTRICITY
  end_record("KN NT NX KODE H RHO NPITCH PITCH");
  const int icode = rd.read_int("ICODE");
  if (icode != 0 && icode != 1) {
    fail(rd.line(), "ICODE",
         "must be 0 (circular) or 1 (elliptic, a/b = ECCENTRICITY, a vertical), got " +
             std::to_string(icode));
  }
  const double ecc = rd.read_real("ECCENTRICITY");
  if (icode == 1) {
    if (!(ecc >= 0.1 && ecc <= 10.0)) {
      fail(rd.line(), "ECCENTRICITY",
           "the axis ratio a/b must lie between 0.1 and 10, got " + short_number(ecc));
    }
    // a/b = 1 is the circle (the thesis's own sample says ICODE = 1, ECC = 1.).
    if (ecc != 1.0) {
      v.section = Section::elliptic;
      v.axis_ratio = ecc;
      std::string why;
      if (section_angles(ecc, v.nt, &why).empty()) fail(nt_line, "NT", why);
    }
  }

  // READ VX, VY, VZ and CX, CY, CZ
  end_record("ICODE ECCENTRICITY");
  Eigen::Vector3d vel;
  vel.x() = rd.read_real("VX");
  vel.y() = rd.read_real("VY");
  vel.z() = rd.read_real("VZ");
  const int vel_line = rd.line();
  v.velocity = vel * u;
  v.velocity_line = vel_line;
  // A negative VX is the thesis's body moving bow first; only |V| = 0 has no stream at all.
  if (!std::isfinite(v.velocity->norm()) || !(v.velocity->norm() > 0.0)) {
    fail(vel_line, "VX VY VZ",
         "the onset speed |V| must be a positive finite number, got (" + short_number(vel.x()) +
             ", " + short_number(vel.y()) + ", " + short_number(vel.z()) + ")");
  }
  if (kode == 1 && vel.z() != 0.0) {
    fail(vel_line, "VZ",
         "must be 0 with a wall (KODE = 1): the wall images hold only for a stream parallel to "
         "the wall, got VZ = " +
             short_number(vel.z()));
  }
  end_record("VX VY VZ");
  v.pivot.x() = rd.read_real("CX") * u;
  v.pivot.y() = rd.read_real("CY") * u;
  v.pivot.z() = rd.read_real("CZ") * u;
  v.pivot_line = rd.line();

  // READ NCL, NCR, (X(J), J=1,KN), (R(J), J=1,KN), ESL, ESR
  end_record("CX CY CZ");
  int ends[2];
  const char* end_names[2] = {"NCL", "NCR"};
  for (int e = 0; e < 2; ++e) {
    ends[e] = rd.read_int(end_names[e]);
    if (ends[e] != 0 && ends[e] != 1 && ends[e] != 2 && ends[e] != 4) {
      fail(rd.line(), end_names[e],
           "must be 0 (natural), 1 (extrapolated curvature), 2 (slope ESL/ESR) or 4 (vertical), "
           "got " +
               std::to_string(ends[e]));
    }
  }
  std::vector<double> x, r;
  std::vector<int> x_line, r_line;
  for (int j = 1; j <= kn; ++j) {
    const std::string field = indexed("X", j);
    x.push_back(rd.read_real(field));
    x_line.push_back(rd.line());
    if (j > 1 && !(x[j - 1] > x[j - 2])) {
      fail(rd.line(), field,
           "stations must increase from the bow: " + short_number(x[j - 1]) + " follows " +
               short_number(x[j - 2]) + " (if KN = " + std::to_string(kn) +
               " is more than the stations given, R values are being read as X)");
    }
  }
  for (int j = 1; j <= kn; ++j) {
    const std::string field = indexed("R", j);
    r.push_back(rd.read_real(field));
    r_line.push_back(rd.line());
    if (r.back() < 0.0)
      fail(rd.line(), field, "a radius cannot be negative, got " + short_number(r.back()));
  }
  const double esl = rd.read_real("ESL");
  const double esr = rd.read_real("ESR");
  const int last_line = rd.line();
  if (r.front() != 0.0) {
    fail(r_line.front(), "R(1)",
         "must be 0: the body closes at the bow (got " + short_number(r.front()) +
             "; if KN = " + std::to_string(kn) +
             " is less than the stations given, X values are "
             "being read as R)");
  }
  if (r.back() != 0.0) {
    fail(r_line.back(), indexed("R", kn),
         "must be 0: the body closes at the stern (got " + short_number(r.back()) +
             "; check KN = " + std::to_string(kn) + " against the number of stations)");
  }
  // Fortran ignores what follows on the last line; but more numbers after it mean that KN is
  // smaller than the list, which would silently drop stations.
  if (const auto extra = rd.numbers_left(); extra.count > 0) {
    fail(extra.first_line, "KN",
         std::to_string(extra.count) + " more number(s) follow ESR: KN = " + std::to_string(kn) +
             " does not match the stations given (the list must hold KN x values, KN radii, ESL, "
             "ESR)");
  }
  if (ends[0] == 2 && !(std::abs(esl) < 90.0)) {
    fail(last_line, "ESL",
         "the bow slope must lie strictly between -90 and 90 degrees (use NCL = 4)");
  }
  if (ends[1] == 2 && !(std::abs(esr) < 90.0)) {
    fail(last_line, "ESR",
         "the stern slope must lie strictly between -90 and 90 degrees (use NCR = 4)");
  }
  for (auto& xi : x) xi *= u;
  for (auto& ri : r) ri *= u;
  v.shape =
      Offsets{std::move(x), std::move(r), end_condition(ends[0], esl), end_condition(ends[1], esr)};
  validate(v);  // the spline's own checks (e.g. 4 offsets for an extrapolated end)
  return v;
}

Vehicle read_inp(const std::string& path, const InpUnits& units) {
  return parse_inp(read_text_file(path), path, units);
}

}  // namespace tl::model
