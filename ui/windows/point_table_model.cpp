// Formats the point rows for a QTableView: uncertainties to matching digits, units in headers.
#include "ui/windows/point_table_model.hpp"

#include <QBrush>
#include <QColor>
#include <cmath>

#include "common/number_format.hpp"

namespace tl::ui {

std::vector<PointRow> point_rows(const RunFigureInput& input) {
  std::vector<PointRow> rows;
  for (const auto& p : input.points) {
    PointRow r{p, std::nullopt, std::nullopt};
    for (const auto& q : input.predictions)
      // The same configuration: gap/D as stored (1e-9), pitch within the rig's setting tolerance.
      if (std::abs(q.gap_over_d - p.gap_over_d) <= 1e-9 &&
          std::abs(q.pitch_deg - p.pitch_deg) < kPitchToleranceDeg) {
        r.cs_pred = q.cs;
        r.cm_pred = q.cm;
      }
    rows.push_back(r);
  }
  return rows;
}

PointTableModel::PointTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PointTableModel::set_units(const units::LabUnits& lab) {
  if (lab == units_) return;
  units_ = lab;
  emit headerDataChanged(Qt::Horizontal, Speed, Speed);
  if (!rows_.empty()) emit dataChanged(index(0, Speed), index(rowCount() - 1, Speed));
}

void PointTableModel::set_rows(std::vector<PointRow> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

void PointTableModel::append_row(const PointRow& row) {
  const int n = static_cast<int>(rows_.size());
  beginInsertRows({}, n, n);
  rows_.push_back(row);
  endInsertRows();
}

int PointTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int PointTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant PointTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Cs:
        return "suction force coefficient ± standard uncertainty u";
      case Cm:
        return "pitch moment coefficient ± u; > 0 turns the bow away from the wall";
      case CsPred:
      case CmPred:
        return "potential-flow (BIEM) prediction at this gap/D and pitch";
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Number:
      return "point";
    case GapOverD:
      return "gap/D";
    case Pitch:
      return "pitch (°)";
    case Speed:
      return QString::fromStdString("U (" + units_.speed.name + ")");
    case Cs:
      return "Cs ± u";
    case Cm:
      return "Cm ± u";
    case CsPred:
      return "Cs predicted";
    case CmPred:
      return "Cm predicted";
    default:
      return {};
  }
}

QVariant PointTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const PointRow& r = rows_[static_cast<std::size_t>(index.row())];
  const RunPoint& p = r.point;
  if (role == Qt::TextAlignmentRole) return QVariant(int(Qt::AlignRight | Qt::AlignVCenter));
  if (role == Qt::ForegroundRole && (index.column() == CsPred || index.column() == CmPred))
    return QBrush(QColor(0x55, 0x55, 0x55));
  if (role != Qt::DisplayRole) return {};
  auto s = [](const std::string& t) { return QString::fromStdString(t); };
  auto pred = [&](const std::optional<double>& v, double u) {
    return v ? s(format_like(*v, u)) : s(kNoNumber);
  };
  switch (index.column()) {
    case Number:
      return p.number;
    case GapOverD:
      return s(format_significant_or_dash(p.gap_over_d, 3));
    case Pitch:
      return s(format_fixed(std::round(p.pitch_deg * 10.0) / 10.0 + 0.0, 1));
    case Speed:
      return s(format_fixed(units_.speed.from_si(p.speed_mps), 2));
    case Cs:
      return s(format_pm(p.cs, p.u_cs));
    case Cm:
      return s(format_pm(p.cm, p.u_cm));
    case CsPred:
      return pred(r.cs_pred, p.u_cs);
    case CmPred:
      return pred(r.cm_pred, p.u_cm);
    default:
      return {};
  }
}

}  // namespace tl::ui
