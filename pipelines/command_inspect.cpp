// vlf inspect FIELD.vdb --scene SCENE: one diagnostic of a stored field, as
// a picture for people (PNG) or as data for ParaView (.vti, .vtp, .csv).
#include "io/atomic_file.h"
#include "commands.h"
#include "util/error.h"
#include "chart_png.h"
#include "scene_vtk.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLightFieldEnergy.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldProbe.h"
#include "vtkLightFieldReader.h"
#include "vtkLightFieldSlice.h"
#include "vtkLightFieldToneMap.h"
#include "vtkVLFSceneConversion.h"

#include <vtkDelimitedTextWriter.h>
#include <vtkImageData.h>
#include <vtkDataArray.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>

namespace vlf::cli {

namespace {

constexpr int minimumPngWidth = 512;

std::string extensionOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

// The tone-mapped `array` of an image as an 8-bit RGB picture, each pixel
// repeated `factor` times both ways, mirrored left to right if asked.
vtkSmartPointer<vtkImageData> pictureOf(vtkImageData* image, const char* array, double exposure, bool mirror,
                                        int factor) {
  vtkNew<vtkLightFieldToneMap> toneMap;
  toneMap->SetInputData(image);
  toneMap->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  toneMap->SetExposure(exposure);
  toneMap->Update();
  vtkDataArray* colours = vtkImageData::SafeDownCast(toneMap->GetOutput())->GetPointData()->GetScalars();
  int dimensions[3];
  image->GetDimensions(dimensions);
  auto picture = vtkSmartPointer<vtkImageData>::New();
  picture->SetDimensions(dimensions[0] * factor, dimensions[1] * factor, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(picture->GetScalarPointer());
  for (int y = 0; y < dimensions[1] * factor; ++y)
    for (int x = 0; x < dimensions[0] * factor; ++x) {
      const int column = mirror ? dimensions[0] - 1 - x / factor : x / factor;
      const vtkIdType source = vtkIdType(y / factor) * dimensions[0] + column;
      for (int channel = 0; channel < 3; ++channel)
        *pixels++ = static_cast<unsigned char>(colours->GetComponent(source, channel));
    }
  return picture;
}

// Small images are magnified by whole pixels, so that a 64 x 64 slice is not
// a speck on the screen.
void writeImagePng(vtkImageData* image, const char* array, double exposure, bool mirror, const std::string& path,
                   VtkMessages& messages) {
  const int factor = std::max(1, (minimumPngWidth + image->GetDimensions()[0] - 1) / image->GetDimensions()[0]);
  vtkNew<vtkPNGWriter> png;
  png->SetInputData(pictureOf(image, array, exposure, mirror, factor));
  writeAtomically(path, messages, [&](const char* name) {
    png->SetFileName(name);
    png->Write();
    return png->GetErrorCode() == 0;
  });
}

void writeEnergyChartPng(vtkTable* energy, const std::string& path, VtkMessages& messages) {
  vtkNew<vtkLightFieldEnergyChart> chart;
  chart->SetEnergyTable(energy);
  writeChartPng(chart, 900, 600, path, messages);
}

} // namespace

void addInspectCommand(CLI::App& app) {
  struct Options {
    std::string field, scene, output;
    std::optional<int> direction;
    std::optional<std::string> directionNear, probe;
    bool energy = false;
    int crossing = 0;
    double exposure = 0.0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "inspect", "Look inside a field file: a slice of one subfield (--direction, --direction-near), the radiance "
                 "arriving at a point from each direction (--probe) or the energy ledger (--energy)");
  command->add_option("field", o->field, "Field file (.vdb) written by vlf build")->required();
  command->add_option("--scene", o->scene, "The scene the field was built for (.obj or .vtp)")->required();
  auto* direction = command->add_option("--direction", o->direction, "Slice: the direction of the field's set with this index");
  auto* near = command->add_option("--direction-near", o->directionNear, "Slice: the direction nearest x,y,z");
  auto* crossing = command->add_option("--crossing", o->crossing,
                                       "Slice: which crossing along each ray, from 0 (the first); -1 the last")
                       ->capture_default_str();
  auto* probe = command->add_option("--probe", o->probe, "The radiance arriving at x,y,z from each direction");
  auto* energy = command->add_flag("--energy", o->energy, "The energy ledger of the propagation");
  direction->excludes(near)->excludes(probe)->excludes(energy);
  near->excludes(probe)->excludes(energy);
  probe->excludes(energy);
  crossing->excludes(probe)->excludes(energy);
  command->add_option("-o,--output", o->output,
                      "Output: a slice as .png or .vti, a probe as .png (latitude-longitude) or .vtp (sphere), "
                      "the energy as .png (chart) or .csv")
      ->required();
  command->add_option("--exposure", o->exposure, "Exposure in stops (EV) of the PNG pictures")->capture_default_str();

  command->callback([o] {
    const bool slice = o->direction || o->directionNear;
    if (!slice && !o->probe && !o->energy)
      throw InputError("nothing to inspect: give --direction, --direction-near, --probe or --energy");
    const std::string extension = extensionOf(o->output);
    const char* kinds = slice ? ".png or .vti" : o->probe ? ".png or .vtp" : ".png or .csv";
    const std::string data = slice ? ".vti" : o->probe ? ".vtp" : ".csv";
    if (extension != ".png" && extension != data)
      throw InputError("-o " + o->output + ": " + (slice ? "a slice" : o->probe ? "a probe" : "the energy ledger") +
                       " is written as " + kinds);
    if (!std::isfinite(o->exposure)) throw InputError("--exposure: must be a finite number of stops");
    glm::dvec3 near(0.0), point(0.0);
    if (o->directionNear) {
      near = parseVector("--direction-near", *o->directionNear);
      if (!(glm::length(near) > 0.0)) throw InputError("--direction-near " + *o->directionNear + ": not a direction (zero)");
    }
    if (o->probe) point = parseVector("--probe", *o->probe);
    checkWritable(o->output);

    VtkMessages messages;
    vtkNew<vtkLightFieldReader> reader;
    reader->SetInputData(polyDataFromScene(loadSceneFile(o->scene)));
    reader->SetFileName(o->field.c_str());
    update(reader, messages, "");
    vtkLightFieldDataObject* field = reader->GetField();

    if (slice) {
      if (o->direction && (*o->direction < 0 || *o->direction >= field->GetNumberOfDirections()))
        throw InputError("--direction " + std::to_string(*o->direction) + ": the field has " +
                         std::to_string(field->GetNumberOfDirections()) + " directions (0 to " +
                         std::to_string(field->GetNumberOfDirections() - 1) + ")");
      vtkNew<vtkLightFieldSlice> filter;
      filter->SetInputConnection(reader->GetOutputPort(1));
      if (o->direction) filter->SetDirection(*o->direction);
      else filter->SetDirectionNear(near.x, near.y, near.z);
      filter->SetCrossingIndex(o->crossing);
      update(filter, messages, "");
      if (extension == ".png") {
        // The picture is the window as seen looking along the direction: with
        // u to the right and v up that holds when u x v points away (-d).
        vtkImageData* image = filter->GetOutput();
        vtkMatrix3x3* axes = image->GetDirectionMatrix();
        const glm::dvec3 u(axes->GetElement(0, 0), axes->GetElement(1, 0), axes->GetElement(2, 0));
        const glm::dvec3 v(axes->GetElement(0, 1), axes->GetElement(1, 1), axes->GetElement(2, 1));
        const glm::dvec3 d(axes->GetElement(0, 2), axes->GetElement(1, 2), axes->GetElement(2, 2));
        writeImagePng(image, "radiance", o->exposure, glm::dot(glm::cross(u, v), d) > 0.0,
                      o->output, messages);
      } else {
        vtkNew<vtkXMLImageDataWriter> writer;
        writer->SetInputConnection(filter->GetOutputPort());
        writeAtomically(o->output, messages, [&](const char* name) {
          writer->SetFileName(name);
          return writer->Write() == 1;
        });
      }
    } else if (o->probe) {
      vtkNew<vtkLightFieldProbe> filter;
      filter->SetInputConnection(reader->GetOutputPort(1));
      filter->SetPoint(point.x, point.y, point.z);
      // A sphere a twentieth of the scene across, to be seen with the scene.
      filter->SetRadius(0.05 * reader->GetElementMesh()->GetLength());
      update(filter, messages, "");
      if (extension == ".png") {
        writeImagePng(filter->GetImageOutput(), "incoming_radiance", o->exposure, false, o->output, messages);
      } else {
        vtkNew<vtkXMLPolyDataWriter> writer;
        writer->SetInputConnection(filter->GetOutputPort(0));
        writeAtomically(o->output, messages, [&](const char* name) {
          writer->SetFileName(name);
          return writer->Write() == 1;
        });
      }
    } else {
      vtkNew<vtkLightFieldEnergy> filter;
      filter->SetInputConnection(reader->GetOutputPort(1));
      update(filter, messages, "");
      if (extension == ".png") {
        writeEnergyChartPng(filter->GetOutput(), o->output, messages);
      } else {
        vtkNew<vtkDelimitedTextWriter> writer;
        writer->SetInputConnection(filter->GetOutputPort());
        writer->SetFieldDelimiter(",");
        writer->SetUseStringDelimiter(false);
        writeAtomically(o->output, messages, [&](const char* name) {
          writer->SetFileName(name);
          return writer->Write() == 1;
        });
      }
    }
    std::cout << "wrote " << o->output << "\n";
  });
}

} // namespace vlf::cli
