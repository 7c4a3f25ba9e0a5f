cmake_minimum_required(VERSION 3.25)
project(vlf VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(VLF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VLF_WITH_VTK "Build the VTK modules, the vlf command and the rendering tests" ON)
add_compile_options(-Wall -Wextra)
if(VLF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Each dependency and why it is here: docs/ARCHITECTURE.md, "Dependencies".
include(src/dependencies.cmake)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark CONFIG REQUIRED)

enable_testing()
# Test properties for what must work with no X server: DISPLAY removed, so
# that VTK draws through EGL (vtkLightFieldOffscreenWindow) whether or not
# ctest itself runs on a display. Only the tests labelled `window` need X.
set(VLF_WITHOUT_X ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
add_subdirectory(src)
add_subdirectory(vtkmodules/vtp_reader)
if(VLF_WITH_VTK)
  add_subdirectory(vtkmodules)
  add_subdirectory(pipelines)
endif()
add_subdirectory(tests)
