// vtkLightFieldDynamicObject on the draft Cornell box: its outputs, the
// shadow it casts, and that moving it re-executes it alone.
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

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{

const std::string cornellBoxPath = VLF_DATA_DIR "/scenes/cornell-box.obj";

class EventCounter
{
public:
  EventCounter(vtkObject* object, unsigned long event)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<EventCounter*>(self)->Count; });
    object->AddObserver(event, this->Callback);
  }
  int Count = 0;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

// A unit icosphere without a reflectance array: the filter's default is used.
vtkSmartPointer<vtkPolyData> ball()
{
  vtkSmartPointer<vtkPolyData> mesh = vlf::polyDataFromScene(vlf::makeSphere(2));
  mesh->GetCellData()->RemoveArray("reflectance");
  return mesh;
}

class DynamicObject : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    reader = vtkVLFSceneReader::New();
    reader->SetFileName(cornellBoxPath.c_str());
    builder = vtkLightFieldBuilder::New();
    builder->SetInputConnection(reader->GetOutputPort());
    builder->SetQualityToDraft();
    builder->Update();
  }
  static void TearDownTestSuite()
  {
    builder->Delete();
    reader->Delete();
  }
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

  static vtkVLFSceneReader* reader;
  static vtkLightFieldBuilder* builder;
  vtkSmartPointer<vtkPolyData> object = ball();
  vtkNew<vtkLightFieldDynamicObject> filter;
};
vtkVLFSceneReader* DynamicObject::reader = nullptr;
vtkLightFieldBuilder* DynamicObject::builder = nullptr;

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
  for (int mode = 0; mode <= vtkLightFieldDynamicObject::SHADING_FULL; ++mode)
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
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 1);

  filter->SetTranslation(300.0, 120.0, 150.0);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 2);
  EXPECT_GT(filter->GetLastShadingTime(), 0.0);
  double bounds[6];
  filter->GetObjectMesh()->GetBounds(bounds);
  EXPECT_NEAR(0.5 * (bounds[0] + bounds[1]), 300.0, 1.0);

  // Advanced shading (the fixture's) does not see the scene's response: a
  // shadow mode alone keeps the object's lighting.
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_HARD);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 3);
  EXPECT_EQ(filter->GetLastShadingTime(), 0.0);
  // Full shading sees the object's shadow on the scene: there a shadow mode
  // redoes the lighting.
  filter->SetShadingMode(vtkLightFieldDynamicObject::SHADING_FULL);
  filter->Update();
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_SOFT);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 5);
  EXPECT_GT(filter->GetLastShadingTime(), 0.0);
  filter->SetShadingMode(vtkLightFieldDynamicObject::SHADING_ADVANCED);

  // Through a transform: its changes reach the filter through GetMTime.
  vtkNew<vtkTransform> transform;
  transform->Translate(200.0, 80.0, 150.0);
  transform->Scale(40.0, 40.0, 40.0);
  filter->SetTransform(transform);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 6);
  transform->Identity();
  transform->Translate(250.0, 80.0, 150.0);
  transform->RotateZ(30.0);
  transform->Scale(40.0, 40.0, 40.0);
  filter->Update();
  EXPECT_EQ(filterRuns.Count, 7);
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

TEST_F(DynamicObject, AnEmittingOrMissingObjectIsAnError)
{
  vtkNew<vtkLightFieldDynamicObject> alone;
  alone->SetInputConnection(0, builder->GetOutputPort(1));
  vtkSmartPointer<vtkPolyData> lamp = vlf::polyDataFromScene(vlf::makeCube());
  vtkDataArray* emission = lamp->GetCellData()->GetArray("emission");
  ASSERT_NE(emission, nullptr);
  for (vtkIdType i = 0; i < emission->GetNumberOfTuples(); ++i)
  {
    emission->SetTuple3(i, 1.0, 1.0, 1.0);
  }
  alone->SetObjectData(lamp);
  alone->SetScale(30.0);
  alone->SetTranslation(278.0, 200.0, 279.0);
  alone->GlobalWarningDisplayOff();
  vtkObject::GlobalWarningDisplayOff();
  alone->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(alone->GetObjectMesh()->GetNumberOfCells(), 0);
}
