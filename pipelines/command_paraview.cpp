// vlf paraview [FILES...] [--PARAVIEW-OPTION...]: ParaView's window with vlf's
// plugin loaded, the files opened by vtkmodules/paraview/vlf_open.py (a field
// shown in the colours of its PNG files); vlf pvpython|pvbatch SCRIPT
// [ARGS...]: a ParaView script with the plugin loaded. Each replaces this
// process with the ParaView program (docs/ARCHITECTURE.md, "ParaView").
#include "commands.h"
#include "util/error.h"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace vlf::cli {

namespace {

// The plugin autoloaded, vlfparaview (vtkmodules/paraview/python) and
// ParaView's Python modules (python3-paraview, unpacked by ./vlf) first on
// the path, and this vlf for the scripts.
void prepareParaView(const std::string& command) {
  if (std::string(VLF_PARAVIEW_PLUGIN).empty())
    throw InputError(command + ": this vlf was built without ParaView (./vlf installs paraview and paraview-dev, "
                               "then builds the plugin)");
  prependPath("PV_PLUGIN_PATH", std::filesystem::path(VLF_PARAVIEW_PLUGIN).parent_path().string());
  prependPath("PYTHONPATH", VLF_SOURCE_DIR "/vtkmodules/paraview/python:" VLF_PARAVIEW_PYTHON_PATH);
  // The unpacked pvpython finds its libraries through the system's cache, as
  // /lib/...: from there ParaView's interpreter would put Debian's VTK modules
  // (/lib/python3/dist-packages) before its own.
  prependPath("LD_LIBRARY_PATH", "/usr/lib/" VLF_LIBRARY_ARCHITECTURE);
  setenv("VLF_PARAVIEW_PLUGIN", VLF_PARAVIEW_PLUGIN, 1);
  setExecutableVariable();
}

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// pvpython and pvbatch SCRIPT [ARGS...]. Debian's ParaView draws through GLX
// only: without an X display the program runs under xvfb-run.
void addScriptCommand(CLI::App& app, const std::string& name, const std::string& program,
                      const std::string& description) {
  CLI::App* command = app.add_subcommand(name, description);
  command->prefix_command(); // the script and everything after it are the script's
  command->callback([command, name, program] {
    std::vector<std::string> arguments = command->remaining();
    scriptArgument(arguments, name);
    prepareParaView(name);
    arguments.insert(arguments.begin(), program);
    // xvfb-run -a takes the first free display from -n on; starting from one
    // of this process's own keeps scripts started at once (ctest -j) from
    // racing for the same display. -noreset: an X server resets when its
    // last client leaves, and ParaView opens and closes a connection before
    // the one it draws through; under load that one arrived during the reset
    // and was refused ("bad X server connection").
    if (!haveDisplay())
      arguments.insert(arguments.begin(), {"/usr/bin/xvfb-run", "-n", std::to_string(100 + getpid() % 800), "-a",
                                           "-s", "-screen 0 1280x1024x24 -noreset"});
    execProgram(arguments);
  });
}

} // namespace

void addParaViewCommands(CLI::App& app) {
  CLI::App* gui = app.add_subcommand(
      "paraview", "vlf paraview [FILES...] [--OPTION...]: ParaView with vlf's plugin; each file opened (.vdb "
                  "fields tone-mapped as vlf's PNG files, their scene beside them; .obj/.vtp scenes; anything else "
                  "by ParaView's own readers); options starting with -- are ParaView's");
  gui->prefix_command();
  gui->callback([gui] {
    std::vector<std::string> arguments = {"/usr/bin/paraview"}, files;
    for (const std::string& argument : gui->remaining()) {
      if (argument.starts_with("--")) {
        arguments.push_back(argument);
        continue;
      }
      std::error_code error;
      if (!std::filesystem::is_regular_file(argument, error)) throw InputError(argument + ": no such file");
      files.push_back(std::filesystem::absolute(argument).string());
    }
    if (!haveDisplay()) throw InputError("paraview: no X display to open ParaView's window on (DISPLAY is not set)");
    prepareParaView("paraview");
    std::string list;
    for (const std::string& file : files) list += file + "\n";
    setenv("VLF_PARAVIEW_FILES", list.c_str(), 1);
    arguments.push_back("--script=" VLF_SOURCE_DIR "/vtkmodules/paraview/vlf_open.py");
    execProgram(arguments);
  });
  addScriptCommand(app, "pvpython", VLF_PVPYTHON,
                   "vlf pvpython SCRIPT [ARGS...]: run a ParaView Python script with vlf's plugin loaded "
                   "(paraview.simple: VLFSceneReader, VLFFieldReader, VLFFieldBuilder, ...); under xvfb-run "
                   "without an X display");
  addScriptCommand(app, "pvbatch", "/usr/bin/pvbatch",
                   "vlf pvbatch SCRIPT [ARGS...]: the same through pvbatch, ParaView's batch program that "
                   "draws off screen");
}

} // namespace vlf::cli
