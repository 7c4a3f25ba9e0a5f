// vlf view SCENE: the field's element mesh in VTK, coloured by radiance with
// the PNG tone map; interactive, or one frame off screen to a PNG. With
// --object, the dynamic object in its own radiance and the scene with its
// shadow and bounce (vtkLightFieldDynamicObject), dragged with the mouse, or
// along --animate keyframes off screen to numbered PNGs and an energy table.
#include "render/camera.h"
#include "io/atomic_file.h"
#include "commands.h"
#include "util/error.h"
#include "chart_png.h"
#include "scene_vtk.h"
#include "object_options.h"
#include "geometry/obj_loader.h"
#include "geometry/shapes.h"
#include "io/text_file.h"
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldObjectView.h"
#include "vtkLightFieldOffscreenWindow.h"
#include "vtkLightFieldReader.h"
#include "vtkLightFieldToneMap.h"
#include "vtkLightFieldViewer.h"
#include "vtkVLFSceneConversion.h"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkRendererCollection.h>
#include <vtkCamera.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <tuple>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <memory>

namespace vlf::cli {

namespace {

// The interactive window opens on an X display (frames off screen need none:
// vtkLightFieldOffscreenWindow); without one VTK would abort, so say so first.
void requireDisplay() {
  if (!vtkLightFieldOffscreenWindow::HasDisplay())
    throw InputError("no X display (DISPLAY is not set): the interactive window needs one; "
                     "--offscreen -o FILE.png and --animate draw without it");
}

// One keyframe of --animate; what a keyframe leaves out is the --object-* placement.
struct Keyframe {
  glm::dvec3 translate{0.0}, rotate{0.0};
  double scale = 1.0;
};

// [{"translate":[x,y,z],"rotate":[ax,ay,az],"scale":s}, ...], at least one.
std::vector<Keyframe> readKeyframes(const std::string& path, const Keyframe& base) {
  std::ifstream in(path);
  if (!in) throw InputError("--animate " + path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--animate " + path + ": not JSON (" + e.what() + ")");
  }
  if (!document.is_array() || document.empty())
    throw InputError("--animate " + path + ": expected a non-empty array of keyframes");
  std::vector<Keyframe> keyframes;
  for (std::size_t k = 0; k < document.size(); ++k) {
    const nlohmann::json& entry = document[k];
    const std::string where = "--animate " + path + ": keyframe " + std::to_string(k);
    if (!entry.is_object()) throw InputError(where + ": expected an object");
    Keyframe frame = base;
    for (const auto& [key, value] : entry.items()) {
      if (key == "translate") frame.translate = readTriple(value, where + " translate");
      else if (key == "rotate") frame.rotate = readTriple(value, where + " rotate");
      else if (key == "scale") {
        if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>()))
          throw InputError(where + " scale: expected a positive number");
        frame.scale = value.get<double>();
      } else
        throw InputError(where + ": unknown key \"" + key + "\" (translate, rotate, scale)");
    }
    keyframes.push_back(frame);
  }
  return keyframes;
}

// Frame f of n, the keyframes spread evenly over the frames.
Keyframe interpolate(const std::vector<Keyframe>& keyframes, int f, int n) {
  if (keyframes.size() == 1 || n <= 1) return keyframes.front();
  const double position = double(f) / double(n - 1) * double(keyframes.size() - 1);
  const std::size_t i = std::min(keyframes.size() - 2, std::size_t(position));
  const double t = position - double(i);
  const Keyframe &a = keyframes[i], &b = keyframes[i + 1];
  Keyframe frame;
  frame.translate = glm::mix(a.translate, b.translate, t);
  frame.rotate = glm::mix(a.rotate, b.rotate, t);
  frame.scale = a.scale + (b.scale - a.scale) * t;
  return frame;
}


struct ViewOptions {
  std::string scene, field, output;
  FieldOptions build;
  CameraOptions camera;
  std::string saveCamera;
  double exposure = 0.0;
  bool offscreen = false;
  int threads = 0;
  ObjectOptions object;
  bool objectThroughScene = false;
  std::string animate;
  int frames = 30;
};

// What the checked options ask for.
struct ViewRequest {
  int width = 0, height = 0;
  bool animating = false;
  std::optional<DynamicObject> placed;
  std::vector<Keyframe> keyframes;
};

void addViewOptions(CLI::App& command, ViewOptions& o) {
  command.add_option("scene", o.scene, "Scene file (.obj with its .mtl, or .vtp)")->required();
  command.add_option("--field", o.field, "Field file (.vdb) built for the scene; without it the field is built");
  o.build.add(command);
  o.camera.add(command, "800x800");
  command.add_option("--save-camera", o.saveCamera,
                     "The file key c writes the window's camera to, as --camera reads it (default: standard output)");
  command.add_option("--exposure", o.exposure, "Exposure in stops (EV), as for the PNG outputs")->capture_default_str();
  auto* offscreen = command.add_flag("--offscreen", o.offscreen, "Render one frame off screen, without interaction");
  auto* output = command.add_option("-o,--output", o.output,
                                    "The frame of --offscreen, as PNG; with --animate, the folder of the frames");
  offscreen->needs(output);
  o.object.add(command);
  command.add_flag("--object-through-scene", o.objectThroughScene,
                   "Let the window's drags move the object into the static scene (by default a move stops where "
                   "the object's bounding box meets a surface)")
      ->needs(command.get_option("--object"));
  auto* animate = command.add_option(
      "--animate", o.animate,
      "Off screen, move the object along the keyframes of this JSON file, "
      "[{\"translate\":[x,y,z],\"rotate\":[ax,ay,az],\"scale\":s}, ...], linearly over --frames; "
      "writes DIR/frame_0000.png... and DIR/energy.csv to the folder -o");
  animate->needs(output);
  animate->needs(command.get_option("--object"));
  animate->excludes(offscreen);
  command.add_option("--frames", o.frames, "Frames of --animate")->capture_default_str()->needs(animate);
  command.add_option("--threads", o.threads, "Worker threads for the build (0: all cores)");
}

// Every option is checked before the field is built: the object and its modes too.
ViewRequest checkViewOptions(const ViewOptions& o) {
  ViewRequest request;
  if (!std::isfinite(o.exposure)) throw InputError("--exposure: must be a finite number of stops");
  std::tie(request.width, request.height) = parseSize(o.camera.size);
  if (!o.output.empty() && !o.offscreen && o.animate.empty())
    throw InputError("-o: needs --offscreen (one frame) or --animate (a folder of frames)");
  request.animating = !o.animate.empty();
  if (request.animating && o.frames < 1) throw InputError("--frames: must be at least 1");
  request.placed = o.object.resolve();
  if (request.placed && request.animating) {
    const ObjectTransform& t = request.placed->transform();
    request.keyframes = readKeyframes(o.animate, Keyframe{t.translation, t.rotationDegrees, t.scale});
  }
  if (o.offscreen) checkWritable(o.output);
  if (request.animating) {
    createOutputFolder("-o", o.output);
    checkWritable(std::filesystem::path(o.output) / "energy.csv");
  }
  if (!o.saveCamera.empty()) checkWritable(o.saveCamera);
  return request;
}

// The field: read from --field, else built with the --quality options.
vtkSmartPointer<vtkLightFieldAlgorithm> fieldSource(const ViewOptions& o, const Scene& scene,
                                                    vtkPolyData* sceneData) {
  if (!o.field.empty()) {
    auto reader = vtkSmartPointer<vtkLightFieldReader>::New();
    reader->SetInputData(sceneData);
    reader->SetFileName(o.field.c_str());
    return reader;
  }
  const FieldParameters p = o.build.resolve(scene);
  auto builder = vtkSmartPointer<vtkLightFieldBuilder>::New();
  builder->SetInputData(sceneData);
  builder->SetQuality(static_cast<int>(parseQuality(o.build.quality)));
  builder->SetDirections(static_cast<int>(p.directions));
  builder->SetResolution(p.resolution);
  builder->SetElementSize(p.elementSize);
  builder->SetTolerance(p.tolerance);
  builder->SetDirectSamples(p.directSamples);
  builder->SetMemoryLimit(o.build.buildOptions().memoryLimit.value_or(0));
  builder->PrintProgressOn();
  return builder;
}

// The object: its mesh in its own frame, placed by the filter.
void connectObject(vtkLightFieldDynamicObject* dynamic, const ViewOptions& o, const DynamicObject& placed,
                   vtkAlgorithmOutput* field) {
  std::optional<Scene> local = builtinShape(o.object.object);
  if (!local) local = loadObj(o.object.object, false);
  dynamic->SetInputConnection(0, field);
  dynamic->SetObjectData(polyDataFromScene(*local));
  const ObjectTransform& t = placed.transform();
  dynamic->SetScale(t.scale);
  dynamic->SetRotation(t.rotationDegrees.x, t.rotationDegrees.y, t.rotationDegrees.z);
  dynamic->SetTranslation(t.translation.x, t.translation.y, t.translation.z);
  if (o.object.colour) {
    const glm::dvec3 c = parseVector("--object-color", *o.object.colour);
    dynamic->UseColorOn();
    dynamic->SetColor(c.x, c.y, c.z);
  }
  dynamic->SetSampleSpacing(o.object.sampleSpacing);
  dynamic->SetShadingMode(static_cast<int>(o.object.shadingSettings().mode));
  dynamic->SetShadowMode(static_cast<int>(o.object.shadowSettings().mode));
}

void placeCamera(vtkLightFieldViewer* viewer, const Camera& camera, int width, int height) {
  viewer->GetRenderWindow()->SetSize(width, height);
  vtkCamera* vtkcamera = viewer->GetRenderer()->GetActiveCamera();
  vtkcamera->SetPosition(camera.eye.x, camera.eye.y, camera.eye.z);
  vtkcamera->SetFocalPoint(camera.at.x, camera.at.y, camera.at.z);
  vtkcamera->SetViewUp(camera.up.x, camera.up.y, camera.up.z);
  // Both are the full vertical angle (vtkCamera::UseHorizontalViewAngle is off).
  vtkcamera->SetViewAngle(camera.fovDegrees);
  vtkcamera->OrthogonalizeViewUp();
}

// The object's own actor for --animate, through the same tone map as the scene.
void addAnimatedObject(vtkLightFieldViewer* viewer, vtkLightFieldDynamicObject* dynamic, double exposure) {
  vtkNew<vtkLightFieldToneMap> objectToneMap;
  objectToneMap->SetInputConnection(dynamic->GetOutputPort(0));
  objectToneMap->SetOutputArrayName("srgb");
  objectToneMap->SetExposure(exposure);
  vtkNew<vtkPolyDataMapper> objectMapper;
  objectMapper->SetInputConnection(objectToneMap->GetOutputPort());
  objectMapper->SetScalarModeToUsePointFieldData();
  objectMapper->SelectColorArray("srgb");
  objectMapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> objectActor;
  objectActor->SetMapper(objectMapper);
  objectActor->GetProperty()->LightingOff();
  viewer->GetRenderer()->AddActor(objectActor);
}

void animate(vtkLightFieldViewer* viewer, vtkLightFieldDynamicObject* dynamic, const ViewOptions& o,
             const ViewRequest& request, VtkMessages& messages) {
  const std::filesystem::path folder = o.output;
  addAnimatedObject(viewer, dynamic, o.exposure);
  viewer->GetRenderWindow()->SetOffScreenRendering(1);
  viewer->SetShowStatus(false);
  std::ostringstream csv;
  csv.precision(10);
  for (int f = 0; f < o.frames; ++f) {
    const Keyframe k = interpolate(request.keyframes, f, o.frames);
    dynamic->SetScale(k.scale);
    dynamic->SetRotation(k.rotate.x, k.rotate.y, k.rotate.z);
    dynamic->SetTranslation(k.translate.x, k.translate.y, k.translate.z);
    update(dynamic, messages, "");
    viewer->Render();
    messages.check("");
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    writeWindowPng(viewer->GetRenderWindow(), folder / name, messages);
    vtkTable* energy = dynamic->GetEnergy();
    if (f == 0) {
      csv << "frame,translate_x,translate_y,translate_z,rotate_x,rotate_y,rotate_z,scale";
      for (vtkIdType c = 0; c < energy->GetNumberOfColumns(); ++c) csv << "," << energy->GetColumnName(c);
      csv << "\n";
    }
    csv << f << "," << k.translate.x << "," << k.translate.y << "," << k.translate.z << "," << k.rotate.x << ","
        << k.rotate.y << "," << k.rotate.z << "," << k.scale;
    for (vtkIdType c = 0; c < energy->GetNumberOfColumns(); ++c) csv << "," << energy->GetValue(0, c).ToDouble();
    csv << "\n";
    std::cout << "wrote " << (folder / name).string() << " (object update " << dynamic->GetLastUpdateTime()
              << " ms)\n";
  }
  writeTextFile(folder / "energy.csv", csv.str());
  std::cout << "wrote " << (folder / "energy.csv").string() << "\n";
}

// Key c: the window's camera, in the --camera format, to `path` (empty:
// standard output).
void saveCameraOnKey(vtkRenderWindowInteractor* keys, const std::string& path) {
  if (keys->GetKeyCode() != 'c' && keys->GetKeyCode() != 'C') return;
  vtkCamera* current = keys->GetRenderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  Camera camera;
  current->GetPosition(glm::value_ptr(camera.eye));
  current->GetFocalPoint(glm::value_ptr(camera.at));
  current->GetViewUp(glm::value_ptr(camera.up));
  camera.fovDegrees = current->GetViewAngle();
  const std::string text = cameraJson(camera).dump(2) + "\n";
  if (path.empty()) {
    std::cout << text << std::flush;
    return;
  }
  try { // not through VTK's event loop
    writeTextFile(path, text);
    std::cout << "wrote " << path << "\n" << std::flush;
  } catch (const std::exception& e) {
    std::cerr << "vlf: error: " << e.what() << "\n";
  }
}

void interact(vtkLightFieldViewer* viewer, vtkLightFieldObjectView* objectView, const ViewOptions& o,
              VtkMessages& messages) {
  vtkNew<vtkRenderWindowInteractor> interactor;
  viewer->SetupInteractor(interactor);
  if (objectView) objectView->SetupInteractor(interactor);
  vtkNew<vtkCallbackCommand> onCameraKey;
  onCameraKey->SetCallback([](vtkObject* caller, unsigned long, void* path, void*) {
    saveCameraOnKey(static_cast<vtkRenderWindowInteractor*>(caller), *static_cast<const std::string*>(path));
  });
  onCameraKey->SetClientData(const_cast<std::string*>(&o.saveCamera));
  interactor->AddObserver(vtkCommand::CharEvent, onCameraKey);
  viewer->Render();
  messages.check("");
  interactor->Initialize();
  interactor->Start();
  messages.check("");
}

void runView(const ViewOptions& o) {
  limitThreads(o.threads);
  const ViewRequest request = checkViewOptions(o);
  const Scene scene = loadSceneFile(o.scene);
  const Camera camera = o.camera.resolve(scene);
  if (!o.offscreen && !request.animating) requireDisplay();

  VtkMessages messages;
  const vtkSmartPointer<vtkPolyData> sceneData = polyDataFromScene(scene);
  const vtkSmartPointer<vtkLightFieldAlgorithm> source = fieldSource(o, scene, sceneData);
  update(source, messages, "");
  vtkNew<vtkLightFieldViewer> viewer;
  viewer->SetMeshConnection(source->GetOutputPort(0));
  viewer->SetFieldConnection(source->GetOutputPort(1));
  viewer->SetExposure(o.exposure);
  placeCamera(viewer, camera, request.width, request.height);
  vtkNew<vtkLightFieldDynamicObject> dynamic;
  vtkNew<vtkLightFieldObjectView> objectView;
  if (request.placed) connectObject(dynamic, o, *request.placed, source->GetOutputPort(1));
  if (request.animating) {
    viewer->SetMeshConnection(dynamic->GetOutputPort(1));
    animate(viewer, dynamic, o, request, messages);
    return;
  }
  if (request.placed) {
    update(dynamic, messages, "");
    objectView->SetUp(viewer, dynamic);
    objectView->SetKeepOutOfScene(!o.objectThroughScene);
  }
  if (o.offscreen) {
    viewer->GetRenderWindow()->SetOffScreenRendering(1);
    viewer->SetShowStatus(false);
    objectView->SetShowStatus(false);
    viewer->Render();
    messages.check("");
    writeWindowPng(viewer->GetRenderWindow(), o.output, messages);
    std::cout << "wrote " << o.output << "\n";
    return;
  }
  interact(viewer, request.placed ? objectView.Get() : nullptr, o, messages);
}

} // namespace

void addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* command = app.add_subcommand(
      "view", "Show the light field of a scene in VTK: the surface elements in their radiance, as the PNG "
              "outputs tone-map it. Keys: +/- exposure, e the energy ledger's chart (e again closes it), "
              "p radiance per direction under the mouse, c the camera as JSON (to --save-camera, else standard "
              "output), q quit. With --object: a left drag on the object moves it across the view, Shift+drag "
              "nearer or farther, Ctrl+drag turns it, stopping where its bounding box meets the static scene "
              "(--object-through-scene: not); a drag elsewhere turns the camera; s shading mode, d shadow mode");
  addViewOptions(*command, *o);
  command->callback([o] { runView(*o); });
}

} // namespace vlf::cli
