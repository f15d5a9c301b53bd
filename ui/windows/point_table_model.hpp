// The table of a run's points: number, configuration, coefficients ± u and the prediction.
#pragma once

#include <QAbstractTableModel>
#include <optional>
#include <vector>

#include "common/units.hpp"
#include "ui/figures/run_figures.hpp"

namespace tl::ui {

struct PointRow {
  RunPoint point;
  std::optional<double> cs_pred, cm_pred;
};

// Rows pair each measured point with the prediction stored at its (gap/D, pitch), if any.
std::vector<PointRow> point_rows(const RunFigureInput& input);

class PointTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Number, GapOverD, Pitch, Speed, Cs, Cm, CsPred, CmPred, ColumnCount };

  explicit PointTableModel(QObject* parent = nullptr);

  // The lab's units for the speed column (its header names the unit); the thesis's by default.
  void set_units(const units::LabUnits& lab);
  const units::LabUnits& units() const { return units_; }
  void set_rows(std::vector<PointRow> rows);
  void append_row(const PointRow& row);
  const std::vector<PointRow>& rows() const { return rows_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

 private:
  std::vector<PointRow> rows_;
  units::LabUnits units_;
};

}  // namespace tl::ui
