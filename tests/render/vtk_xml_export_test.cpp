// VTK XML export: the .vtp reads back with VTK's own reader and holds every array; the .pvd
// lists the frames in order; bad input fails clearly.
#include <catch2/catch.hpp>

#include <stdexcept>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "render/vtk_xml_export.h"
#include "tests/render/pixel_checks.h"

using namespace grainflow::render;

TEST_CASE("write_vtp round-trips points, velocity, radius and scalars", "[render][vtk]") {
  grainflow::Frame f;
  f.dimension = 2;
  f.box = {4.0, 4.0, 1.0};
  f.diameter = 1.0;
  f.positions = {0.5, 0.5, 1.5, 2.5, 3.0, 3.5};
  f.velocities = {1.0, -1.0, 0.5, 0.0, -2.0, 0.25};
  write_vtp(f, {{"cluster_id", {-1.0, 0.0, 0.0}}, {"density", {0.1, 0.2, 0.3}}}, "export_0.vtp");

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName("export_0.vtp");
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  REQUIRE(data->GetNumberOfPoints() == 3);
  CHECK(data->GetNumberOfVerts() == 3);
  double p[3];
  data->GetPoint(1, p);
  CHECK(p[0] == Approx(1.5));
  CHECK(p[1] == Approx(2.5));
  CHECK(p[2] == Approx(0.0));
  vtkDataArray* v = data->GetPointData()->GetArray("velocity");
  REQUIRE(v != nullptr);
  CHECK(v->GetNumberOfComponents() == 3);
  CHECK(v->GetComponent(2, 0) == Approx(-2.0));
  CHECK(v->GetComponent(2, 1) == Approx(0.25));
  vtkDataArray* r = data->GetPointData()->GetArray("radius");
  REQUIRE(r != nullptr);
  CHECK(r->GetComponent(0, 0) == Approx(0.5));
  vtkDataArray* c = data->GetPointData()->GetArray("cluster_id");
  REQUIRE(c != nullptr);
  CHECK(c->GetComponent(0, 0) == Approx(-1.0));
  CHECK(data->GetPointData()->GetArray("density")->GetComponent(2, 0) == Approx(0.3));
}

TEST_CASE("write_pvd lists datasets in order", "[render][vtk]") {
  write_pvd({{0.0, "export_0.vtp"}, {2.5, "export_1.vtp"}}, "export.pvd");
  const std::string text = grainflow::render::test::read_text("export.pvd");
  CHECK(text.find("type=\"Collection\"") != std::string::npos);
  const auto first = text.find("timestep=\"0\"");
  const auto second = text.find("timestep=\"2.5\" group=\"\" part=\"0\" file=\"export_1.vtp\"");
  CHECK(first != std::string::npos);
  CHECK(second != std::string::npos);
  CHECK(first < second);
}

TEST_CASE("bad export input fails with clear exceptions", "[render][vtk]") {
  grainflow::Frame f;
  f.dimension = 3;
  CHECK_THROWS_AS(write_vtp(f, {}, "export_bad.vtp"), std::invalid_argument);
  f.positions = {0.0, 0.0, 0.0};
  CHECK_THROWS_WITH(write_vtp(f, {{"speed", {1.0, 2.0}}}, "export_bad.vtp"), Catch::Contains("2 values for 1 particles"));
  CHECK_THROWS_AS(write_vtp(f, {}, "/nonexistent-directory/x.vtp"), std::runtime_error);
  CHECK_THROWS_AS(write_pvd({}, "export_bad.pvd"), std::invalid_argument);
}
