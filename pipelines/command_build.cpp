// vlf build SCENE -o FIELD.vdb: construct the light field of a static scene,
// in this process or, under mpirun (or with --ranks K, which runs it),
// split across the ranks of the job.
#include "io/atomic_file.h"
#include "commands.h"
#include "mpi_communicator.h"
#include "scene_vtk.h"
#include "io/field_file.h"
#include "summary.h"
#include "io/text_file.h"

#include "util/child_process.h"
#include "util/error.h"
#include "util/seconds.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace vlf::cli {

namespace {
struct BuildCommandOptions {
  std::string scene, output, report;
  FieldOptions field;
  bool half = false, uncompressed = false, reproducible = false;
  int threads = 0, ranks = 0;
};

// This command line (from /proc/self/cmdline) without argv[0] and without
// its --ranks option.
std::vector<std::string> argumentsWithoutRanks() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> arguments;
  for (std::string argument; std::getline(in, argument, '\0');) arguments.push_back(argument);
  std::vector<std::string> kept;
  for (std::size_t k = 1; k < arguments.size(); ++k) {
    if (arguments[k] == "--ranks") ++k; // and its value
    else if (!arguments[k].starts_with("--ranks=")) kept.push_back(arguments[k]);
  }
  return kept;
}

// vlf build --ranks K: this command again under `mpirun -np K` on this
// machine. mpirun ends the job when a rank fails; a rank that exits with 2
// has said why, and anything else (a rank killed, mpirun's own failure) is
// said here, with status 2 as for any failed build. Rank 0 writes the file
// only once every rank has finished its part, so a failed job leaves none.
void buildAcrossRanks(int ranks) {
  if (MpiCommunicator::launched()) {
    const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
    if (rank && std::string(rank) != "0") std::exit(2); // rank 0 says why, once
    throw InputError("--ranks cannot be given under mpirun, which sets the ranks");
  }
  std::vector<std::string> command = {"mpirun", "-np", std::to_string(ranks), "--oversubscribe"};
  if (geteuid() == 0) command.push_back("--allow-run-as-root"); // the user asked for the ranks
  command.push_back(std::filesystem::read_symlink("/proc/self/exe").string());
  for (std::string& argument : argumentsWithoutRanks()) command.push_back(std::move(argument));
  ChildExit end;
  try {
    end = runChild(command);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string(e.what()) + " (Debian's openmpi-bin provides mpirun)");
  }
  if (end.succeeded()) return;
  if (end.exited && end.status == 2) std::exit(2); // a rank has said why
  throw InputError("the build across " + std::to_string(ranks) + " ranks failed (mpirun: " + end.describe() +
                   (end.exited && end.status > 128 ? ", a rank was killed" : "") + "); nothing was written");
}

// Builds the field (rank 0 of a job gets it whole) and, at rank 0, writes the
// file, the summary and the report.
void buildAndSave(const BuildCommandOptions& o, const Scene& scene, const FieldParameters& parameters,
                  const BuildOptions& buildOptions, int rank) {
  LightField field = buildLightField(scene, parameters, buildOptions);
  if (rank != 0) return;
  if (o.reproducible) field.stats.clearRunFigures();
  const auto saving = SteadyClock::now();
  saveLightField(field, scene, o.output, {o.half, !o.uncompressed, buildOptions.quiet});
  const double saveSeconds = secondsSince(saving);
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
  command->add_option("--ranks", o->ranks,
                      "Split the build across this many processes on this machine (runs mpirun; 0: one process); "
                      "the same file")
      ->check(CLI::Range(0, 4096));
  o->field.add(*command);
  command->callback([o] {
    if (o->ranks > 0) {
      buildAcrossRanks(o->ranks);
      return;
    }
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
