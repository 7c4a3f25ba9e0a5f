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
#include <system_error>
#include <unistd.h>
#include <vector>

namespace vlf::cli {

void prependPath(const char* name, const std::string& first) {
  const char* current = std::getenv(name);
  const std::string value = current && *current ? first + ":" + current : first;
  setenv(name, value.c_str(), 1);
}

void setExecutableVariable() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) setenv("VLF_EXECUTABLE", self.c_str(), 1);
}

void execProgram(std::vector<std::string> arguments) {
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  throw InputError("cannot run " + arguments[0] + ": " + std::strerror(errno));
}

const std::string& scriptArgument(const std::vector<std::string>& arguments, const std::string& command) {
  if (arguments.empty()) throw InputError(command + ": expected a script (vlf " + command + " SCRIPT [ARGS...])");
  std::error_code error;
  if (!std::filesystem::is_regular_file(arguments.front(), error))
    throw InputError(arguments.front() + ": no such script");
  return arguments.front();
}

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
    scriptArgument(arguments, "python");
    prependPath("PYTHONPATH", VLF_PYTHON_PATH);
    prependPath("LD_LIBRARY_PATH", VLF_LIBRARY_PATH);
    setExecutableVariable();
    arguments.insert(arguments.begin(), VLF_PYTHON_INTERPRETER);
    execProgram(arguments);
  });
}

} // namespace vlf::cli
