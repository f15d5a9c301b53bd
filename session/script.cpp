// Parsing session scripts: every key checked, every error with its file, line and key.
#include "session/script.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "model/geometry/panel_count.hpp"
#include "common/read_file.hpp"

namespace tl::session {
namespace {

std::filesystem::path relative_to(const std::filesystem::path& script, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_absolute() ? path : script.parent_path() / path;
}

StoredRef parse_ref(TomlTable& t, const char* key, bool none_allowed,
                    const std::filesystem::path* script = nullptr) {
  StoredRef ref;
  ref.line = t.line(key);
  ref.field = t.field(key);
  t.allow({key});  // known even when absent: the list of expected keys names it
  if (!t.has(key)) return ref;
  if (!t.is_string(key)) {
    const auto id = t.required<std::int64_t>(key);
    if (id <= 0) t.fail(key, "expected a stored id (a positive whole number) or \"latest\"");
    ref.kind = StoredRef::Kind::Id;
    ref.id = id;
    return ref;
  }
  const std::string s = t.required<std::string>(key);
  if (s == "latest") return ref;
  if (none_allowed && s == "none") {
    ref.kind = StoredRef::Kind::None;
    return ref;
  }
  if (script && s.size() > 5 && s.substr(s.size() - 5) == ".json") {
    ref.kind = StoredRef::Kind::File;
    ref.file = relative_to(*script, s);
    return ref;
  }
  t.fail(key, std::string("expected \"latest\"") + (none_allowed ? ", \"none\"" : "") +
                  (script ? ", a calibration file (.json)" : "") + " or a stored id, found \"" + s +
                  "\"");
}

double positive_speed(TomlTable& t, const char* key, double value, const RigConfig& rig) {
  if (!(value > 0)) t.fail(key, "a tunnel speed must be positive");
  return rig.units.speed.in_si(value);
}

PointPlan parse_point(TomlTable& p, const RigConfig& rig, std::optional<double> default_speed) {
  PointPlan plan;
  plan.line = p.line();
  // The model's position as the rig sets it (its height, the axis above the wall at the pivot)
  // or as the thesis plots it (gap/D): one of them.
  const auto height_m = p.optional<double>("height_m");
  const auto height_in = p.optional<double>("height_in");
  const bool has_gap = p.has("gap_over_d");
  if (static_cast<int>(has_gap) + static_cast<int>(height_m.has_value()) +
          static_cast<int>(height_in.has_value()) !=
      1)
    p.fail(has_gap    ? "gap_over_d"
           : height_m ? "height_m"
                      : "height_in",
           has_gap || height_m || height_in
               ? "give one of gap_over_d, height_m and height_in, not several"
               : "missing: give gap_over_d, or the model's height (height_m or height_in)");
  if (has_gap) {
    plan.gap_over_d = p.required<double>("gap_over_d");
    if (!(plan.gap_over_d > 0))
      p.fail("gap_over_d", "must be positive: the body may not touch the wall");
  } else {
    const char* key = height_m ? "height_m" : "height_in";
    plan.height_m = height_m ? *height_m : *height_in * units::kInch;
    if (!(*plan.height_m > 0)) p.fail(key, "must be positive: the wall is below the model");
  }
  plan.pitch_deg = p.get_or("pitch_deg", 0.0);
  if (std::abs(plan.pitch_deg) > 45)
    p.fail("pitch_deg", "expected a pitch angle within ±45 degrees");
  if (auto s = p.optional<double>("speed")) plan.speed = positive_speed(p, "speed", *s, rig);
  if (auto r = p.optional<double>("rpm")) {
    if (!rig.tunnel)
      p.fail("rpm", "an RPM needs the rig's tunnel calibration ([rig.tunnel] per_rpm)");
    if (!(*r > 0)) p.fail("rpm", "must be positive");
    // The speed the tunnel will run at: an offset below zero or a huge RPM would give the point
    // a speed no reduction can use, found only when the session reaches it.
    const double u = rig.tunnel->speed(*r);
    if (!(std::isfinite(u) && u > 0))
      p.fail("rpm", "the rig's tunnel calibration ([rig.tunnel]) gives " +
                        short_number(rig.units.speed.from_si(u)) + " " + rig.units.speed.name +
                        " at this RPM; expected a positive speed");
    plan.rpm = *r;
  }
  if (plan.speed && plan.rpm) p.fail("rpm", "give either speed or rpm, not both");
  if (!plan.speed && !plan.rpm) plan.speed = default_speed;
  if (!plan.speed && !plan.rpm)
    p.fail("speed", "missing: give speed or rpm here or a default speed in [run]");
  plan.manometer_h = p.optional<double>("manometer_h");
  p.finish();
  return plan;
}

// [session]: what every script has.
void parse_header(TomlTable& s, SessionHeader& h) {
  const std::string kind = s.required<std::string>("kind");
  if (kind == "calibration")
    h.kind = SessionKind::Calibration;
  else if (kind == "tare")
    h.kind = SessionKind::Tare;
  else if (kind == "run")
    h.kind = SessionKind::Run;
  else
    s.fail("kind", "expected \"calibration\", \"tare\" or \"run\", found \"" + kind + "\"");
  h.operator_name = s.get_or<std::string>("operator", "");
  h.notes = s.get_or<std::string>("notes", "");
  h.device = s.get_or<std::string>("device", h.device);
  h.interactive = s.get_or("interactive", false);
  const auto samples = s.get_or<std::int64_t>("samples", 500);
  if (samples < 2 || samples > 10'000'000)
    s.fail("samples", "expected 2 to 10,000,000 scans per point");
  h.samples = static_cast<std::size_t>(samples);
  h.rate_hz = s.get_or("rate_hz", h.rate_hz);
  if (!(h.rate_hz > 0 && h.rate_hz <= 1e6))
    s.fail("rate_hz", "expected a scan rate in Hz, 0 to 1e6");
}

// The rig: inline [rig], or a rig file named in [session] rig = "...", not both.
void parse_rig_of(TomlTable& top, TomlTable& s, const std::filesystem::path& file,
                  SessionHeader& h) {
  std::optional<TomlTable> rig_table = top.table("rig");
  if (auto rig_file = s.optional<std::string>("rig")) {
    if (rig_table) s.fail("rig", "the rig is given twice: here and in a [rig] table");
    const auto path = relative_to(file, *rig_file);
    if (!read_file_if_readable(path)) s.fail("rig", "cannot read the rig file " + path.string());
    RigFile rig = load_rig_file(path);
    h.rig = std::move(rig.rig);
    h.mock = std::move(rig.mock);
  } else if (rig_table) {
    auto mock_table = rig_table->table("mock");
    h.rig = parse_rig(*rig_table);
    h.mock = parse_mock(mock_table, h.rig);
  } else {
    h.mock = parse_mock(std::nullopt, h.rig);
  }
}

CalibrationScript parse_calibration(TomlTable& top, const TomlTable& s,
                                    const std::filesystem::path& file) {
  const std::string name = file.string();
  auto c = top.table("calibration");
  if (!c)
    throw InputError(name, s.line(), "calibration",
                     "missing: a calibration session needs a [calibration] table");
  CalibrationScript body;
  body.schedule = relative_to(file, c->required<std::string>("schedule"));
  body.schedule_line = c->line("schedule");
  body.name = c->get_or<std::string>("name", body.schedule.stem().string());
  if (auto out = c->optional<std::string>("out")) body.out = relative_to(file, *out);
  c->finish();
  return body;
}

TareScript parse_tare(TomlTable& top, const TomlTable& s, const std::filesystem::path& file,
                      const RigConfig& rig) {
  const std::string name = file.string();
  auto t = top.table("tare");
  if (!t)
    throw InputError(name, s.line(), "tare", "missing: a tare session needs a [tare] table");
  TareScript body;
  auto speeds = t->numbers("speeds");
  if (!speeds || speeds->size() < 3)
    t->fail("speeds", "expected a list of at least 3 tunnel speeds for the quadratic fit");
  for (double v : *speeds) body.speeds.push_back(positive_speed(*t, "speeds", v, rig));
  t->finish();
  return body;
}

RunScript parse_run(TomlTable& top, const TomlTable& s, const std::filesystem::path& file,
                    const RigConfig& rig) {
  const std::string name = file.string();
  auto r = top.table("run");
  if (!r)
    throw InputError(name, s.line(), "run", "missing: a measurement run needs a [run] table");
  RunScript body;
  body.vehicle = relative_to(file, r->required<std::string>("vehicle"));
  body.vehicle_line = r->line("vehicle");
  body.calibration = parse_ref(*r, "calibration", false, &file);
  body.deflection_fit = parse_ref(*r, "deflection_fit", true);
  if (auto p = r->optional<std::string>("panels")) {
    const auto count =
        model::parse_panel_count(*p, name, r->line("panels"), r->field("panels"));
    body.panels_nt = count.around;
    body.panels_nx = count.along;
  }
  if (auto a = r->optional<std::string>("accuracy")) {
    body.accuracy_source = {name, r->line("accuracy"), r->field("accuracy")};
    body.accuracy = model::parse_accuracy(*a, body.accuracy_source);
  }
  body.manometer_h0 = r->optional<double>("manometer_h0");
  body.prediction_curve = r->get_or<int>("prediction_curve", body.prediction_curve);
  if (body.prediction_curve < 0 || body.prediction_curve > 200)
    r->fail("prediction_curve",
            "expected a number of predictions per pitch angle from 0 (none) to 200");
  std::optional<double> speed;
  if (auto v = r->optional<double>("speed")) speed = positive_speed(*r, "speed", *v, rig);
  // A grid (gap_over_d × pitch_deg, pitch by pitch), explicit [[run.point]]s, or both.
  auto gaps = r->numbers("gap_over_d");
  auto pitches = r->numbers("pitch_deg");
  if (gaps || pitches) {
    if (!gaps) r->fail("gap_over_d", "missing: pitch_deg is given, so give the gaps too");
    if (!speed) r->fail("speed", "missing: a grid of points needs a speed");
    for (double pitch : pitches ? *pitches : std::vector<double>{0.0})
      for (double g : *gaps) {
        if (!(g > 0)) r->fail("gap_over_d", "every gap/D must be positive");
        if (std::abs(pitch) > 45)
          r->fail("pitch_deg", "expected pitch angles within ±45 degrees");
        body.points.push_back(
            {g, std::nullopt, pitch, speed, std::nullopt, std::nullopt, r->line("gap_over_d")});
      }
  }
  for (auto& p : r->tables("point")) body.points.push_back(parse_point(p, rig, speed));
  if (body.points.empty())
    r->fail("gap_over_d",
            "missing: a run needs points (gap_over_d and pitch_deg, or [[run.point]])");
  r->finish();
  return body;
}

}  // namespace

SessionScript parse_session_script(const std::string& text, const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::table doc = parse_toml(text, name);
  TomlTable top(doc, name, "");
  SessionScript script;
  SessionHeader& h = script.header;
  h.file = name;

  auto s = top.table("session");
  if (!s) throw InputError(name, 1, "session", "missing: a script starts with a [session] table");
  parse_header(*s, h);
  parse_rig_of(top, *s, file, h);
  s->finish();

  switch (h.kind) {
    case SessionKind::Calibration:
      script.body = parse_calibration(top, *s, file);
      break;
    case SessionKind::Tare:
      script.body = parse_tare(top, *s, file, h.rig);
      break;
    case SessionKind::Run:
      script.body = parse_run(top, *s, file, h.rig);
      break;
  }
  top.finish();
  return script;
}

SessionScript load_session_script(const std::filesystem::path& file) {
  const std::string text = read_file(file, "cannot read the session script");
  if (text.find('\0') != std::string::npos)
    throw InputError(file.string(), 0, "", "is a binary file, not a TOML session script");
  SessionScript script = parse_session_script(text, file);
  // The files it names must be there now, not when the session reaches them: the message then
  // names the script's line and key, and nothing has been started or stored.
  auto must_exist = [&](const std::filesystem::path& p, int line, const char* field) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      throw InputError(
          file.string(), line, field,
          (std::filesystem::exists(p, ec) ? "is not a file: " : "no such file: ") + p.string());
  };
  if (const auto* c = std::get_if<CalibrationScript>(&script.body))
    must_exist(c->schedule, c->schedule_line, "calibration.schedule");
  if (const auto* r = std::get_if<RunScript>(&script.body)) {
    must_exist(r->vehicle, r->vehicle_line, "run.vehicle");
    if (r->calibration.kind == StoredRef::Kind::File)
      must_exist(r->calibration.file, r->calibration.line, "run.calibration");
  }
  return script;
}

}  // namespace tl::session
