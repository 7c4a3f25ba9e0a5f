// vlf test and vlf fuzz belong to the ./vlf script at the top of the source
// tree, which builds what they need first (the suite, the sanitizer build,
// the fuzz targets): here they are listed with the other subcommands and
// handed over to it, arguments and all.
#include "commands.h"
#include "util/error.h"

#include <cerrno>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

namespace vlf::cli {

namespace {

void addScriptCommand(CLI::App& app, const std::string& name, const std::string& description) {
  CLI::App* command = app.add_subcommand(name, description);
  command->prefix_command(); // every argument is the script's
  command->callback([command, name] {
    std::vector<std::string> arguments = {VLF_SOURCE_DIR "/vlf", name};
    for (const std::string& argument : command->remaining()) arguments.push_back(argument);
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    throw InputError(std::string("cannot run ") + argv[0] + ": " + std::strerror(errno));
  });
}

} // namespace

void addScriptCommands(CLI::App& app) {
  addScriptCommand(app, "test",
                   "vlf test [--sanitize] [CTEST ARGS...]: build, then run the test suite through ctest (only the "
                   "window tests start Xvfb); --sanitize: the unit tests built with ASan + UBSan in "
                   "build-sanitize/");
  addScriptCommand(app, "fuzz",
                   "vlf fuzz TARGET SECONDS: run a libFuzzer target (clang) on one parser for SECONDS, in "
                   "build-fuzz/ (tests/fuzz/README.md)");
}

} // namespace vlf::cli
