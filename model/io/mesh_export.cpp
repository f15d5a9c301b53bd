// VTK legacy and Tecplot FEPOINT writers, each through a temporary file renamed into place.
#include "model/io/mesh_export.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"

namespace tl::model {
namespace {

// Nine significant digits: a coordinate to well under a micrometre on a body of metres.
std::string fmt(double v) { return format_significant(v, 9); }

// Titles go inside quotes in both formats; keep them on one line and free of quotes.
std::string clean_title(std::string t) {
  for (char& ch : t) {
    if (ch == '"' || ch == '\n' || ch == '\r') ch = ' ';
  }
  return t.empty() ? std::string("TunnelLab mesh") : t.substr(0, 200);
}

}  // namespace

void write_vtk(const Mesh& mesh, const std::string& path, const std::string& title, double scale,
               const std::vector<CellScalars>& cells) {
  for (const CellScalars& c : cells) {
    if (c.values.size() != mesh.panels().size())
      throw InputError(path, 0, c.name, "needs one value per panel");
  }
  std::ostringstream out;
  out << "# vtk DataFile Version 3.0\n" << clean_title(title) << "\nASCII\nDATASET POLYDATA\n";
  const int n = mesh.size();
  out << "POINTS " << 4 * n << " double\n";
  for (const Panel& p : mesh.panels()) {
    for (const auto& c : p.corners) {
      out << fmt(c.x() * scale) << ' ' << fmt(c.y() * scale) << ' ' << fmt(c.z() * scale) << '\n';
    }
  }
  // A triangle panel is written as a triangle: ParaView then shades it without a zero-length
  // edge. Its coincident corner pair is dropped.
  long size = 0;
  for (const Panel& p : mesh.panels()) size += p.triangle ? 4 : 5;
  out << "POLYGONS " << n << ' ' << size << '\n';
  for (int i = 0; i < n; ++i) {
    const Panel& p = mesh.panel(i);
    if (!p.triangle) {
      out << "4 " << 4 * i << ' ' << 4 * i + 1 << ' ' << 4 * i + 2 << ' ' << 4 * i + 3 << '\n';
      continue;
    }
    out << '3';
    for (int j = 0; j < 4; ++j) {
      if (p.corners[j] == p.corners[(j + 1) % 4]) continue;  // drop one of the coincident pair
      out << ' ' << 4 * i + j;
    }
    out << '\n';
  }
  out << "CELL_DATA " << n << "\nNORMALS normal double\n";
  for (const Panel& p : mesh.panels()) {
    out << fmt(p.normal.x()) << ' ' << fmt(p.normal.y()) << ' ' << fmt(p.normal.z()) << '\n';
  }
  out << "SCALARS area double 1\nLOOKUP_TABLE default\n";
  for (const Panel& p : mesh.panels()) out << fmt(p.area * scale * scale) << '\n';
  for (const CellScalars& c : cells) {
    out << "SCALARS " << c.name << " double 1\nLOOKUP_TABLE default\n";
    for (double v : c.values) out << fmt(v) << '\n';
  }
  tl::write_file_atomically(path, out.str());
}

void write_tecplot(const Mesh& mesh, const std::string& path, const std::string& title,
                   double scale) {
  std::ostringstream out;
  const int n = mesh.size();
  out << "TITLE=\"" << clean_title(title) << "\"\n";
  out << "VARIABLES = X, Y, Z\n";
  out << "ZONE T=\"body\", N=" << 4 * n << ", E=" << n << ", F=FEPOINT, ET=QUADRILATERAL\n";
  for (const Panel& p : mesh.panels()) {
    for (const auto& c : p.corners) {
      out << ' ' << fmt(c.x() * scale) << ' ' << fmt(c.y() * scale) << ' ' << fmt(c.z() * scale)
          << '\n';
    }
  }
  for (int i = 0; i < n; ++i) {
    out << 4 * i + 1 << ' ' << 4 * i + 2 << ' ' << 4 * i + 3 << ' ' << 4 * i + 4 << '\n';
  }
  tl::write_file_atomically(path, out.str());
}

}  // namespace tl::model
