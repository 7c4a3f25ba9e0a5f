// vlf python SCRIPT.py [ARGS...]: runs a script with vlf's VTK modules
// importable (`import vlfvtk`), by replacing this process with the Python
// that has Debian's VTK.
#include "commands.h"
#include "util/error.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace vlf::cli {

namespace {

// Puts `first` in front of the search path in environment variable `name`.
void prependPath(const char* name, const std::string& first) {
  const char* current = std::getenv(name);
  const std::string value = current && *current ? first + ":" + current : first;
  setenv(name, value.c_str(), 1);
}

} // namespace

void addPythonCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "python", "vlf python SCRIPT [ARGS...]: run a Python script that can import vlfvtk (vlf's VTK filters) with "
                VLF_PYTHON_INTERPRETER "; the arguments after the script, options included, are the script's");
  // No declared positional: the script is the first argument CLI11 does not
  // know, and it and everything after it go to remaining(), so that
  // `vlf python SCRIPT --help` is the script's help.
  command->prefix_command();
  command->callback([command] {
    std::vector<std::string> arguments = command->remaining();
    if (arguments.empty()) throw InputError("python: expected a script (vlf python SCRIPT [ARGS...])");
    const std::string& script = arguments.front();
    std::error_code error;
    if (!std::filesystem::is_regular_file(script, error)) throw InputError(script + ": no such script");
    prependPath("PYTHONPATH", VLF_PYTHON_PATH);
    prependPath("LD_LIBRARY_PATH", VLF_LIBRARY_PATH);
    // Scripts find this vlf (for its other commands) here.
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) setenv("VLF_EXECUTABLE", self.c_str(), 1);

    arguments.insert(arguments.begin(), VLF_PYTHON_INTERPRETER);
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    execv(VLF_PYTHON_INTERPRETER, argv.data());
    throw InputError(std::string("cannot run ") + VLF_PYTHON_INTERPRETER + ": " + std::strerror(errno));
  });
}

} // namespace vlf::cli
