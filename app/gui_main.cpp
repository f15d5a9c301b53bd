// tunnellab-gui: the window for running the tunnel (device, live channels, runs, calibration),
// on a screen or offscreen (a session recorded by the window with nobody looking at it).
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "common/error.hpp"
#include "common/version.hpp"
#include "session/rig.hpp"
#include "ui/windows/main_window.hpp"
#include "ui/windows/session_runner.hpp"

namespace {

bool has_arg(int argc, char** argv, std::initializer_list<const char*> names) {
  for (int i = 1; i < argc; ++i)
    for (const char* n : names)
      if (std::strcmp(argv[i], n) == 0) return true;
  return false;
}

// Offscreen, Qt reports two things that are true of every headless run and mean nothing to a
// lab user; everything else it says is passed on.
QtMessageHandler qt_handler = nullptr;
void quiet_offscreen_notes(QtMsgType type, const QMessageLogContext& context, const QString& m) {
  if (m.contains("propagateSizeHints") || m.startsWith("QStandardPaths: XDG_RUNTIME_DIR")) return;
  if (qt_handler)
    qt_handler(type, context, m);
  else
    std::fprintf(stderr, "%s\n", m.toLocal8Bit().constData());
}

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

}  // namespace

int main(int argc, char** argv) {
  // Qt needs its platform before the command line can be parsed: --offscreen (and --help or
  // --version, which need no window) choose it here, and without any display we say so in our
  // own words rather than Qt's plugin error.
  const bool offscreen = has_arg(argc, argv, {"--offscreen"});
  if (offscreen || has_arg(argc, argv, {"-h", "--help", "-v", "--version"})) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    qt_handler = qInstallMessageHandler(quiet_offscreen_notes);
  } else if (!env_set("QT_QPA_PLATFORM") && !env_set("DISPLAY") && !env_set("WAYLAND_DISPLAY")) {
    std::fprintf(stderr,
                 "tunnellab-gui: no display (neither DISPLAY nor WAYLAND_DISPLAY is set).\n"
                 "  On a desktop: start it there, or ssh -X.\n"
                 "  Without one: tunnellab-gui --offscreen --db F --record S.toml "
                 "[--screenshot out.png],\n"
                 "  or the command line: tunnellab record S.toml --db F.\n");
    return 2;
  }

  QApplication app(argc, argv);
  QApplication::setApplicationName("tunnellab-gui");
  QApplication::setApplicationVersion(tl::kVersion);

  QCommandLineParser cli;
  cli.setApplicationDescription(
      "TunnelLab: run the water tunnel — device, live load-cell channels, points and plots of "
      "the current run, the database and the balance calibration.");
  cli.addHelpOption();
  cli.addVersionOption();
  QCommandLineOption db(
      {"d", "db"}, "TunnelLab database to browse and follow; a --record session stores into it.",
      "FILE");
  QCommandLineOption device("device", "Device to preselect: mock or /dev/comediN.", "NAME", "mock");
  QCommandLineOption record("record",
                            "Run this session script (calibration, tare or run) into --db on "
                            "start; with --offscreen, quit when it ends (exit 0 complete, 1 "
                            "failed, 2 bad input, 3 stopped).",
                            "SCRIPT");
  QCommandLineOption off("offscreen", "No window on a screen: record with the window's logic.");
  QCommandLineOption shot("screenshot",
                          "After the session (or at once without one), write the window as a "
                          "PNG here; with --offscreen, then quit.",
                          "FILE.png");
  QCommandLineOption rig("rig",
                         "The lab's rig file: the point table shows speeds in its speed_unit "
                         "(default ft/s); a session shows its own script's rig's.",
                         "FILE");
  for (const auto* o : {&db, &device, &record, &off, &shot, &rig}) cli.addOption(*o);
  cli.process(app);

  const QString script = cli.value(record), screenshot = cli.value(shot);
  if (!script.isEmpty() && !cli.isSet(db)) {
    std::fprintf(stderr, "tunnellab-gui: --record needs --db FILE to store the session in.\n");
    return 2;
  }
  // Offscreen, nobody can answer "set the speed to 20 ft/s": a real tunnel needs the screen.
  if (offscreen && !script.isEmpty() && cli.value(device) != "mock") {
    std::fprintf(stderr,
                 "tunnellab-gui: a session on %s asks the operator at every step; offscreen "
                 "nobody can answer. Use the window, or `tunnellab record`, which asks in the "
                 "terminal.\n",
                 cli.value(device).toLocal8Bit().constData());
    return 2;
  }

  tl::ui::MainWindow::Options options;
  options.database = cli.value(db).toStdString();
  options.device = cli.value(device);
  tl::units::LabUnits lab;
  if (cli.isSet(rig)) {
    try {
      lab = tl::session::load_rig_file(cli.value(rig).toStdString()).rig.units;
    } catch (const tl::InputError& e) {
      std::fprintf(stderr, "tunnellab-gui: %s\n", e.what());
      return 2;
    }
  }
  tl::ui::MainWindow window(std::move(options));
  window.set_lab_units(lab);
  window.resize(1400, 900);
  window.show();

  auto finish = [&](int code) {
    if (!screenshot.isEmpty()) {
      if (window.grab().save(screenshot, "PNG")) {
        std::printf("wrote %s\n", screenshot.toLocal8Bit().constData());
      } else {
        std::fprintf(stderr, "tunnellab-gui: cannot write the screenshot %s\n",
                     screenshot.toLocal8Bit().constData());
        code = code == 0 ? 1 : code;
      }
    }
    if (offscreen) QApplication::exit(code);
  };

  if (!script.isEmpty()) {
    auto* runner = window.session_runner();
    QObject::connect(runner, &tl::ui::SessionRunner::message, [offscreen](const QString& m) {
      if (offscreen) std::printf("%s\n", m.toLocal8Bit().constData());
    });
    QObject::connect(runner, &tl::ui::SessionRunner::finished,
                     [&, offscreen](bool complete, qlonglong, QString, QString summary, QString) {
                       if (offscreen) std::printf("%s\n", summary.toLocal8Bit().constData());
                       // Let the run view take in the last point before the picture is taken.
                       QTimer::singleShot(300, [&, complete] { finish(complete ? 0 : 3); });
                     });
    QObject::connect(runner, &tl::ui::SessionRunner::failed, [&](const QString& m) {
      std::fprintf(stderr, "tunnellab-gui: %s\n", m.toLocal8Bit().constData());
      finish(runner->last_failure_was_bad_input() ? 2 : 1);
    });
    QTimer::singleShot(0, [&] {
      if (!window.run_session_script(script)) {
        std::fprintf(stderr, "tunnellab-gui: the session %s did not start: %s\n",
                     script.toLocal8Bit().constData(),
                     window.banner_text().toLocal8Bit().constData());
        finish(1);
      }
    });
  } else if (!screenshot.isEmpty()) {
    QTimer::singleShot(500, [&] { finish(0); });
  }
  return app.exec();
}
