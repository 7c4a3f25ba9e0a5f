// vlf inspect FIELD.vdb --scene SCENE: one diagnostic of a stored field, as
// a picture for people (PNG: a title saying what and where, axes, a colour
// bar with units) or as data for ParaView (.vti, .vtp, .csv).
#include "io/atomic_file.h"
#include "commands.h"
#include "util/error.h"
#include "chart_png.h"
#include "scene_vtk.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLightFieldEnergy.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldPictureChart.h"
#include "vtkLightFieldProbe.h"
#include "vtkLightFieldReader.h"
#include "vtkLightFieldSlice.h"
#include "vtkVLFSceneConversion.h"

#include <vtkAxis.h>
#include <vtkDataArray.h>
#include <vtkDelimitedTextWriter.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace vlf::cli {

namespace {

struct InspectOptions {
  std::string field, scene, output;
  std::optional<int> direction;
  std::optional<std::string> directionNear, probe;
  bool energy = false;
  int crossing = 0;
  double exposure = 0.0;
};

// What the checked options ask for.
struct InspectRequest {
  enum class Kind { slice, probe, energy } kind = Kind::energy;
  bool png = false;
  glm::dvec3 near{0.0}, point{0.0};
};

// The image's part of a picture is at least this wide, in whole screen
// pixels per image pixel, so that a 64 x 64 slice is not a speck.
constexpr int minimumPlotWidth = 512;
// Room around it for the title (two lines), the axes' labels and the colour bar.
constexpr int marginLeft = 90, marginRight = 190, marginBottom = 70, marginTop = 70;

std::string extensionOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

std::string formatVector(const glm::dvec3& v, const char* format = "%.4g") {
  std::string text = "(";
  char number[32];
  for (int k = 0; k < 3; ++k) {
    // Rounding noise is not a sign: no "-0.000".
    std::snprintf(number, sizeof number, format, std::abs(v[k]) < 1e-9 ? 0.0 : v[k]);
    text += std::string(number) + (k < 2 ? ", " : ")");
  }
  return text;
}

void addInspectOptions(CLI::App& command, InspectOptions& o) {
  command.add_option("field", o.field, "Field file (.vdb) written by vlf build")->required();
  command.add_option("--scene", o.scene, "The scene the field was built for (.obj or .vtp)")->required();
  auto* direction = command.add_option("--direction", o.direction, "Slice: the direction of the field's set with this index");
  auto* near = command.add_option("--direction-near", o.directionNear, "Slice: the direction nearest x,y,z");
  auto* crossing = command.add_option("--crossing", o.crossing,
                                      "Slice: which crossing along each ray, from 0 (the first); -1 the last")
                       ->capture_default_str();
  auto* probe = command.add_option("--probe", o.probe, "The radiance arriving at x,y,z (scene units) from each direction");
  auto* energy = command.add_flag("--energy", o.energy, "The energy ledger of the propagation");
  direction->excludes(near)->excludes(probe)->excludes(energy);
  near->excludes(probe)->excludes(energy);
  probe->excludes(energy);
  crossing->excludes(probe)->excludes(energy);
  command.add_option("-o,--output", o.output,
                     "Output: a slice as .png or .vti, a probe as .png (latitude-longitude) or .vtp (sphere), "
                     "the energy as .png (chart) or .csv; each picture has a title, axes and a colour bar")
      ->required();
  command.add_option("--exposure", o.exposure, "Exposure in stops (EV) of the PNG pictures")->capture_default_str();
}

InspectRequest checkInspectOptions(const InspectOptions& o) {
  InspectRequest request;
  const bool slice = o.direction || o.directionNear;
  if (!slice && !o.probe && !o.energy)
    throw InputError("nothing to inspect: give --direction, --direction-near, --probe or --energy");
  using Kind = InspectRequest::Kind;
  request.kind = slice ? Kind::slice : o.probe ? Kind::probe : Kind::energy;
  const std::string extension = extensionOf(o.output);
  const char* kinds = slice ? ".png or .vti" : o.probe ? ".png or .vtp" : ".png or .csv";
  const std::string data = slice ? ".vti" : o.probe ? ".vtp" : ".csv";
  if (extension != ".png" && extension != data)
    throw InputError("-o " + o.output + ": " + (slice ? "a slice" : o.probe ? "a probe" : "the energy ledger") +
                     " is written as " + kinds);
  request.png = extension == ".png";
  if (!std::isfinite(o.exposure)) throw InputError("--exposure: must be a finite number of stops");
  if (o.directionNear) {
    request.near = parseVector("--direction-near", *o.directionNear);
    if (!(glm::length(request.near) > 0.0))
      throw InputError("--direction-near " + *o.directionNear + ": not a direction (zero)");
  }
  if (o.probe) request.point = parseVector("--probe", *o.probe);
  checkWritable(o.output);
  return request;
}

// Writes `chart` with its image part `columns` x `rows` image pixels, each a
// whole number of screen pixels.
void writePictureChart(vtkLightFieldPictureChart* chart, int columns, int rows, const std::string& path,
                       VtkMessages& messages) {
  const int factor = std::max(1, (minimumPlotWidth + columns - 1) / columns);
  chart->SetPlotRectangle(marginLeft, marginBottom, float(columns * factor), float(rows * factor));
  writeChartPng(chart, marginLeft + columns * factor + marginRight, marginBottom + rows * factor + marginTop, path,
                messages);
}

glm::dvec3 column(vtkMatrix3x3* axes, int k) {
  return {axes->GetElement(0, k), axes->GetElement(1, k), axes->GetElement(2, k)};
}

std::string crossingPhrase(int crossing) {
  if (crossing == 0) return "the first surface each ray meets";
  if (crossing == -1) return "the last surface each ray meets";
  return crossing > 0 ? "crossing " + std::to_string(crossing) + " of each ray (0: the first)"
                      : "crossing " + std::to_string(crossing) + " of each ray (-1: the last)";
}

// The slice as seen looking along its direction d: the picture's right is
// u and its up v when u x v points away (-d), else its right is -u. Each
// axis reads the position of a ray along its vector, in scene units.
void writeSlicePng(vtkImageData* slice, int directions, int crossing, double exposure, const std::string& path,
                   VtkMessages& messages) {
  vtkMatrix3x3* axes = slice->GetDirectionMatrix();
  const glm::dvec3 u = column(axes, 0), v = column(axes, 1), d = column(axes, 2);
  const bool mirror = glm::dot(glm::cross(u, v), d) > 0.0;
  const glm::dvec3 right = mirror ? -u : u;
  const glm::dvec3 origin(slice->GetOrigin()[0], slice->GetOrigin()[1], slice->GetOrigin()[2]);
  const double spacing = slice->GetSpacing()[0];
  const int n = slice->GetDimensions()[0], m = slice->GetDimensions()[1];
  vtkDataArray* radiance = slice->GetPointData()->GetArray("radiance");
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(n, m, 1);
  picture->SetSpacing(spacing, spacing, 1.0);
  picture->SetOrigin(glm::dot(origin, right) - (mirror ? (n - 1) * spacing : 0.0), glm::dot(origin, v), 0.0);
  vtkSmartPointer<vtkDataArray> shown = vtk::TakeSmartPointer(radiance->NewInstance());
  shown->SetName("radiance");
  shown->SetNumberOfComponents(3);
  shown->SetNumberOfTuples(vtkIdType(n) * m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      shown->SetTuple(vtkIdType(j) * n + i, vtkIdType(j) * n + (mirror ? n - 1 - i : i), radiance);
  picture->GetPointData()->AddArray(shown);

  const int id = int(slice->GetFieldData()->GetArray("direction_id")->GetTuple1(0));
  vtkNew<vtkLightFieldPictureChart> chart;
  chart->SetPicture(picture, "radiance", exposure);
  chart->SetTitle("Slice: radiance leaving " + crossingPhrase(crossing) + "\nalong d = " + formatVector(d, "%.3f") +
                  " (direction " + std::to_string(id) + " of " + std::to_string(directions) + "), seen looking along d");
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("position along " + formatVector(right, "%.3f") + " (scene units)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("position along " + formatVector(v, "%.3f") + " (scene units)");
  writePictureChart(chart, n, m, path, messages);
}

void writeProbePng(vtkImageData* image, const glm::dvec3& point, int directions, double exposure,
                   const std::string& path, VtkMessages& messages) {
  vtkNew<vtkLightFieldPictureChart> chart;
  chart->SetPicture(image, "incoming_radiance", exposure);
  chart->SetTitle("Probe: radiance arriving at " + formatVector(point) + "\nfrom each of " +
                  std::to_string(directions) + " directions, as seen from the point");
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("longitude of the line of sight (degrees): 0 along +z, 90 along -x");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("latitude (degrees): 90 along +y");
  writePictureChart(chart, image->GetDimensions()[0], image->GetDimensions()[1], path, messages);
}

// Writes a VTK data writer's output atomically.
template <class Writer>
void writeData(Writer* writer, const std::string& path, VtkMessages& messages) {
  writeAtomically(path, messages, [&](const char* name) {
    writer->SetFileName(name);
    return writer->Write() == 1;
  });
}

void inspectSlice(vtkLightFieldReader* reader, const InspectOptions& o, const InspectRequest& request,
                  VtkMessages& messages) {
  const int directions = int(reader->GetField()->GetNumberOfDirections());
  if (o.direction && (*o.direction < 0 || *o.direction >= directions))
    throw InputError("--direction " + std::to_string(*o.direction) + ": the field has " + std::to_string(directions) +
                     " directions (0 to " + std::to_string(directions - 1) + ")");
  vtkNew<vtkLightFieldSlice> filter;
  filter->SetInputConnection(reader->GetOutputPort(1));
  if (o.direction) filter->SetDirection(*o.direction);
  else filter->SetDirectionNear(request.near.x, request.near.y, request.near.z);
  filter->SetCrossingIndex(o.crossing);
  update(filter, messages, "");
  vtkImageData* slice = filter->GetOutput();
  const glm::dvec3 d = column(slice->GetDirectionMatrix(), 2);
  std::cout << "slice: direction " << int(slice->GetFieldData()->GetArray("direction_id")->GetTuple1(0)) << " of "
            << directions << ", d = " << formatVector(d, "%.6f") << ", " << crossingPhrase(o.crossing) << "\n";
  if (request.png) {
    writeSlicePng(slice, directions, o.crossing, o.exposure, o.output, messages);
  } else {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputConnection(filter->GetOutputPort());
    writeData(writer.Get(), o.output, messages);
  }
}

void inspectProbe(vtkLightFieldReader* reader, const InspectOptions& o, const InspectRequest& request,
                  VtkMessages& messages) {
  vtkNew<vtkLightFieldProbe> filter;
  filter->SetInputConnection(reader->GetOutputPort(1));
  filter->SetPoint(request.point.x, request.point.y, request.point.z);
  // A sphere a twentieth of the scene across, to be seen with the scene.
  filter->SetRadius(0.05 * reader->GetElementMesh()->GetLength());
  update(filter, messages, "");
  const int directions = int(reader->GetField()->GetNumberOfDirections());
  std::cout << "probe: the radiance arriving at " << formatVector(request.point, "%.6g") << " from each of "
            << directions << " directions\n";
  if (request.png) {
    writeProbePng(filter->GetImageOutput(), request.point, directions, o.exposure, o.output, messages);
  } else {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(filter->GetOutputPort(0));
    writeData(writer.Get(), o.output, messages);
  }
}

void inspectEnergy(vtkLightFieldReader* reader, const InspectOptions& o, const InspectRequest& request,
                   VtkMessages& messages) {
  vtkNew<vtkLightFieldEnergy> filter;
  filter->SetInputConnection(reader->GetOutputPort(1));
  update(filter, messages, "");
  if (request.png) {
    vtkNew<vtkLightFieldEnergyChart> chart;
    chart->SetEnergyTable(filter->GetOutput());
    writeChartPng(chart, 1000, 600, o.output, messages);
  } else {
    vtkNew<vtkDelimitedTextWriter> writer;
    writer->SetInputConnection(filter->GetOutputPort());
    writer->SetFieldDelimiter(",");
    writer->SetUseStringDelimiter(false);
    writeData(writer.Get(), o.output, messages);
  }
}

} // namespace

void addInspectCommand(CLI::App& app) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* command = app.add_subcommand(
      "inspect", "Look inside a field file: a slice of one subfield (--direction, --direction-near), the radiance "
                 "arriving at a point from each direction (--probe) or the energy ledger (--energy)");
  addInspectOptions(*command, *o);
  command->callback([o] {
    const InspectRequest request = checkInspectOptions(*o);
    VtkMessages messages;
    vtkNew<vtkLightFieldReader> reader;
    reader->SetInputData(polyDataFromScene(loadSceneFile(o->scene)));
    reader->SetFileName(o->field.c_str());
    update(reader, messages, "");
    switch (request.kind) {
    case InspectRequest::Kind::slice: inspectSlice(reader, *o, request, messages); break;
    case InspectRequest::Kind::probe: inspectProbe(reader, *o, request, messages); break;
    case InspectRequest::Kind::energy: inspectEnergy(reader, *o, request, messages); break;
    }
    std::cout << "wrote " << o->output << "\n";
  });
}

} // namespace vlf::cli
