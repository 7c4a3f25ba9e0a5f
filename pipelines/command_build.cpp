// vlf build SCENE -o FIELD.vdb: construct the light field of a static scene,
// in this process or, under mpirun, split across the ranks of the job.
#include "io/atomic_file.h"
#include "commands.h"
#include "mpi_communicator.h"
#include "scene_vtk.h"
#include "io/field_file.h"
#include "summary.h"
#include "io/text_file.h"

#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>

namespace vlf::cli {

namespace {
struct BuildCommandOptions {
  std::string scene, output, report;
  FieldOptions field;
  bool half = false, uncompressed = false, reproducible = false;
  int threads = 0;
};

// Builds the field (rank 0 of a job gets it whole) and, at rank 0, writes the
// file, the summary and the report.
void buildAndSave(const BuildCommandOptions& o, const Scene& scene, const FieldParameters& parameters,
                  const BuildOptions& buildOptions, int rank) {
  LightField field = buildLightField(scene, parameters, buildOptions);
  if (rank != 0) return;
  if (o.reproducible) field.stats.clearRunFigures();
  const auto saving = std::chrono::steady_clock::now();
  saveLightField(field, scene, o.output, {o.half, !o.uncompressed});
  const double saveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - saving).count();
  printFieldSummary(field, std::cout);
  if (!o.report.empty()) {
    const nlohmann::json report = {{"units", unitsJson()}, {"scene", o.scene}, {"scene_hash", field.sceneHash},
                                   {"parameters", parameters.toJson()}, {"stats", field.stats.toJson()},
                                   {"ranks", buildOptions.communicator ? buildOptions.communicator->size() : 1},
                                   {"ledger", ledgerJson(field.solution.ledger)},
                                   {"field_file", {{"save_seconds", saveSeconds},
                                                   {"bytes", std::filesystem::file_size(o.output)}}}};
    writeTextFile(o.report, report.dump(2) + "\n");
  }
  std::cout << "wrote " << o.output << "\n";
}
} // namespace

void addBuildCommand(CLI::App& app) {
  auto o = std::make_shared<BuildCommandOptions>();
  CLI::App* command =
      app.add_subcommand("build", "Build the light field of a static scene and store it in OpenVDB (under mpirun: "
                                  "split across the ranks, the same file)");
  command->add_option("scene", o->scene, "Scene file (.obj with its .mtl, or .vtp)")->required();
  command->add_option("-o,--output", o->output, "Field file to write (.vdb)")->required();
  command->add_option("--report", o->report, "Also write the build statistics and energy ledger as JSON");
  command->add_flag("--half", o->half, "Store radiance as half floats");
  command->add_flag("--no-compress", o->uncompressed, "Store the grids uncompressed");
  command->add_flag("--reproducible", o->reproducible,
                    "Store the times and the peak memory as 0, so that the same scene and parameters give the same "
                    "bytes whatever the thread or rank count");
  command->add_option("--threads", o->threads, "Worker threads (0: all cores); results do not depend on it");
  o->field.add(*command);
  command->callback([o] {
    const std::unique_ptr<MpiCommunicator> mpi = MpiCommunicator::fromLauncher();
    const int rank = mpi ? mpi->rank() : 0;
    // Bad input first, at every rank, and agreed on before any rank waits
    // for another: the first rank that met it says why.
    Scene scene;
    FieldParameters parameters;
    BuildOptions buildOptions;
    std::exception_ptr inputError;
    try {
      limitThreads(o->threads);
      checkWritable(o->output);
      if (!o->report.empty()) checkWritable(o->report);
      scene = loadSceneFile(o->scene);
      parameters = o->field.resolve(scene);
      buildOptions = o->field.buildOptions();
      buildOptions.communicator = mpi.get();
      checkBuild(scene, parameters, buildOptions);
    } catch (...) {
      if (!mpi) throw;
      inputError = std::current_exception();
    }
    if (mpi) {
      const int first = mpi->firstFailure(inputError != nullptr);
      if (first == rank) std::rethrow_exception(inputError);
      if (first < mpi->size()) {
        // The message comes from rank `first`; this rank ends with the same status.
        mpi->finishAndExit(2);
      }
      try {
        buildAndSave(*o, scene, parameters, buildOptions, rank);
      } catch (const std::exception& e) {
        mpi->abortJob(e);
      }
      return;
    }
    buildAndSave(*o, scene, parameters, buildOptions, rank);
  });
}

} // namespace vlf::cli
