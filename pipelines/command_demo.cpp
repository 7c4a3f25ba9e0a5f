// vlf demo: the main job on the default scene, the Cornell box: build the
// field, render the canonical view, write out/demo.exr and out/demo.png, and
// print a one-screen summary.
#include "io/atomic_file.h"
#include "render/camera.h"
#include "commands.h"
#include "scene_vtk.h"
#include "io/image.h"
#include "render_view.h"
#include "summary.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace vlf::cli {

void addDemoCommand(CLI::App& app) {
  struct Options {
    std::string scene = VLF_DEFAULT_SCENE, output = "out";
    FieldOptions field;
    ObjectOptions object;
    int size = 512, spp = 4;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("demo", "Build the Cornell box's field and render it: out/demo.exr, out/demo.png");
  command->add_option("--scene", o->scene, "Scene file")->capture_default_str();
  command->add_option("--output-dir", o->output, "Folder for demo.exr and demo.png")->capture_default_str();
  command->add_option("--size", o->size, "Image width and height in pixels")->capture_default_str();
  command->add_option("--spp", o->spp, "Primary samples per pixel")->capture_default_str();
  o->field.add(*command);
  o->object.add(*command);
  // The default job places the sphere on the floor between the blocks.
  o->object.object = "sphere";
  o->object.scale = 80.0;
  o->object.translate = "370,80,110";
  command->callback([o] {
    std::filesystem::create_directories(o->output);
    const std::filesystem::path exr = std::filesystem::path(o->output) / "demo.exr";
    const std::filesystem::path png = std::filesystem::path(o->output) / "demo.png";
    checkWritable(exr);
    const std::optional<DynamicObject> object = o->object.resolve();
    const Scene scene = loadSceneFile(o->scene);
    const LightField field = buildLightField(scene, o->field.resolve(scene), o->field.buildOptions());

    RenderOptions options;
    options.samplesPerPixel = o->spp;
    const RenderedView view = renderView(scene, field, cornellBoxCamera(o->size, o->size), options, object, o->object);
    const Image& image = view.image;
    writeExr(image, exr);
    writePng(image, png);

    std::cout << "vlf demo: " << o->scene << "\n";
    printFieldSummary(field, std::cout);
    std::cout << "render: " << o->size << "x" << o->size << ", " << o->spp << " spp, hybrid shading, "
              << view.renderSeconds << " s\n";
    if (!view.objectReport.is_null()) {
      const nlohmann::json& energy = view.objectReport["energy"];
      std::cout << "object: " << o->object.object << " (shading " << o->object.shading << ", shadows "
                << o->object.shadows << "), " << view.objectSeconds * 1e3 << " ms per move\n";
      // Power summed over the colour channels, in the scene's units.
      auto total = [](const nlohmann::json& rgb) { return rgb[0].get<double>() + rgb[1].get<double>() + rgb[2].get<double>(); };
      if (view.objectReport.contains("field")) {
        const nlohmann::json& f = view.objectReport["field"];
        const nlohmann::json& l = f["ledger"];
        std::cout << "  in the field: " << f["cut_rays"].get<std::uint64_t>() << " rays cut; cut "
                  << f["seconds"]["cut"].get<double>() * 1e3 << " ms, direct " << f["seconds"]["direct"].get<double>() * 1e3
                  << " ms, solve " << f["seconds"]["solve"].get<double>() * 1e3 << " ms (" << f["iterations"].get<int>()
                  << " iterations)\n"
                  << "  energy: emitted " << total(l["emitted"]) << " = absorbed by the scene "
                  << total(l["absorbed_by_scene"]) << " + by the object " << total(l["absorbed_by_object"])
                  << " + escaped " << total(l["escaped"]) << " + unshot " << total(l["unshot"]) << " (imbalance "
                  << l["imbalance"].get<double>() << ")\n";
      } else {
        std::cout << "  energy: the object intercepts " << total(energy["object"]["intercepted"]) << ", absorbs "
                  << total(energy["object"]["absorbed"]) << ", re-emits " << total(energy["object"]["reemitted"])
                  << "; the static scene's received power changes by " << total(energy["static"]["received_change"])
                  << ", its absorbed power by " << total(energy["static"]["absorbed_change"]) << "\n";
      }
    }
    std::cout << "wrote " << exr.string() << " and " << png.string() << "\n";
  });
}

} // namespace vlf::cli
