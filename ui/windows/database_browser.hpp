// The database browser: the runs of a TunnelLab database, and the points and plots of one.
#pragma once

#include <QWidget>
#include <filesystem>

class QLabel;
class QTableWidget;

namespace tl::ui {

class RunView;

class DatabaseBrowser : public QWidget {
  Q_OBJECT
 public:
  explicit DatabaseBrowser(QWidget* parent = nullptr);

  // Opens read-only (never migrates or locks out a recorder); errors become the message.
  bool open_database(const std::filesystem::path& path);
  const std::filesystem::path& database() const { return path_; }
  void refresh();
  void select_run(long long run_id);

  QTableWidget* runs_table() const { return runs_; }
  RunView* run_view() const { return view_; }
  QString message() const;

 signals:
  void run_selected(long long run_id);
  void error(const QString& message);

 private:
  std::filesystem::path path_;
  QLabel* title_;
  QTableWidget* runs_;
  RunView* view_;
};

}  // namespace tl::ui
