// VTK and Tecplot export: the files hold every panel, read back to the same corners, and a
// failed write leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "common/error.hpp"
#include "tests/model/geometry_test_util.hpp"
#include "model/io/mesh_export.hpp"
#include "model/geometry/panelizer.hpp"
#include "tests/support/command.hpp"

using namespace tl::model;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("tl_export_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) { return tl::test::file_text(p); }

}  // namespace

TEST(MeshExport, VtkHoldsEveryPanelWithTrianglesAtThePoles) {
  const Mesh m = panelize(tl::model::testing::spheroid(6, 1, 8, 6));
  const fs::path dir = temp_dir();
  const fs::path f = dir / "s.vtk";
  write_vtk(m, f.string(), "spheroid", 1.0);
  std::istringstream in(slurp(f));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# vtk DataFile Version 3.0");
  std::string word;
  int points = 0, polygons = 0, size = 0;
  while (in >> word) {
    if (word == "POINTS") {
      in >> points >> word;
      for (int i = 0; i < points; ++i) {
        Eigen::Vector3d p;
        in >> p.x() >> p.y() >> p.z();
        EXPECT_LT((p - m.panel(i / 4).corners[i % 4]).norm(), 1e-8) << i;  // %.9g
      }
    }
    if (word == "POLYGONS") {
      in >> polygons >> size;
      int tri = 0, quad = 0;
      for (int i = 0; i < polygons; ++i) {
        int n = 0;
        in >> n;
        (n == 3 ? tri : quad)++;
        for (int j = 0, idx = 0; j < n; ++j) in >> idx;
      }
      EXPECT_EQ(tri, 2 * m.nt());
      EXPECT_EQ(quad, m.size() - 2 * m.nt());
    }
  }
  EXPECT_EQ(points, 4 * m.size());
  EXPECT_EQ(polygons, m.size());
  EXPECT_EQ(size, 5 * m.size() - 2 * m.nt());
  fs::remove_all(dir);
}

TEST(MeshExport, TecplotIsOneFepointQuadrilateralZoneInTheRequestedUnit) {
  const Mesh m = panelize(tl::model::testing::spheroid(6, 1, 5, 4));
  const fs::path dir = temp_dir();
  const fs::path f = dir / "s.geo";
  write_tecplot(m, f.string(), "spheroid \"quoted\"", 1.0 / 0.3048);
  std::istringstream in(slurp(f));
  std::string title, vars, zone;
  std::getline(in, title);
  std::getline(in, vars);
  std::getline(in, zone);
  EXPECT_EQ(title.find('"', 7), title.size() - 1);  // the inner quotes were removed
  EXPECT_EQ(vars, "VARIABLES = X, Y, Z");
  EXPECT_NE(zone.find("N=80, E=20, F=FEPOINT, ET=QUADRILATERAL"), std::string::npos) << zone;
  for (int i = 0; i < 80; ++i) {
    Eigen::Vector3d p;
    in >> p.x() >> p.y() >> p.z();
    // Nine significant digits: half a unit in the ninth digit of each coordinate, at most
    // 5e-9 |c| each, so 1e-8 (1 + |c|) with room for the unit's conversion.
    const Eigen::Vector3d& c = m.panel(i / 4).corners[i % 4];
    EXPECT_LT((p * 0.3048 - c).norm(), 1e-8 * (1.0 + c.norm()));
  }
  for (int e = 0; e < 20; ++e) {
    for (int j = 1; j <= 4; ++j) {
      int idx = 0;
      in >> idx;
      EXPECT_EQ(idx, 4 * e + j);
    }
  }
  fs::remove_all(dir);
}

TEST(MeshExport, FailedWriteLeavesNoFileAndKeepsAnExistingOne) {
  const Mesh m = panelize(tl::model::testing::spheroid(6, 1, 5, 4));
  EXPECT_THROW(write_vtk(m, "/nonexistent-folder/x.vtk", "t"), tl::InputError);
  EXPECT_FALSE(fs::exists("/nonexistent-folder/x.vtk"));
  const fs::path dir = temp_dir();
  // A target that cannot be replaced (a non-empty folder of that name): the write fails,
  // the folder and its content survive, and no temporary file is left beside it.
  fs::create_directories(dir / "taken.vtk");
  { std::ofstream(dir / "taken.vtk" / "keep") << "keep"; }
  EXPECT_THROW(write_vtk(m, (dir / "taken.vtk").string(), "t"), tl::InputError);
  EXPECT_TRUE(fs::exists(dir / "taken.vtk" / "keep"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}
