// `vlf view`, `vlf inspect` and `vlf python` as a user runs them: exit
// status, messages and the files they write. ctest runs them with no X
// display, so that they draw through EGL.
#include "vtkVLFSceneConversion.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include "io/image.h"
#include "scenes_for_tests.h"
#include "vtk_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace
{

const std::string cornellBox = cornellBoxPath;
const std::string cornellCamera = "--eye 278,273,-800 --at 278,273,0 --up 0,1,0 --fov 39.3077";

// Mean of each channel over the columns [x0, x1) of the image, all rows.
glm::dvec3 meanColour(vtkImageData* image, double x0 = 0.0, double x1 = 1.0)
{
  int dimensions[3];
  image->GetDimensions(dimensions);
  vtkDataArray* pixels = image->GetPointData()->GetScalars();
  glm::dvec3 sum(0.0);
  int count = 0;
  for (int y = 0; y < dimensions[1]; ++y)
  {
    for (int x = int(x0 * dimensions[0]); x < int(x1 * dimensions[0]); ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += pixels->GetComponent(vtkIdType(y) * dimensions[0] + x, c);
      }
      ++count;
    }
  }
  return sum / double(count);
}

// How many pixels are within `levels` of `colour` in every channel.
int pixelsNear(vtkImageData* image, const glm::dvec3& colour, double levels)
{
  vtkDataArray* pixels = image->GetPointData()->GetScalars();
  int count = 0;
  for (vtkIdType p = 0; p < pixels->GetNumberOfTuples(); ++p)
  {
    bool near = true;
    for (int c = 0; c < 3; ++c)
    {
      near = near && std::abs(pixels->GetComponent(p, c) - colour[c]) <= levels;
    }
    count += near;
  }
  return count;
}

class Commands : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    folder = fs::temp_directory_path() / ("vlf_test_vtk_commands_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    field = folder / "cornell.vdb";
    const Outcome build = runVlf("build " + cornellBox + " --quality draft -o " + field.string());
    ASSERT_EQ(build.status, 0) << build.output;
  }
  static void TearDownTestSuite() { fs::remove_all(folder); }

  static std::string inspect(const std::string& arguments)
  {
    return "inspect " + field.string() + " --scene " + cornellBox + " " + arguments;
  }

  static fs::path folder, field;
};
fs::path Commands::folder, Commands::field;

} // namespace

TEST_F(Commands, ViewOffscreenShowsTheCornellBoxInItsColours)
{
  const fs::path shot = folder / "shot.png";
  const Outcome run = runVlf("view " + cornellBox + " --quality draft " + cornellCamera + " --size 256x256 --offscreen -o " +
    shot.string());
  ASSERT_EQ(run.status, 0) << run.output;
  auto image = readPng(shot);
  EXPECT_EQ(image->GetDimensions()[0], 256);
  EXPECT_EQ(image->GetDimensions()[1], 256);
  const glm::dvec3 all = meanColour(image);
  EXPECT_GT(all.r + all.g + all.b, 3 * 40.0) << "not black";
  // Looking along +z, the red wall (x = 556) is on the left, the green one on the right.
  const glm::dvec3 left = meanColour(image, 0.02, 0.12), right = meanColour(image, 0.88, 0.98);
  // The light is yellowish (Ke 17, 12, 4), so green leads red by less.
  EXPECT_GT(left.r, 2.0 * left.g);
  EXPECT_GT(right.g, 1.2 * right.r);
  EXPECT_GT(right.g, 2.0 * right.b);
}

TEST_F(Commands, ViewColoursAreThePngToneMapOfTheRadiance)
{
  // Inside the white furnace the radiance is 2 everywhere, so every pixel is
  // the PNG tone map of 2 at the exposure: lighting, shading or a colour map
  // would show.
  const fs::path scene = folder / "furnace.vtp", shot = folder / "furnace.png";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(vlf::polyDataFromScene(vlf::scenes::furnaceBox(0.5, 1.0)));
  writer->SetFileName(scene.c_str());
  ASSERT_EQ(writer->Write(), 1);
  const Outcome run = runVlf("view " + scene.string() +
    " --quality draft --tolerance 1e-6 --eye 0.5,0.5,0.3 --at 0.5,0.5,1 --fov 60 --size 96x96 --exposure -2 "
    "--offscreen -o " + shot.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const int expected = vlf::toSrgb8(2.0f, -2.0);
  auto image = readPng(shot);
  vtkDataArray* pixels = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < pixels->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(pixels->GetComponent(p, c), expected, 1.0) << "pixel " << p;
    }
  }
}

TEST_F(Commands, ViewOfAMissingSceneFailsWithStatusTwo)
{
  const fs::path shot = folder / "never.png";
  const Outcome run = runVlf("view " + (folder / "missing.obj").string() + " --offscreen -o " + shot.string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("missing.obj"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(shot));
}

TEST_F(Commands, ViewIntoAMissingFolderFailsBeforeBuilding)
{
  const Outcome run = runVlf("view " + cornellBox + " --offscreen -o " + (folder / "nowhere" / "shot.png").string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("nowhere"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("tracing"), std::string::npos) << "no build before the output is known writable";
}

TEST_F(Commands, InspectWritesASliceAsPictureAndAsImageData)
{
  const fs::path png = folder / "slice.png", vti = folder / "slice.vti";
  // Straight down, the first crossing is the ceiling: its lit inner face.
  Outcome run = runVlf(inspect("--direction-near 0,-1,0 -o " + png.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  // The direction chosen is said, near the one asked for.
  const std::size_t said = run.output.find("d = (");
  ASSERT_NE(said, std::string::npos) << run.output;
  double d[3];
  ASSERT_EQ(std::sscanf(run.output.c_str() + said, "d = (%lf, %lf, %lf)", d, d + 1, d + 2), 3) << run.output;
  EXPECT_LT(d[1], -0.99);
  // 64 rays at 8 screen pixels each, with room for the title, the axes and
  // the colour bar (command_inspect.cpp's margins: 90 left, 190 right, 70
  // below and above).
  auto picture = readPng(png);
  EXPECT_EQ(picture->GetDimensions()[0], 90 + 512 + 190);
  EXPECT_EQ(picture->GetDimensions()[1], 70 + 512 + 70);
  EXPECT_GT(meanColour(picture).r, 5.0);

  run = runVlf(inspect("--direction 7 -o " + vti.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(vti.c_str());
  reader->Update();
  vtkImageData* slice = reader->GetOutput();
  EXPECT_EQ(slice->GetDimensions()[0], 64);
  EXPECT_EQ(slice->GetDimensions()[1], 64);
  for (const char* name : { "radiance", "radiance_reverse", "depth", "element", "crossings" })
  {
    EXPECT_NE(slice->GetPointData()->GetArray(name), nullptr) << name;
  }
  EXPECT_GT(slice->GetPointData()->GetArray("crossings")->GetRange()[1], 1.0);
}

TEST_F(Commands, InspectWritesAProbeAsPictureAndAsSphere)
{
  const fs::path png = folder / "probe.png", vtp = folder / "probe.vtp";
  Outcome run = runVlf(inspect("--probe 278,273,279 -o " + png.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("probe: the radiance arriving at (278, 273, 279)"), std::string::npos) << run.output;
  // 128 x 64 directions at 4 screen pixels each, in the margins of a slice.
  auto picture = readPng(png);
  EXPECT_EQ(picture->GetDimensions()[0], 90 + 512 + 190);
  EXPECT_EQ(picture->GetDimensions()[1], 70 + 256 + 70);
  // The top rows look up at the ceiling and the light: the brightest part.
  const int width = picture->GetDimensions()[0];
  vtkDataArray* pixels = picture->GetPointData()->GetScalars();
  double top = 0.0, bottom = 0.0;
  for (int x = 90; x < 90 + 512; ++x)
  {
    top += pixels->GetComponent(vtkIdType(70 + 255) * width + x, 0);
    bottom += pixels->GetComponent(vtkIdType(70) * width + x, 0);
  }
  EXPECT_GT(top, bottom);

  run = runVlf(inspect("--probe 278,273,279 -o " + vtp.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 300);
  EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("incoming_radiance"), nullptr);
}

TEST_F(Commands, InspectWritesTheEnergyAsChartAndAsTable)
{
  const fs::path png = folder / "energy.png", csv = folder / "energy.csv";
  Outcome run = runVlf(inspect("--energy -o " + png.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  const vtkSmartPointer<vtkImageData> chart = readPng(png);
  EXPECT_EQ(chart->GetDimensions()[0], 1000);
  // Drawn, not blank: mostly the white background, and the curves in their
  // colours (emitted, escaped, residual) across the chart, each over far more
  // pixels than its sample in the legend (measured: 670 to 1200 pixels each,
  // 80% of the picture white).
  EXPECT_GT(pixelsNear(chart, { 255, 255, 255 }, 0), chart->GetNumberOfPoints() / 2);
  for (const glm::dvec3& curve : { glm::dvec3(230, 160, 30), glm::dvec3(60, 130, 200), glm::dvec3(40, 160, 70) })
  {
    EXPECT_GT(pixelsNear(chart, curve, 40), 300) << curve.r << "," << curve.g << "," << curve.b;
  }

  run = runVlf(inspect("--energy -o " + csv.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  std::ifstream in(csv);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "iteration,emitted,absorbed,escaped,unshot,quadrature,residual");
  EXPECT_EQ(first.rfind("0,", 0), 0u) << first;
}

TEST_F(Commands, InspectOfABadPathFailsWithStatusTwoAndWritesNothing)
{
  const fs::path output = folder / "never.csv";
  Outcome run = runVlf("inspect " + (folder / "missing.vdb").string() + " --scene " + cornellBox + " --energy -o " +
    output.string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("missing.vdb"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(output));

  run = runVlf(inspect("--energy -o " + (folder / "nowhere" / "energy.csv").string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("nowhere"), std::string::npos) << run.output;

  run = runVlf(inspect("--direction 100000 -o " + (folder / "slice.vti").string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("the field has 300 directions"), std::string::npos) << run.output;

  run = runVlf(inspect("--energy -o " + (folder / "energy.txt").string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find(".png or .csv"), std::string::npos) << run.output;
}

TEST(PythonCommand, AMissingScriptFailsWithStatusTwo)
{
  const Outcome run = runVlf("python /nonexistent/script.py");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("/nonexistent/script.py"), std::string::npos) << run.output;
}

TEST(PythonCommand, ScriptsImportVlfvtkAndGetTheirArguments)
{
  const fs::path script = fs::temp_directory_path() / "vlf_test_vtk_python.py";
  std::ofstream(script) << "import sys, vlfvtk\n"
                           "assert sys.argv[1:] == ['-o', 'x y'], sys.argv\n"
                           "print(vlfvtk.vtkLightFieldBuilder().GetClassName())\n";
  const Outcome run = runVlf("python " + script.string() + " -o 'x y'");
  fs::remove(script);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("vtkLightFieldBuilder"), std::string::npos) << run.output;
}
