// vtkLightFieldDynamicObject on the draft Cornell box: its outputs, the
// shadow it casts, that moving it re-executes it alone, and the field mode's
// coupled ledger.
#include "vtk_fixtures.h"
#include "vtk_observers.h"
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLightFieldDynamicObject.h"
#include "vtkVLFSceneConversion.h"
#include "vtkVLFSceneReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkTransform.h"

#include "field/light_field.h"
#include "geometry/shapes.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>

namespace
{

// A unit icosphere without a reflectance array: the filter's default is used.
vtkSmartPointer<vtkPolyData> ball()
{
  vtkSmartPointer<vtkPolyData> mesh = vlf::polyDataFromScene(vlf::makeSphere(2));
  mesh->GetCellData()->RemoveArray("reflectance");
  return mesh;
}

class DynamicObject : public DraftCornellBox
{
protected:
  void SetUp() override
  {
    filter->SetInputConnection(0, builder->GetOutputPort(1));
    filter->SetObjectData(object);
    filter->SetScale(50.0);
    filter->SetTranslation(370.0, 100.0, 200.0);
    filter->SetShadingMode(vtkLightFieldDynamicObject::SHADING_ADVANCED);
    filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_SOFT);
  }

  // Mean front radiance (channel sum) of the floor elements within `radius`
  // of (x, z).
  static double floorRadiance(vtkPolyData* mesh, double x, double z, double radius)
  {
    vtkDataArray* front = mesh->GetCellData()->GetArray("radiance_front");
    double sum = 0.0;
    int count = 0;
    for (vtkIdType e = 0; e < mesh->GetNumberOfCells(); ++e)
    {
      double centroid[3] = { 0, 0, 0 }, p[3];
      vtkIdType npts;
      const vtkIdType* pts;
      mesh->GetCellPoints(e, npts, pts);
      for (int k = 0; k < 3; ++k)
      {
        mesh->GetPoint(pts[k], p);
        for (int c = 0; c < 3; ++c)
        {
          centroid[c] += p[c] / 3.0;
        }
      }
      if (centroid[1] < 1.0 && std::hypot(centroid[0] - x, centroid[2] - z) < radius)
      {
        sum += front->GetComponent(e, 0) + front->GetComponent(e, 1) + front->GetComponent(e, 2);
        ++count;
      }
    }
    EXPECT_GT(count, 3);
    return count ? sum / count : 0.0;
  }

  vtkSmartPointer<vtkPolyData> object = ball();
  vtkNew<vtkLightFieldDynamicObject> filter;
};

void expectNonNegative(vtkDataArray* array)
{
  ASSERT_NE(array, nullptr);
  EXPECT_EQ(array->GetNumberOfComponents(), 3) << array->GetName();
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_GE(array->GetRange(c)[0], 0.0) << array->GetName();
    EXPECT_TRUE(std::isfinite(array->GetRange(c)[1])) << array->GetName();
  }
}

} // namespace

TEST_F(DynamicObject, OutputsHaveTheirArraysAndNoNegativeRadiance)
{
  for (int mode = 0; mode <= vtkLightFieldDynamicObject::SHADING_FIELD; ++mode)
  {
    filter->SetShadingMode(mode);
    filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_FULL);
    filter->Update();
    SCOPED_TRACE(filter->GetShadingModeAsString());
    vtkPolyData* object = filter->GetObjectMesh();
    ASSERT_GT(object->GetNumberOfCells(), 0);
    expectNonNegative(object->GetPointData()->GetArray("irradiance"));
    expectNonNegative(object->GetPointData()->GetArray("radiance"));
    expectNonNegative(object->GetCellData()->GetArray("irradiance"));
    expectNonNegative(object->GetCellData()->GetArray("radiance"));
    // The object lies where it was placed, in world space.
    double bounds[6];
    object->GetBounds(bounds);
    EXPECT_NEAR(0.5 * (bounds[0] + bounds[1]), 370.0, 1.0);
    EXPECT_NEAR(0.5 * (bounds[2] + bounds[3]), 100.0, 1.0);
    EXPECT_NEAR(bounds[1] - bounds[0], 100.0, 5.0);
    // It is lit.
    EXPECT_GT(object->GetPointData()->GetArray("radiance")->GetRange(1)[1], 0.0);

    vtkPolyData* mesh = filter->GetElementMesh();
    EXPECT_EQ(mesh->GetNumberOfCells(), builder->GetElementMesh()->GetNumberOfCells());
    expectNonNegative(mesh->GetCellData()->GetArray("radiance_front"));
    expectNonNegative(mesh->GetCellData()->GetArray("radiance_back"));
    expectNonNegative(mesh->GetPointData()->GetArray("radiance"));
    ASSERT_NE(mesh->GetCellData()->GetArray("radiance_change_front"), nullptr);
    ASSERT_NE(mesh->GetCellData()->GetArray("element_id"), nullptr);
    vtkDataArray* evaluated = mesh->GetFieldData()->GetArray("evaluated_sides");
    vtkDataArray* skipped = mesh->GetFieldData()->GetArray("skipped_sides");
    ASSERT_TRUE(evaluated && skipped);
    EXPECT_GT(evaluated->GetTuple1(0), 0.0);
    EXPECT_EQ(evaluated->GetTuple1(0) + skipped->GetTuple1(0), 2.0 * mesh->GetNumberOfCells());

    vtkTable* energy = filter->GetEnergy();
    ASSERT_EQ(energy->GetNumberOfRows(), 1);
    for (const char* name : { "intercepted", "absorbed", "reemitted", "static_received_change",
           "static_absorbed_change", "closed_imbalance", "evaluated_sides", "skipped_sides", "update_ms" })
    {
      EXPECT_NE(energy->GetColumnByName(name), nullptr) << name;
    }
    EXPECT_GT(energy->GetValueByName(0, "intercepted").ToDouble(), 0.0);
    EXPECT_LT(energy->GetValueByName(0, "static_received_change").ToDouble(), 0.0);
    // The coupled ledger comes with a field mode only.
    EXPECT_EQ(energy->GetColumnByName("absorbed_by_object") != nullptr,
      mode == vtkLightFieldDynamicObject::SHADING_FIELD);
    std::cout << filter->GetShadingModeAsString() << ": update " << filter->GetLastUpdateTime() << " ms (shading "
              << filter->GetLastShadingTime() << ", shadows " << filter->GetLastShadowTime() << "), "
              << filter->GetLastEvaluatedSides() << " sides evaluated, " << filter->GetLastSkippedSides()
              << " skipped\n";
  }
}

TEST_F(DynamicObject, TheFloorUnderTheObjectIsDarkerWithSoftShadowsThanWithout)
{
  // The light's centre is near (278, 548, 279): the shadow of a ball at
  // (370, 100, 200) falls around (390, 0, 182).
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_NONE);
  filter->Update();
  const double unshadowed = floorRadiance(filter->GetElementMesh(), 390.0, 182.0, 45.0);
  EXPECT_EQ(filter->GetElementMesh()->GetCellData()->GetArray("radiance_change_front")->GetRange(1)[0], 0.0);
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_SOFT);
  filter->Update();
  const double shadowed = floorRadiance(filter->GetElementMesh(), 390.0, 182.0, 45.0);
  std::cout << "floor under the ball: " << unshadowed << " without shadows, " << shadowed << " soft\n";
  EXPECT_LT(shadowed, 0.7 * unshadowed);
  // Far from the ball, the floor keeps its light.
  const double farAway = floorRadiance(filter->GetElementMesh(), 100.0, 450.0, 45.0);
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_NONE);
  filter->Update();
  EXPECT_NEAR(farAway, floorRadiance(filter->GetElementMesh(), 100.0, 450.0, 45.0), 0.05 * farAway);
}

TEST_F(DynamicObject, MovingTheObjectReExecutesItAlone)
{
  const EventCounter readerRuns(reader, vtkCommand::StartEvent), builderRuns(builder, vtkCommand::StartEvent),
    filterRuns(filter, vtkCommand::StartEvent);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 1);
  EXPECT_EQ(filter->GetPlacementCount(), 1);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 1);

  filter->SetTranslation(300.0, 120.0, 150.0);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 2);
  EXPECT_EQ(filter->GetPlacementCount(), 2);
  double bounds[6];
  filter->GetObjectMesh()->GetBounds(bounds);
  EXPECT_NEAR(0.5 * (bounds[0] + bounds[1]), 300.0, 1.0);

  // A mode is part of the placement: changing one places the object again.
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_HARD);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 3);
  EXPECT_EQ(filter->GetPlacementCount(), 3);
  EXPECT_EQ(filter->GetLastIterations(), -1);
  // What neither moves the object nor changes a mode redraws, but keeps the
  // placement.
  const vtkIdType cellsAtTwo = filter->GetObjectMesh()->GetNumberOfCells();
  filter->SetSubdivisions(3);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 4);
  EXPECT_EQ(filter->GetPlacementCount(), 3);
  EXPECT_EQ(filter->GetLastShadingTime(), 0.0);
  EXPECT_EQ(filter->GetObjectMesh()->GetNumberOfCells() * 4, cellsAtTwo * 9) << "each triangle in 3x3, not 2x2";
  // The same in the field modes, whose update reports its split.
  filter->SetShadingMode(vtkLightFieldDynamicObject::SHADING_FIELD);
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_FIELD);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 5);
  EXPECT_EQ(filter->GetPlacementCount(), 4);
  EXPECT_GT(filter->GetLastIterations(), 0);
  const int iterations = filter->GetLastIterations();
  filter->SetSubdivisions(2);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 6);
  EXPECT_EQ(filter->GetPlacementCount(), 4);
  EXPECT_EQ(filter->GetLastShadingTime(), 0.0);
  EXPECT_EQ(filter->GetLastSolveTime(), 0.0);
  EXPECT_EQ(filter->GetLastIterations(), iterations);
  EXPECT_NE(filter->GetEnergy()->GetColumnByName("imbalance"), nullptr);
  filter->SetShadingMode(vtkLightFieldDynamicObject::SHADING_ADVANCED);
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_SOFT);

  // Through a transform: its changes reach the filter through GetMTime.
  vtkNew<vtkTransform> transform;
  transform->Translate(200.0, 80.0, 150.0);
  transform->Scale(40.0, 40.0, 40.0);
  filter->SetTransform(transform);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 7);
  EXPECT_EQ(filter->GetPlacementCount(), 5);
  transform->Identity();
  transform->Translate(250.0, 80.0, 150.0);
  transform->RotateZ(30.0);
  transform->Scale(40.0, 40.0, 40.0);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 8);
  EXPECT_EQ(filter->GetPlacementCount(), 6);
  filter->GetObjectMesh()->GetBounds(bounds);
  EXPECT_NEAR(0.5 * (bounds[0] + bounds[1]), 250.0, 1.0);
  EXPECT_NEAR(bounds[3] - bounds[2], 80.0, 4.0);

  EXPECT_EQ(readerRuns.Count, 0);
  EXPECT_EQ(builderRuns.Count, 0);
}

TEST_F(DynamicObject, ATransformPlacesAsScaleRotationAndTranslation)
{
  filter->SetObjectData(vlf::polyDataFromScene(vlf::makeCube()));
  filter->SetScale(60.0);
  filter->SetRotation(10.0, 35.0, -20.0);
  filter->SetTranslation(300.0, 150.0, 200.0);
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_NONE);
  filter->Update();
  vtkNew<vtkPolyData> direct;
  direct->DeepCopy(filter->GetObjectMesh());

  vtkNew<vtkTransform> transform;
  transform->PostMultiply();
  transform->Scale(60.0, 60.0, 60.0);
  transform->RotateX(10.0);
  transform->RotateY(35.0);
  transform->RotateZ(-20.0);
  transform->Translate(300.0, 150.0, 200.0);
  filter->SetTransform(transform);
  filter->Update();
  vtkPolyData* viaTransform = filter->GetObjectMesh();
  ASSERT_EQ(viaTransform->GetNumberOfPoints(), direct->GetNumberOfPoints());
  for (vtkIdType p = 0; p < direct->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    direct->GetPoint(p, a);
    viaTransform->GetPoint(p, b);
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(a[c], b[c], 1e-6) << "point " << p;
    }
  }
}

// Only the field's own transport carries the object's light: an emitting
// object is placed in the field modes and an error in the others.
TEST_F(DynamicObject, AnEmittingObjectNeedsTheFieldModesAndAMissingOneIsAnError)
{
  vtkNew<vtkLightFieldDynamicObject> alone;
  alone->SetInputConnection(0, builder->GetOutputPort(1));
  vtkSmartPointer<vtkPolyData> lamp = vlf::polyDataFromScene(vlf::makeCube());
  alone->SetObjectData(lamp);
  alone->SetScale(30.0);
  alone->SetTranslation(278.0, 200.0, 279.0);
  alone->Update();
  const double dark = alone->GetEnergy()->GetValueByName(0, "emitted").ToDouble();
  vtkDataArray* emission = lamp->GetCellData()->GetArray("emission");
  ASSERT_NE(emission, nullptr);
  for (vtkIdType i = 0; i < emission->GetNumberOfTuples(); ++i)
  {
    emission->SetTuple3(i, 1.0, 1.0, 1.0);
  }
  lamp->Modified();
  alone->Update();
  ASSERT_GT(alone->GetObjectMesh()->GetNumberOfCells(), 0);
  vtkTable* energy = alone->GetEnergy();
  const double lit = energy->GetValueByName(0, "emitted").ToDouble();
  EXPECT_GT(lit, dark);
  EXPECT_LT(energy->GetValueByName(0, "imbalance").ToDouble(), 1e-6);

  alone->SetShadingMode(vtkLightFieldDynamicObject::SHADING_FULL);
  alone->GlobalWarningDisplayOff();
  vtkObject::GlobalWarningDisplayOff();
  alone->Update();
  EXPECT_EQ(alone->GetObjectMesh()->GetNumberOfCells(), 0);
  vtkNew<vtkLightFieldDynamicObject> noObject;
  noObject->SetInputConnection(0, builder->GetOutputPort(1));
  noObject->Update();
  EXPECT_EQ(noObject->GetObjectMesh()->GetNumberOfCells(), 0);
  vtkObject::GlobalWarningDisplayOn();
}

// The core names its parameters as its own API does (rotationDegrees,
// colour); the filter's errors name them as its properties.
TEST_F(DynamicObject, ABadParameterIsAnErrorNamingTheProperty)
{
  ErrorRecorder errors(filter); // and none printed
  filter->SetRotation(0.0, std::nan(""), 0.0);
  filter->Update();
  filter->SetRotation(0.0, 0.0, 0.0);
  filter->UseColorOn();
  filter->SetColor(0.5, 1.5, 0.5);
  filter->Update();
  filter->UseColorOff();
  filter->SetScale(-1.0);
  filter->Update();
  ASSERT_EQ(errors.Messages.size(), 3u);
  EXPECT_NE(errors.Messages[0].find("Rotation "), std::string::npos) << errors.Messages[0];
  EXPECT_NE(errors.Messages[1].find("Color "), std::string::npos) << errors.Messages[1];
  EXPECT_NE(errors.Messages[2].find("Scale -1"), std::string::npos) << errors.Messages[2];
  for (const std::string& message : errors.Messages)
  {
    EXPECT_EQ(message.find("rotationDegrees"), std::string::npos) << message;
    EXPECT_EQ(message.find("colour"), std::string::npos) << message;
    EXPECT_EQ(message.find("--object"), std::string::npos) << message;
  }
  EXPECT_EQ(filter->GetObjectMesh()->GetNumberOfCells(), 0);
}

TEST_F(DynamicObject, ByDefaultTheObjectIsInTheFieldAndItsLedgerCloses)
{
  // The core's defaults: the object takes part in the field's transport.
  vtkNew<vtkLightFieldDynamicObject> inField;
  EXPECT_EQ(inField->GetShadingMode(), vtkLightFieldDynamicObject::SHADING_FIELD);
  EXPECT_EQ(inField->GetShadowMode(), vtkLightFieldDynamicObject::SHADOWS_FIELD);
  EXPECT_STREQ(inField->GetShadingModeAsString(), "field");
  EXPECT_STREQ(inField->GetShadowModeAsString(), "field");
  inField->SetInputConnection(0, builder->GetOutputPort(1));
  inField->SetObjectData(object);
  inField->SetScale(50.0);
  inField->SetTranslation(370.0, 100.0, 200.0);
  inField->Update();

  vtkTable* energy = inField->GetEnergy();
  ASSERT_EQ(energy->GetNumberOfRows(), 1);
  for (const char* name : { "emitted", "absorbed_by_scene", "absorbed_by_object", "escaped", "unshot", "quadrature", "imbalance",
         "cut_rays", "iterations", "intercepted", "update_ms" })
  {
    ASSERT_NE(energy->GetColumnByName(name), nullptr) << name;
  }
  auto value = [energy](const char* name) { return energy->GetValueByName(0, name).ToDouble(); };
  // Every bit of the emitted power is accounted for, by the table's own
  // columns and by the ledger's measure.
  const double emitted = value("emitted");
  ASSERT_GT(emitted, 0.0);
  const double accounted =
    value("absorbed_by_scene") + value("absorbed_by_object") + value("escaped") + value("unshot") + value("quadrature");
  std::cout << "coupled ledger: emitted " << emitted << ", absorbed by scene " << value("absorbed_by_scene")
            << ", by object " << value("absorbed_by_object") << ", escaped " << value("escaped") << ", unshot "
            << value("unshot") << "; " << value("cut_rays") << " cut rays, " << value("iterations")
            << " iterations\n";
  EXPECT_LT(std::abs(emitted - accounted) / emitted, 1e-6);
  EXPECT_GE(value("imbalance"), 0.0);
  EXPECT_LT(value("imbalance"), 1e-6);
  // The grey ball takes some of it.
  EXPECT_GT(value("absorbed_by_object"), 0.0);
  EXPECT_LT(value("absorbed_by_object"), emitted);
  EXPECT_GT(value("cut_rays"), 0.0);
  EXPECT_GE(value("iterations"), 1.0);
  EXPECT_EQ(inField->GetLastIterations(), static_cast<int>(value("iterations")));

  // Its shadow reaches the element mesh: the floor under it is darker than
  // without shadows, far from it the same.
  const double shadowed = floorRadiance(inField->GetElementMesh(), 390.0, 182.0, 45.0);
  const double farAway = floorRadiance(inField->GetElementMesh(), 100.0, 450.0, 45.0);
  inField->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_NONE);
  inField->Update();
  EXPECT_LT(shadowed, 0.7 * floorRadiance(inField->GetElementMesh(), 390.0, 182.0, 45.0));
  EXPECT_NEAR(farAway, floorRadiance(inField->GetElementMesh(), 100.0, 450.0, 45.0), 0.05 * farAway);
}

// A field whose floor is clusters of tiles (scenes::tiledFloorUnderLamp): the
// element mesh has a cell per triangle, each naming its element and carrying
// its element's radiance, and the object's changes reach each cell from its
// element, the same for every triangle of a cluster.
TEST(DynamicObjectOnClusters, EachTriangleOfAClusterCarriesItsElementsChange)
{
  vtkNew<vtkLightFieldBuilder> builder;
  builder->SetInputData(vlf::polyDataFromScene(vlf::scenes::tiledFloorUnderLamp(24)));
  builder->SetQualityToDraft();
  builder->Update();
  const vlf::LightField& field = *builder->GetField()->GetField();
  const vlf::Scene& scene = *builder->GetField()->GetScene();
  ASSERT_GT(field.elements.clusters(), 10u);
  vtkPolyData* mesh = builder->GetElementMesh();
  ASSERT_EQ(mesh->GetNumberOfCells(),
    static_cast<vtkIdType>(field.elements.size() + field.elements.clusteredTriangles() - field.elements.clusters()));
  vtkDataArray* elementId = mesh->GetCellData()->GetArray("element_id");
  vtkDataArray* triangleId = mesh->GetCellData()->GetArray("triangle_id");
  vtkDataArray* front = mesh->GetCellData()->GetArray("radiance_front");
  ASSERT_TRUE(elementId && triangleId && front);
  std::set<vtkIdType> triangles;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    const auto e = static_cast<std::uint32_t>(elementId->GetTuple1(cell));
    const auto t = static_cast<std::size_t>(triangleId->GetTuple1(cell));
    triangles.insert(static_cast<vtkIdType>(t));
    if (field.elements.clustered(e))
    {
      ASSERT_EQ(field.elements.elementAt(t, 1.0 / 3, 1.0 / 3), e) << "cell " << cell;
    }
    ASSERT_DOUBLE_EQ(front->GetTuple3(cell)[1], field.radiance(e, vlf::Front).y) << "cell " << cell;
  }
  EXPECT_EQ(triangles.size(), scene.triangleCount());

  vtkNew<vtkLightFieldDynamicObject> filter;
  filter->SetInputConnection(0, builder->GetOutputPort(1));
  filter->SetObjectData(ball());
  filter->SetScale(0.2);
  filter->SetTranslation(0.3, 0.3, 0.0);
  filter->Update();
  vtkPolyData* changed = filter->GetElementMesh();
  ASSERT_EQ(changed->GetNumberOfCells(), mesh->GetNumberOfCells());
  vtkDataArray* change = changed->GetCellData()->GetArray("radiance_change_front");
  ASSERT_NE(change, nullptr);
  std::map<vtkIdType, double> ofElement;
  double darkest = 0.0;
  for (vtkIdType cell = 0; cell < changed->GetNumberOfCells(); ++cell)
  {
    const auto e = static_cast<vtkIdType>(elementId->GetTuple1(cell));
    const double value = change->GetTuple3(cell)[1];
    const auto [known, added] = ofElement.try_emplace(e, value);
    if (!added)
    {
      ASSERT_EQ(known->second, value) << "cell " << cell << " of element " << e;
    }
    darkest = std::min(darkest, value);
  }
  EXPECT_LT(darkest, 0.0) << "the ball shadows the floor";
}
