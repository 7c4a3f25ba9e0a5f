// The vlf command: subcommands over the core library. Bad input exits with
// status 2 and a message that names the input and the problem.
#include "io/atomic_file.h"
#include "commands.h"
#include "huge_pages.h"
#include "util/error.h"

#include <iostream>
#include <new>

int main(int argc, char** argv) {
  vlf::cli::reexecWithHugePages(argv);
  vlf::installInterruptCleanup();
  CLI::App app{"vlf: a virtual light field with dynamic objects. Paths are taken from the current folder; "
               "`vlf SUBCOMMAND --help` shows a subcommand's options.",
               "vlf"};
  app.require_subcommand(1);
  vlf::cli::addBuildCommand(app);
  vlf::cli::addDemoCommand(app);
  vlf::cli::addRenderCommand(app);
  vlf::cli::addViewCommand(app);
  vlf::cli::addInspectCommand(app);
  vlf::cli::addPythonCommand(app);
  vlf::cli::addParaViewCommands(app);
  vlf::cli::addReferenceCommand(app);
  vlf::cli::addBenchCommand(app);
  vlf::cli::addScriptCommands(app);
  try {
    // CLI11 would only say that a subcommand is required: name the one given.
    if (argc > 1 && argv[1][0] != '-' &&
        app.get_subcommands([&](const CLI::App* sub) { return sub->get_name() == argv[1]; }).empty())
      throw vlf::InputError(std::string("unknown subcommand '") + argv[1] + "' (vlf --help lists them)");
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  } catch (const vlf::ParameterError& e) {
    std::cerr << "vlf: error: " << e.namedAs(vlf::cli::flagOf(e.parameter())) << "\n";
    return 2;
  } catch (const vlf::InputError& e) {
    std::cerr << "vlf: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Not bad input, so status 1; but the user can act on it.
    std::cerr << "vlf: error: out of memory. Only a build can be split across processes (mpirun -np K vlf build, "
                 "--max-memory per rank); rendering and the object need the field in one process\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vlf: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
