// The VTK filters on the Cornell box and the white furnace, at draft quality.
#include "vtk_fixtures.h"
#include "vtk_observers.h"
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLightFieldEnergy.h"
#include "vtkLightFieldProbe.h"
#include "vtkLightFieldReader.h"
#include "vtkLightFieldSlice.h"
#include "vtkLightFieldToneMap.h"
#include "vtkVLFSceneConversion.h"
#include "vtkVLFSceneFile.h"
#include "vtkVLFSceneReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include "util/error.h"
#include "io/field_file.h"
#include "io/image.h"
#include "io/made_field_file.h"
#include "field/light_field.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

namespace
{

glm::dvec3 tuple3(vtkDataArray* array, vtkIdType i)
{
  double v[3];
  array->GetTuple(i, v);
  return { v[0], v[1], v[2] };
}

vtkSmartPointer<vtkPolyData> cornellPolyData()
{
  return vlf::polyDataFromScene(vlf::loadObj(cornellBoxPath, true));
}

class CornellBox : public DraftCornellBox
{
protected:
  // The built field saved as `name` in the temporary folder.
  static std::filesystem::path savedField(const char* name)
  {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
    vlf::saveLightField(field(), scene(), file);
    return file;
  }

  // A field reader of `file` on the scene reader's output.
  static vtkSmartPointer<vtkLightFieldReader> fieldReaderOf(const std::filesystem::path& file)
  {
    auto fieldReader = vtkSmartPointer<vtkLightFieldReader>::New();
    fieldReader->SetInputConnection(reader->GetOutputPort());
    fieldReader->SetFileName(file.c_str());
    return fieldReader;
  }
};

// The Cornell box read from its file into a builder at draft quality, not yet
// built: for the tests that watch a build or count runs (DraftCornellBox has
// one built for reading).
struct UnbuiltCornellBox
{
  vtkNew<vtkVLFSceneReader> reader;
  vtkNew<vtkLightFieldBuilder> builder;
  UnbuiltCornellBox()
  {
    reader->SetFileName(cornellBoxPath.c_str());
    builder->SetInputConnection(reader->GetOutputPort());
    builder->SetQualityToDraft();
  }
};

} // namespace

TEST(SceneConversion, RoundTripKeepsTheSceneHash)
{
  const vlf::Scene scene = vlf::loadObj(cornellBoxPath, true);
  const vlf::Scene back = vlf::sceneFromPolyData(vlf::polyDataFromScene(scene), "round trip", true);
  EXPECT_EQ(back.hash(), scene.hash());
  ASSERT_EQ(back.materials.size(), scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
  {
    EXPECT_EQ(back.materials[m].name, scene.materials[m].name);
  }
}

TEST(SceneConversion, PolygonsAreFanTriangulatedAndMaterialsRebuiltFromTheArrays)
{
  // A quad and a pentagon, with colours but no stored materials.
  vtkNew<vtkPolyData> polyData;
  vtkNew<vtkPoints> points;
  for (const auto& p : std::vector<glm::dvec3>{ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
         { 1, 0, 1 }, { 1.5, 0.5, 1 }, { 1, 1, 1 }, { 0, 1, 1 } })
  {
    points->InsertNextPoint(p.x, p.y, p.z);
  }
  polyData->SetPoints(points);
  vtkNew<vtkCellArray> polygons;
  const vtkIdType quad[4] = { 0, 1, 2, 3 }, pentagon[5] = { 4, 5, 6, 7, 8 };
  polygons->InsertNextCell(4, quad);
  polygons->InsertNextCell(5, pentagon);
  polyData->SetPolys(polygons);
  vtkNew<vtkDoubleArray> reflectance, emission;
  reflectance->SetName("reflectance");
  emission->SetName("emission");
  for (vtkDoubleArray* a : { reflectance.Get(), emission.Get() })
  {
    a->SetNumberOfComponents(3);
    polyData->GetCellData()->AddArray(a);
  }
  reflectance->InsertNextTuple3(0.5, 0.5, 0.5);
  reflectance->InsertNextTuple3(0.2, 0.3, 0.4);
  emission->InsertNextTuple3(0, 0, 0);
  emission->InsertNextTuple3(1, 2, 3);

  const vlf::Scene scene = vlf::sceneFromPolyData(polyData, "two polygons", true);
  ASSERT_EQ(scene.triangleCount(), 2u + 3u);
  EXPECT_EQ(scene.triangles[3], glm::uvec3(4, 6, 7));
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.triangleMaterial, (std::vector<std::uint32_t>{ 0, 0, 1, 1, 1 }));
  EXPECT_EQ(scene.materials[1].emission, glm::dvec3(1, 2, 3));
}

TEST(SceneConversion, BadPolyDataNamesTheSourceAndTheProblem)
{
  auto expectError = [](vtkPolyData* polyData, const std::string& expected, bool requireEmitter = true)
  {
    try
    {
      vlf::sceneFromPolyData(polyData, "scene.vtp", requireEmitter);
      ADD_FAILURE() << "no error; expected one containing: " << expected;
    }
    catch (const vlf::InputError& e)
    {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("scene.vtp: ", 0), 0u) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
  };
  auto arrayOf = [](vtkPolyData* polyData, const char* name) {
    return vtkDoubleArray::SafeDownCast(polyData->GetCellData()->GetArray(name));
  };

  {
    auto p = cornellPolyData();
    p->GetCellData()->RemoveArray("reflectance");
    expectError(p, "no cell array 'reflectance'");
  }
  {
    auto p = cornellPolyData();
    p->GetCellData()->RemoveArray("emission");
    expectError(p, "no cell array 'emission'");
  }
  {
    auto p = cornellPolyData();
    vtkNew<vtkDoubleArray> grey;
    grey->SetName("reflectance");
    grey->SetNumberOfTuples(p->GetNumberOfCells());
    grey->Fill(0.5);
    p->GetCellData()->AddArray(grey);
    expectError(p, "has 1 components, expected 3");
  }
  {
    auto p = cornellPolyData();
    arrayOf(p, "emission")->SetNumberOfTuples(3);
    expectError(p, "has 3 values for 32 cells");
  }
  {
    auto p = cornellPolyData();
    arrayOf(p, "reflectance")->SetComponent(4, 1, 1.0);
    expectError(p, "cell 4: reflectance must be in [0, 1) per channel, but green is 1");
  }
  {
    auto p = cornellPolyData();
    arrayOf(p, "emission")->SetComponent(7, 0, -1.0);
    expectError(p, "cell 7: emitted radiance must be finite and not negative, but red is -1");
  }
  {
    auto p = cornellPolyData();
    arrayOf(p, "reflectance")->SetComponent(2, 2, std::nan(""));
    expectError(p, "cell 2: reflectance must be in [0, 1) per channel, but blue is nan");
  }
  {
    auto p = cornellPolyData();
    arrayOf(p, "emission")->SetComponent(5, 1, std::numeric_limits<double>::infinity());
    expectError(p, "cell 5: emitted radiance must be finite and not negative, but green is inf");
  }
  {
    auto p = cornellPolyData();
    p->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
    expectError(p, "point 3");
  }
  {
    auto p = cornellPolyData();
    p->GetPolys()->GetConnectivityArray()->SetComponent(5, 0, 1000);
    expectError(p, "cell 1 refers to point 1000");
  }
  {
    vtkNew<vtkPolyData> empty;
    expectError(empty, "no triangles");
  }
  {
    auto p = cornellPolyData();
    arrayOf(p, "emission")->Fill(0.0);
    expectError(p, "no emitter");
  }
}

TEST(SceneConversion, VtpFilesAreReadAndBadOnesNamed)
{
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "vlf_test_vtk_scene";
  std::filesystem::create_directories(folder / "folder.vtp");
  const std::filesystem::path good = folder / "cornell.vtp";
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(cornellPolyData());
    writer->SetFileName(good.c_str());
    ASSERT_EQ(writer->Write(), 1);
  }
  EXPECT_EQ(vlf::readSceneFile(good, true).hash(), vlf::loadObj(cornellBoxPath, true).hash());

  std::ofstream(folder / "garbage.vtp") << "<VTKFile type=\"PolyData\"><this is not xml";
  std::ofstream(folder / "text.VTP") << "not a VTK file at all\n";
  const std::pair<const char*, const char*> cases[] = { { "garbage.vtp", "" }, { "text.VTP", "not a VTK XML" },
    { "missing.vtp", "no such file" }, { "folder.vtp", "is a directory" } };
  for (const auto& [name, problem] : cases)
  {
    const std::filesystem::path path = folder / name;
    try
    {
      vlf::readSceneFile(path, true);
      ADD_FAILURE() << "no error for " << path;
    }
    catch (const vlf::InputError& e)
    {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(problem), std::string::npos) << message;
    }
  }
  std::filesystem::remove_all(folder);
}

TEST(SceneReader, ReadsTheCornellBoxWithItsColours)
{
  vtkNew<vtkVLFSceneReader> reader;
  reader->SetFileName(cornellBoxPath.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(output->GetNumberOfPolys(), 32);
  vtkDataArray* reflectance = output->GetCellData()->GetArray("reflectance");
  vtkDataArray* emission = output->GetCellData()->GetArray("emission");
  ASSERT_TRUE(reflectance && emission);
  EXPECT_EQ(reflectance->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(emission->GetNumberOfComponents(), 3);
  EXPECT_EQ(emission->GetRange(0)[1], 17.0);
  EXPECT_EQ(emission->GetRange(2)[1], 4.0);
}

TEST(SceneReader, AMissingFileIsAnErrorAndLeavesNoOutput)
{
  vtkNew<vtkVLFSceneReader> reader;
  ErrorRecorder errors(reader);
  reader->SetFileName("/nonexistent/scene.obj");
  reader->Update();
  ASSERT_EQ(errors.Messages.size(), 1u);
  EXPECT_NE(errors.Messages[0].find("/nonexistent/scene.obj"), std::string::npos) << errors.Messages[0];
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
}

TEST_F(CornellBox, ElementMeshHasTheRadianceArrays)
{
  vtkPolyData* mesh = builder->GetElementMesh();
  const auto elements = static_cast<vtkIdType>(field().elements.size());
  ASSERT_GT(elements, 32);
  EXPECT_EQ(mesh->GetNumberOfPolys(), elements);
  for (const char* name : { "radiance_front", "radiance_back", "irradiance_front" })
  {
    vtkDataArray* array = mesh->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfComponents(), 3) << name;
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_GE(array->GetRange(c)[0], 0.0) << name;
    }
  }
  vtkDataArray* elementId = mesh->GetCellData()->GetArray("element_id");
  vtkDataArray* triangleId = mesh->GetCellData()->GetArray("triangle_id");
  ASSERT_TRUE(elementId && triangleId);
  EXPECT_EQ(elementId->GetRange()[1], double(elements - 1));
  EXPECT_EQ(triangleId->GetRange()[1], 31.0);
  vtkDataArray* pointRadiance = mesh->GetPointData()->GetArray("radiance");
  ASSERT_NE(pointRadiance, nullptr);
  EXPECT_EQ(pointRadiance->GetNumberOfTuples(), mesh->GetNumberOfPoints());
  EXPECT_LT(mesh->GetNumberOfPoints(), 3 * elements) << "corners are shared";
  EXPECT_TRUE(builder->GetField()->HasField());
  EXPECT_EQ(builder->GetField()->GetNumberOfElements(), elements);
}

TEST_F(CornellBox, TheLightsRadianceIsItsEmissionPlusWhatItReflects)
{
  vtkPolyData* mesh = builder->GetElementMesh();
  vtkDataArray* radiance = mesh->GetCellData()->GetArray("radiance_front");
  vtkDataArray* irradiance = mesh->GetCellData()->GetArray("irradiance_front");
  vtkDataArray* triangleId = mesh->GetCellData()->GetArray("triangle_id");
  int lightElements = 0;
  for (vtkIdType e = 0; e < mesh->GetNumberOfCells(); ++e)
  {
    const vlf::Material& material = scene().material(static_cast<std::size_t>(triangleId->GetTuple1(e)));
    const glm::dvec3 reflected = material.reflectance / std::numbers::pi * tuple3(irradiance, e);
    const glm::dvec3 L = tuple3(radiance, e);
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(L, material.emission))) << "element " << e;
    if (!material.emits())
    {
      continue;
    }
    ++lightElements;
    for (int c = 0; c < 3; ++c)
    {
      // Up to the convergence of the draft propagation.
      EXPECT_NEAR(L[c], material.emission[c] + reflected[c], 1e-3 * L[c]) << "element " << e;
    }
    EXPECT_GE(L.x, 17.0);
    EXPECT_GT(reflected.x, 0.0) << "the light reflects some of the box's light";
  }
  EXPECT_GT(lightElements, 0);
}

TEST_F(CornellBox, PointRadianceIsAWeightedMeanOfTheElementsAround)
{
  vtkPolyData* mesh = builder->GetElementMesh();
  vtkDataArray* cellRadiance = mesh->GetCellData()->GetArray("radiance_front");
  vtkDataArray* pointRadiance = mesh->GetPointData()->GetArray("radiance");
  std::vector<glm::dvec3> lowest(mesh->GetNumberOfPoints(), glm::dvec3(1e300)), highest(lowest.size(), glm::dvec3(-1e300));
  for (vtkIdType e = 0; e < mesh->GetNumberOfCells(); ++e)
  {
    vtkIdType size;
    const vtkIdType* ids;
    mesh->GetCellPoints(e, size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      lowest[ids[k]] = glm::min(lowest[ids[k]], tuple3(cellRadiance, e));
      highest[ids[k]] = glm::max(highest[ids[k]], tuple3(cellRadiance, e));
    }
  }
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const glm::dvec3 L = tuple3(pointRadiance, p);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_GE(L[c], lowest[p][c] * (1 - 1e-12));
      EXPECT_LE(L[c], highest[p][c] * (1 + 1e-12));
    }
  }
}

TEST(Builder, ProgressGoesFromZeroToOneInOrder)
{
  UnbuiltCornellBox cornell;
  auto& builder = cornell.builder;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* values, void* amount)
    { static_cast<std::vector<double>*>(values)->push_back(*static_cast<double*>(amount)); });
  builder->AddObserver(vtkCommand::ProgressEvent, onProgress);
  builder->Update();
  ASSERT_GE(progress.size(), 3u);
  EXPECT_EQ(progress.front(), 0.0);
  EXPECT_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_TRUE(std::any_of(progress.begin(), progress.end(), [](double p) { return p > 0.0 && p < 1.0; }))
    << "the core's tracing reports in between";
}

TEST(Builder, AbortingStopsTheBuildAndLeavesEmptyOutputs)
{
  UnbuiltCornellBox cornell;
  auto& builder = cornell.builder;
  vtkNew<vtkCallbackCommand> abortAtOnce;
  abortAtOnce->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  const unsigned long observer = builder->AddObserver(vtkCommand::ProgressEvent, abortAtOnce);
  ErrorRecorder errors(builder);
  builder->Update();
  EXPECT_TRUE(errors.Messages.empty());
  EXPECT_FALSE(builder->GetField()->HasField());
  EXPECT_EQ(builder->GetElementMesh()->GetNumberOfCells(), 0);

  builder->RemoveObserver(observer);
  builder->Modified();
  builder->Update();
  EXPECT_TRUE(builder->GetField()->HasField());
}

TEST(Builder, ABadSceneIsAnError)
{
  auto polyData = cornellPolyData();
  polyData->GetCellData()->RemoveArray("reflectance");
  vtkNew<vtkLightFieldBuilder> builder;
  builder->SetInputData(polyData);
  builder->SetQualityToDraft();
  ErrorRecorder errors(builder);
  builder->Update();
  ASSERT_FALSE(errors.Messages.empty());
  EXPECT_NE(errors.Messages[0].find("no cell array 'reflectance'"), std::string::npos) << errors.Messages[0];
  EXPECT_FALSE(builder->GetField()->HasField());
}

TEST(Pipeline, ReExecutesOnlyWhatChanged)
{
  UnbuiltCornellBox cornell;
  auto& builder = cornell.builder;
  vtkNew<vtkLightFieldProbe> probe;
  probe->SetInputConnection(builder->GetOutputPort(1));
  probe->SetPoint(278, 273, 279);
  const EventCounter readerRuns(cornell.reader, vtkCommand::StartEvent), builderRuns(builder, vtkCommand::StartEvent),
    probeRuns(probe, vtkCommand::StartEvent);

  probe->Update();
  EXPECT_EQ(readerRuns.Count, 1);
  EXPECT_EQ(builderRuns.Count, 1);
  EXPECT_EQ(probeRuns.Count, 1);

  probe->Update();
  EXPECT_EQ(builderRuns.Count, 1);
  EXPECT_EQ(probeRuns.Count, 1);

  probe->SetPoint(278, 100, 279);
  probe->Update();
  EXPECT_EQ(builderRuns.Count, 1);
  EXPECT_EQ(probeRuns.Count, 2);

  builder->SetResolution(48);
  probe->Update();
  EXPECT_EQ(readerRuns.Count, 1);
  EXPECT_EQ(builderRuns.Count, 2);
  EXPECT_EQ(probeRuns.Count, 3);
  EXPECT_EQ(builder->GetField()->GetResolution(), 48);
}

TEST(Probe, TheFurnaceShowsTwoInEveryDirection)
{
  // Le = 1, rho = 0.5: the radiance inside is Le / (1 - rho) = 2 everywhere.
  vtkNew<vtkLightFieldBuilder> builder;
  builder->SetInputData(vlf::polyDataFromScene(vlf::scenes::furnaceBox(0.5, 1.0)));
  builder->SetQualityToDraft();
  builder->SetTolerance(1e-6);
  vtkNew<vtkLightFieldProbe> probe;
  probe->SetInputConnection(builder->GetOutputPort(1));
  probe->SetPoint(0.5, 0.5, 0.5);
  probe->SetRadius(0.25);
  probe->SetImageHeight(16);
  probe->Update();

  vtkPolyData* sphere = probe->GetSphereOutput();
  const vtkIdType directions = builder->GetField()->GetNumberOfDirections();
  ASSERT_EQ(sphere->GetNumberOfPoints(), directions);
  vtkDataArray* incoming = sphere->GetPointData()->GetArray("incoming_radiance");
  ASSERT_NE(incoming, nullptr);
  for (vtkIdType i = 0; i < directions; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(incoming->GetComponent(i, c), 2.0, 0.01) << "direction " << i;
    }
  }
  vtkImageData* image = probe->GetImageOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 32);
  EXPECT_EQ(dimensions[1], 16);
  vtkDataArray* pixels = image->GetPointData()->GetArray("incoming_radiance");
  ASSERT_NE(pixels, nullptr);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(pixels->GetRange(c)[0], 2.0, 0.01);
    EXPECT_NEAR(pixels->GetRange(c)[1], 2.0, 0.01);
  }
}

TEST_F(CornellBox, ProbeSphereIsClosedAndFacesOutwards)
{
  vtkNew<vtkLightFieldProbe> probe;
  probe->SetInputConnection(builder->GetOutputPort(1));
  probe->SetPoint(278, 273, 279);
  probe->SetRadius(10);
  probe->Update();
  vtkPolyData* sphere = probe->GetSphereOutput();
  const vtkIdType n = sphere->GetNumberOfPoints();
  ASSERT_EQ(n, builder->GetField()->GetNumberOfDirections());
  EXPECT_EQ(sphere->GetNumberOfPolys(), 2 * n - 4);
  std::map<std::pair<vtkIdType, vtkIdType>, int> directedEdges;
  for (vtkIdType t = 0; t < sphere->GetNumberOfCells(); ++t)
  {
    vtkIdType size;
    const vtkIdType* ids;
    sphere->GetCellPoints(t, size, ids);
    ASSERT_EQ(size, 3);
    double a[3], b[3], c[3];
    sphere->GetPoint(ids[0], a);
    sphere->GetPoint(ids[1], b);
    sphere->GetPoint(ids[2], c);
    const glm::dvec3 centre(278, 273, 279), A(a[0], a[1], a[2]), B(b[0], b[1], b[2]), C(c[0], c[1], c[2]);
    EXPECT_GT(glm::dot(glm::cross(B - A, C - A), A + B + C - 3.0 * centre), 0.0) << "triangle " << t;
    for (int k = 0; k < 3; ++k)
    {
      ++directedEdges[{ ids[k], ids[(k + 1) % 3] }];
    }
  }
  // Closed and consistently wound: each edge once in each direction.
  for (const auto& [edge, count] : directedEdges)
  {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directedEdges.count({ edge.second, edge.first }), 1u);
  }
  // Near the light, looking up is brighter than looking down.
  vtkDataArray* incoming = sphere->GetPointData()->GetArray("incoming_radiance");
  const vtkIdType up = builder->GetField()->FindDirection(0, 1, 0), down = builder->GetField()->FindDirection(0, -1, 0);
  EXPECT_GT(incoming->GetComponent(up, 0), incoming->GetComponent(down, 0));
}

TEST_F(CornellBox, SliceStraightDownSeesCeilingBlocksAndFloor)
{
  vtkNew<vtkLightFieldSlice> slice;
  slice->SetInputConnection(builder->GetOutputPort(1));
  slice->SetDirectionNear(0, -1, 0);
  auto sliceAt = [&](int k)
  {
    slice->SetCrossingIndex(k);
    slice->Update();
    vtkNew<vtkImageData> copy;
    copy->DeepCopy(slice->GetOutput());
    return vtkSmartPointer<vtkImageData>(copy);
  };
  auto first = sliceAt(0), second = sliceAt(1), last = sliceAt(-1);

  const int n = builder->GetField()->GetResolution();
  int dimensions[3];
  first->GetDimensions(dimensions);
  ASSERT_EQ(dimensions[0], n);
  ASSERT_EQ(dimensions[1], n);
  for (const char* name : { "radiance", "radiance_reverse", "depth", "element", "crossings" })
  {
    EXPECT_NE(first->GetPointData()->GetArray(name), nullptr) << name;
  }
  const glm::dvec3 d = tuple3(first->GetFieldData()->GetArray("direction"), 0);
  EXPECT_GT(glm::dot(d, glm::dvec3(0, -1, 0)), 0.99);
  // The image's third axis is d.
  vtkMatrix3x3* axes = first->GetDirectionMatrix();
  EXPECT_NEAR(axes->GetElement(1, 2), d.y, 1e-12);

  // The triangles of the scene at a height: the floor at 0, the block tops.
  auto trianglesAtHeight = [&](double y)
  {
    std::set<std::uint32_t> found;
    for (std::size_t t = 0; t < scene().triangleCount(); ++t)
    {
      if (scene().vertex(t, 0).y == y && scene().vertex(t, 1).y == y && scene().vertex(t, 2).y == y)
      {
        found.insert(static_cast<std::uint32_t>(t));
      }
    }
    return found;
  };
  const std::set<std::uint32_t> floor = trianglesAtHeight(0.0);
  ASSERT_EQ(floor.size(), 2u);
  auto triangleOf = [&](vtkImageData* image, vtkIdType pixel)
  {
    const double e = image->GetPointData()->GetArray("element")->GetTuple1(pixel);
    return e < 0 ? ~0u : field().elements.parent(static_cast<std::size_t>(e));
  };
  auto pixelAt = [&](const glm::dvec3& x) -> vtkIdType
  {
    double ijk[3];
    first->TransformPhysicalPointToContinuousIndex(x.x, x.y, x.z, ijk);
    const int i = static_cast<int>(std::lround(ijk[0])), j = static_cast<int>(std::lround(ijk[1]));
    return static_cast<vtkIdType>(j) * n + i;
  };

  // Under the box's interior, the last crossing is always the floor (the
  // blocks have no bottoms) and the first the ceiling or the light.
  int inside = 0;
  for (double x = 40; x <= 510; x += 30)
  {
    for (double z = 40; z <= 520; z += 30)
    {
      const vtkIdType pixel = pixelAt({ x, 0, z });
      ++inside;
      EXPECT_EQ(floor.count(triangleOf(last, pixel)), 1u) << "at x " << x << ", z " << z;
      const std::uint32_t top = triangleOf(first, pixel);
      ASSERT_NE(top, ~0u);
      EXPECT_GE(scene().vertex(top, 0).y, 548.0) << "at x " << x << ", z " << z;
    }
  }
  EXPECT_GT(inside, 200);

  // Over the blocks' centres the second crossing is the block's top, at the
  // depth of its height below the window.
  const double spacing = first->GetSpacing()[0];
  for (const auto& [centre, height] : { std::pair{ glm::dvec3(185.5, 165, 169), 165.0 },
         std::pair{ glm::dvec3(368.5, 330, 351.25), 330.0 } })
  {
    const vtkIdType pixel = pixelAt(centre);
    double origin[3];
    second->GetPoint(pixel, origin);
    // Where the ray from the pixel along d meets the plane of the top.
    const double expected = (origin[1] - height) / -d.y;
    EXPECT_NEAR(second->GetPointData()->GetArray("depth")->GetTuple1(pixel), expected, spacing)
      << "block of height " << height;
    EXPECT_EQ(trianglesAtHeight(height).count(triangleOf(second, pixel)), 1u) << "block of height " << height;
    EXPECT_EQ(second->GetPointData()->GetArray("crossings")->GetTuple1(pixel), 3.0);
  }

  // Beyond the last crossing there is nothing.
  auto beyond = sliceAt(5);
  EXPECT_EQ(beyond->GetPointData()->GetArray("element")->GetRange()[1], -1.0);
  EXPECT_TRUE(std::isnan(beyond->GetPointData()->GetArray("depth")->GetTuple1(pixelAt({ 278, 0, 279 }))));
}

TEST_F(CornellBox, SliceRejectsADirectionOutOfRange)
{
  vtkNew<vtkLightFieldSlice> slice;
  slice->SetInputConnection(builder->GetOutputPort(1));
  slice->SetDirection(100000);
  ErrorRecorder errors(slice);
  slice->Update();
  ASSERT_EQ(errors.Messages.size(), 1u);
  EXPECT_NE(errors.Messages[0].find("Direction 100000 is out of range"), std::string::npos) << errors.Messages[0];
}

TEST_F(CornellBox, EnergyTableBalancesEveryIteration)
{
  vtkNew<vtkLightFieldEnergy> energy;
  energy->SetInputConnection(builder->GetOutputPort(1));
  energy->Update();
  vtkTable* table = energy->GetOutput();
  const auto& ledger = field().solution.ledger;
  ASSERT_EQ(table->GetNumberOfRows(), static_cast<vtkIdType>(ledger.size()));
  for (const char* name : { "iteration", "emitted", "absorbed", "escaped", "unshot", "quadrature", "residual" })
  {
    ASSERT_NE(table->GetColumnByName(name), nullptr) << name;
  }
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    const double emitted = table->GetValueByName(row, "emitted").ToDouble();
    const double sum = table->GetValueByName(row, "absorbed").ToDouble() +
      table->GetValueByName(row, "escaped").ToDouble() + table->GetValueByName(row, "unshot").ToDouble() +
      table->GetValueByName(row, "quadrature").ToDouble();
    EXPECT_NEAR(sum, emitted, 1e-6 * emitted) << "iteration " << row;
  }
  const vtkIdType lastRow = table->GetNumberOfRows() - 1;
  EXPECT_LT(table->GetValueByName(lastRow, "residual").ToDouble(), field().parameters.tolerance);
  EXPECT_GT(table->GetValueByName(lastRow, "escaped").ToDouble(), 0.0) << "the box is open at the front";
}

TEST_F(CornellBox, ToneMapIsThePngToneMap)
{
  vtkNew<vtkLightFieldToneMap> toneMap;
  toneMap->SetInputConnection(builder->GetOutputPort(0));
  toneMap->SetExposure(-1.5);
  toneMap->Update();
  auto* output = vtkPolyData::SafeDownCast(toneMap->GetOutput());
  auto* colours = vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetScalars());
  ASSERT_NE(colours, nullptr);
  EXPECT_STREQ(colours->GetName(), "srgb");
  vtkDataArray* radiance = output->GetPointData()->GetArray("radiance");
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_EQ(colours->GetTypedComponent(p, c),
        vlf::toSrgb8(static_cast<float>(radiance->GetComponent(p, c)), -1.5));
    }
  }

  toneMap->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "radiance_front");
  toneMap->Update();
  output = vtkPolyData::SafeDownCast(toneMap->GetOutput());
  ASSERT_NE(output->GetCellData()->GetArray("srgb"), nullptr);
  EXPECT_EQ(output->GetCellData()->GetScalars()->GetNumberOfTuples(), output->GetNumberOfCells());
}

TEST_F(CornellBox, ReaderLoadsWhatBuildSaved)
{
  const std::filesystem::path file = savedField("vlf_test_vtk_field.vdb");
  const vtkSmartPointer<vtkLightFieldReader> fieldReader = fieldReaderOf(file);
  fieldReader->Update();
  std::filesystem::remove(file);
  ASSERT_TRUE(fieldReader->GetField()->HasField());
  vtkDataArray* loaded = fieldReader->GetElementMesh()->GetCellData()->GetArray("radiance_front");
  vtkDataArray* built = builder->GetElementMesh()->GetCellData()->GetArray("radiance_front");
  ASSERT_EQ(loaded->GetNumberOfTuples(), built->GetNumberOfTuples());
  for (vtkIdType e = 0; e < built->GetNumberOfTuples(); ++e)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(loaded->GetComponent(e, c), built->GetComponent(e, c), 1e-6 * (1.0 + built->GetComponent(e, c)));
    }
  }
}

// The subfields of a loaded field are decoded when a filter first needs them:
// a file made on purpose gets past the reader and is refused there, as an
// error of that filter naming the file.
TEST_F(CornellBox, AFieldWhosePairGridsAreInconsistentIsRefusedByTheFilterThatReadsThem)
{
  const std::filesystem::path raw = std::filesystem::temp_directory_path() / "vlf_test_vtk_raw.vdb";
  const std::filesystem::path made = std::filesystem::temp_directory_path() / "vlf_test_vtk_made.vdb";
  vlf::FieldFileOptions uncompressed;
  uncompressed.compress = false;
  vlf::saveLightField(field(), scene(), raw, uncompressed);
  std::ifstream in(raw, std::ios::binary);
  const std::optional<std::string> bytes = vlf::tests::withACrossingOf(
    std::int32_t(field().elements.size()) + 5, std::string(std::istreambuf_iterator<char>(in), {}), field());
  std::filesystem::remove(raw);
  ASSERT_TRUE(bytes) << "the first leaf of pair_00000 is not where OpenVDB 10 writes it";
  std::ofstream(made, std::ios::binary) << *bytes;

  const vtkSmartPointer<vtkLightFieldReader> fieldReader = fieldReaderOf(made);
  vtkNew<vtkLightFieldSlice> slice;
  slice->SetInputConnection(fieldReader->GetOutputPort(1));
  vtkNew<vtkLightFieldProbe> probe;
  probe->SetInputConnection(fieldReader->GetOutputPort(1));
  probe->SetPoint(278, 273, 279);
  ErrorRecorder readerErrors(fieldReader), sliceErrors(slice), probeErrors(probe);
  slice->Update();
  probe->Update();
  std::filesystem::remove(made);
  EXPECT_TRUE(readerErrors.Messages.empty());
  for (const ErrorRecorder* errors : { &sliceErrors, &probeErrors })
  {
    ASSERT_EQ(errors->Messages.size(), 1u);
    EXPECT_NE(errors->Messages[0].find(made.string()), std::string::npos) << errors->Messages[0];
    EXPECT_NE(errors->Messages[0].find("names element"), std::string::npos) << errors->Messages[0];
  }
}

// With nothing on its input (ParaView's File > Open), the reader reads the
// scene itself: SceneFileName, else the .obj or .vtp of the field's name beside it.
TEST_F(CornellBox, ReaderWithoutAnInputReadsTheSceneBesideTheFieldOrNamed)
{
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "vlf_test_vtk_beside";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::filesystem::path field = folder / "box.vdb";
  vlf::saveLightField(this->field(), scene(), field);
  vtkNew<vtkLightFieldReader> fieldReader;
  fieldReader->SetFileName(field.c_str());
  ErrorRecorder errors(fieldReader);
  fieldReader->Update();
  ASSERT_EQ(errors.Messages.size(), 1u);
  EXPECT_NE(errors.Messages[0].find(field.string()), std::string::npos) << errors.Messages[0];
  EXPECT_NE(errors.Messages[0].find("box.obj"), std::string::npos) << errors.Messages[0];
  EXPECT_FALSE(fieldReader->GetField()->HasField());

  fieldReader->SetSceneFileName(cornellBoxPath.c_str());
  fieldReader->Update();
  EXPECT_EQ(fieldReader->GetElementMesh()->GetNumberOfCells(), builder->GetElementMesh()->GetNumberOfCells());

  fieldReader->SetSceneFileName("");
  std::filesystem::copy_file(cornellBoxPath, folder / "box.obj");
  std::filesystem::copy_file(VLF_DATA_DIR "/scenes/cornell-box.mtl", folder / "cornell-box.mtl");
  fieldReader->Update();
  std::filesystem::remove_all(folder);
  EXPECT_EQ(errors.Messages.size(), 1u);
  EXPECT_EQ(fieldReader->GetElementMesh()->GetNumberOfCells(), builder->GetElementMesh()->GetNumberOfCells());
  EXPECT_TRUE(fieldReader->GetField()->HasField());
}

TEST_F(CornellBox, ReaderRejectsAFieldOfAnotherScene)
{
  const std::filesystem::path file = savedField("vlf_test_vtk_foreign.vdb");
  vtkNew<vtkLightFieldReader> fieldReader;
  fieldReader->SetInputData(vlf::polyDataFromScene(vlf::scenes::furnaceBox(0.5, 1.0)));
  fieldReader->SetFileName(file.c_str());
  ErrorRecorder errors(fieldReader);
  fieldReader->Update();
  std::filesystem::remove(file);
  ASSERT_EQ(errors.Messages.size(), 1u);
  EXPECT_NE(errors.Messages[0].find(file.string()), std::string::npos) << errors.Messages[0];
  EXPECT_FALSE(fieldReader->GetField()->HasField());
}

namespace
{
// A filter whose core work is the function it is given, for RunCore alone.
class CoreWork : public vtkLightFieldAlgorithm
{
public:
  static CoreWork* New();
  vtkTypeMacro(CoreWork, vtkLightFieldAlgorithm);
  std::function<void()> Work;
  int Run() { return this->RunCore(this->Work); }

protected:
  CoreWork() = default;
};
vtkStandardNewMacro(CoreWork);
}

TEST(Algorithm, RunCoreReportsTheCoresErrorsAndNamesParametersAsProperties)
{
  vtkNew<CoreWork> filter;
  ErrorRecorder errors(filter);
  filter->Work = [] { throw vlf::ParameterError("elementSize", "-1: must be a positive length"); };
  EXPECT_EQ(filter->Run(), 0);
  filter->Work = [] { throw vlf::InputError("scene.obj: no emitter"); };
  EXPECT_EQ(filter->Run(), 0);
  filter->Work = [] { throw std::runtime_error("Embree: scene build failed"); };
  EXPECT_EQ(filter->Run(), 0);
  filter->Work = [] {};
  EXPECT_EQ(filter->Run(), 1);
  ASSERT_EQ(errors.Messages.size(), 3u);
  EXPECT_NE(errors.Messages[0].find("ElementSize -1: must be a positive length"), std::string::npos)
    << errors.Messages[0];
  EXPECT_EQ(errors.Messages[0].find("elementSize"), std::string::npos) << errors.Messages[0];
  EXPECT_NE(errors.Messages[1].find("scene.obj: no emitter"), std::string::npos) << errors.Messages[1];
  EXPECT_NE(errors.Messages[2].find("Embree: scene build failed"), std::string::npos) << errors.Messages[2];
}

// The slice's extent is known before any field is read: downstream image
// filters ask for it in their information pass.
TEST_F(CornellBox, SliceGivesItsWholeExtentBeforeTheFieldIsRead)
{
  const std::filesystem::path file = savedField("vlf_test_vtk_extent.vdb");
  const vtkSmartPointer<vtkLightFieldReader> fieldReader = fieldReaderOf(file);
  vtkNew<vtkLightFieldSlice> slice;
  slice->SetInputConnection(fieldReader->GetOutputPort(1));
  slice->UpdateInformation();
  EXPECT_FALSE(fieldReader->GetField()->HasField());
  const int n = field().parameters.resolution;
  vtkInformation* info = slice->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
  const int* extent = info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  EXPECT_EQ(std::vector<int>(extent, extent + 6), (std::vector<int>{ 0, n - 1, 0, n - 1, 0, 0 }));
  slice->Update();
  std::filesystem::remove(file);
  EXPECT_EQ(slice->GetOutput()->GetDimensions()[0], n);

  // From the builder too, before it builds.
  vtkNew<vtkLightFieldBuilder> unbuilt;
  unbuilt->SetInputConnection(reader->GetOutputPort());
  unbuilt->SetResolution(24);
  vtkNew<vtkLightFieldSlice> sliceOfUnbuilt;
  sliceOfUnbuilt->SetInputConnection(unbuilt->GetOutputPort(1));
  sliceOfUnbuilt->UpdateInformation();
  EXPECT_FALSE(unbuilt->GetField()->HasField());
  const int* planned = sliceOfUnbuilt->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  ASSERT_NE(planned, nullptr);
  EXPECT_EQ(planned[1], 23);
}
