// Writing a panel mesh for viewers: VTK legacy (ParaView) and the thesis's Tecplot .geo.
#pragma once

#include <string>
#include <vector>

#include "model/geometry/mesh.hpp"

namespace tl::model {

// Both write to `path` through a temporary file renamed into place, so a failure never leaves
// a partial file; they throw tl::InputError naming the path when it cannot be written.
// Coordinates are written in metres times `scale` (e.g. 1/0.3048 for feet).

// VTK legacy ASCII POLYDATA: shared points, one polygon per panel (a triangle where two corners
// coincide), cell data: outward normal and area.
// `cells` adds named per-panel scalars (e.g. the BIEM's phi, speed, Cp) after the area; each
// must hold one value per panel (tl::InputError otherwise, nothing written).
struct CellScalars {
  std::string name;
  std::vector<double> values;
};
void write_vtk(const Mesh& mesh, const std::string& path, const std::string& title,
               double scale = 1.0, const std::vector<CellScalars>& cells = {});

// Tecplot ASCII as the thesis's VEHICLE wrote it: VARIABLES = X, Y, Z; one FEPOINT
// quadrilateral zone with 4 points per panel.
void write_tecplot(const Mesh& mesh, const std::string& path, const std::string& title,
                   double scale = 1.0);

}  // namespace tl::model
