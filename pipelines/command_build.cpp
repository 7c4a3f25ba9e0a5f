// vlf build SCENE -o FIELD.vdb: construct the light field of a static scene.
#include "io/atomic_file.h"
#include "commands.h"
#include "scene_vtk.h"
#include "io/field_file.h"
#include "summary.h"
#include "io/text_file.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace vlf::cli {

void addBuildCommand(CLI::App& app) {
  struct Options {
    std::string scene, output, report;
    FieldOptions field;
    bool half = false, uncompressed = false;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("build", "Build the light field of a static scene and store it in OpenVDB");
  command->add_option("scene", o->scene, "Scene file (.obj with its .mtl, or .vtp)")->required();
  command->add_option("-o,--output", o->output, "Field file to write (.vdb)")->required();
  command->add_option("--report", o->report, "Also write the build statistics and energy ledger as JSON");
  command->add_flag("--half", o->half, "Store radiance as half floats");
  command->add_flag("--no-compress", o->uncompressed, "Store the grids uncompressed");
  command->add_option("--threads", o->threads, "Worker threads (0: all cores); results do not depend on it");
  o->field.add(*command);
  command->callback([o] {
    limitThreads(o->threads);
    checkWritable(o->output);
    if (!o->report.empty()) checkWritable(o->report);
    const Scene scene = loadSceneFile(o->scene);
    const FieldParameters parameters = o->field.resolve(scene);
    const LightField field = buildLightField(scene, parameters, o->field.buildOptions());
    const auto saving = std::chrono::steady_clock::now();
    saveLightField(field, scene, o->output, {o->half, !o->uncompressed});
    const double saveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - saving).count();
    printFieldSummary(field, std::cout);
    if (!o->report.empty()) {
      const nlohmann::json report = {{"units", unitsJson()}, {"scene", o->scene}, {"scene_hash", field.sceneHash},
                                     {"parameters", parameters.toJson()}, {"stats", field.stats.toJson()},
                                     {"ledger", ledgerJson(field.solution.ledger)},
                                     {"field_file", {{"save_seconds", saveSeconds},
                                                     {"bytes", std::filesystem::file_size(o->output)}}}};
      writeTextFile(o->report, report.dump(2) + "\n");
    }
    std::cout << "wrote " << o->output << "\n";
  });
}

} // namespace vlf::cli
