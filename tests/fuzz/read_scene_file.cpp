// read_scene_file FILE: prints the scene's hash as readSceneFile reads it, or
// the error (status 2 for bad input, 1 for anything else). The .vtp seed test
// runs a copy of it away from the build folder, where no reader helper is.
#include "util/error.h"
#include "vtkVLFSceneFile.h"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: read_scene_file FILE\n";
    return 64;
  }
  try {
    std::cout << vlf::readSceneFile(argv[1], false).hash() << "\n";
  } catch (const vlf::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
