// vlf demo: the main job on the default scene, the Cornell box: build the
// field, render the canonical view, write out/demo.exr and out/demo.png (in
// the current folder unless -o says), and print a one-screen summary.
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
    std::string size = "512";
    int spp = 4, threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "demo", "Build the Cornell box's field and render it from the box's own camera: out/demo.exr, out/demo.png");
  command->add_option("--scene", o->scene, "Scene file")->capture_default_str();
  command->add_option("-o,--output-dir", o->output, "Folder for demo.exr and demo.png, made if missing")
      ->capture_default_str();
  command->add_option("--size", o->size, "Image size in pixels: N (square) or WIDTHxHEIGHT")->capture_default_str();
  command->add_option("--spp", o->spp, "Primary samples per pixel")->capture_default_str();
  command->add_option("--threads", o->threads, "Worker threads (0: all cores); results do not depend on it");
  o->field.add(*command);
  o->object.add(*command);
  // The default job places the sphere on the floor between the blocks.
  o->object.object = "sphere";
  o->object.scale = 80.0;
  o->object.translate = "370,80,110";
  command->callback([o] {
    limitThreads(o->threads);
    const auto [width, height] = parseSize(o->size);
    RenderOptions options;
    options.samplesPerPixel = o->spp;
    options.validate();
    const std::optional<DynamicObject> object = o->object.resolve();
    const Scene scene = loadSceneFile(o->scene);
    const FieldParameters parameters = o->field.resolve(scene);
    createOutputFolder("--output-dir", o->output);
    const std::filesystem::path exr = std::filesystem::path(o->output) / "demo.exr";
    const std::filesystem::path png = std::filesystem::path(o->output) / "demo.png";
    checkWritable(exr);
    checkWritable(png);
    const LightField field = buildLightField(scene, parameters, o->field.buildOptions());

    const RenderedView view = renderView(scene, field, cornellBoxCamera(width, height), options, object, o->object);
    const Image& image = view.image;
    writeExr(image, exr);
    writePng(image, png);

    std::cout << "vlf demo: " << o->scene << "\n";
    printFieldSummary(field, std::cout);
    std::cout << "render: " << width << "x" << height << ", " << o->spp << " spp, hybrid shading, "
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
                  << " + escaped " << total(l["escaped"]) << " + unshot " << total(l["unshot"]) << " + quadrature "
                  << total(l["quadrature"]) << " (imbalance "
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
