# Fuzzing (tests/fuzz/README.md). Each fuzz_NAME.cpp defines
# LLVMFuzzerTestOneInput for one input parser; it is built two ways:
#   - replay_NAME (every build, g++ or clang): replay.cpp's main feeds it the
#     seed corpus and the regression inputs; ctest fuzz_replay.NAME, label unit
#     (so ./vlf test --sanitize replays them under ASan+UBSan too);
#   - fuzz_NAME (only with VLF_FUZZ=ON and clang): the libFuzzer executable.
#     ./vlf fuzz NAME SECONDS configures build-fuzz/ for it (clang, ASan,
#     UBSan, -fsanitize=fuzzer-no-link on the core library) and runs it.
# In other builds ctest fuzz.NAME (label fuzz) runs `./vlf fuzz NAME 15`;
# `ctest -LE fuzz` leaves them out.
option(VLF_FUZZ "Build the libFuzzer targets (clang; ./vlf fuzz sets up build-fuzz/ with it)" OFF)
set(vlf_fuzz_targets obj_loader field_file)
set(vlf_fuzz_seconds 15 CACHE STRING "How long each ctest fuzz.NAME entry fuzzes")

# vtp_scene, the .vtp scene path, wherever VTK is found, even in build-fuzz/
# (VLF_WITH_VTK=OFF: no VTK modules): its three vlf sources are compiled into
# the target itself, so they are instrumented there, and Debian's VTK is
# linked as it is. Outside their modules they export nothing, so stand-ins
# replace the modules' generated export headers.
find_package(VTK 9.1 QUIET COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOXML IOImage RenderingCore)
if(VTK_FOUND)
  list(APPEND vlf_fuzz_targets vtp_scene)
  set(vlf_vtp_exports ${CMAKE_CURRENT_BINARY_DIR}/vtp_scene_exports)
  file(WRITE ${vlf_vtp_exports}/vlfIOLightFieldModule.h "#pragma once\n#define VLFIOLIGHTFIELD_EXPORT\n")
  file(WRITE ${vlf_vtp_exports}/vlfFiltersLightFieldModule.h "#pragma once\n#define VLFFILTERSLIGHTFIELD_EXPORT\n")
  add_library(vlf_vtp_scene OBJECT
    ${PROJECT_SOURCE_DIR}/pipelines/scene_vtk.cpp
    ${PROJECT_SOURCE_DIR}/vtkmodules/IOLightField/vtkVLFSceneFile.cxx
    ${PROJECT_SOURCE_DIR}/vtkmodules/FiltersLightField/vtkVLFSceneConversion.cxx
    ${PROJECT_SOURCE_DIR}/vtkmodules/FiltersLightField/vtkLightFieldArrays.cxx)
  target_include_directories(vlf_vtp_scene PUBLIC ${vlf_vtp_exports} ${PROJECT_SOURCE_DIR}/pipelines
    ${PROJECT_SOURCE_DIR}/vtkmodules/IOLightField ${PROJECT_SOURCE_DIR}/vtkmodules/FiltersLightField)
  target_link_libraries(vlf_vtp_scene PUBLIC vlfcore VTK::CommonCore VTK::CommonDataModel
    VTK::CommonExecutionModel VTK::IOXML VTK::IOImage VTK::RenderingCore)
  add_dependencies(vlf_vtp_scene vlf-read-vtp)
  # The seeds in corpus/vtp_scene/ (README.md), written only when asked for,
  # and checked to be the scenes they were written from.
  add_executable(make_vtp_seeds EXCLUDE_FROM_ALL make_vtp_seeds.cpp)
  target_link_libraries(make_vtp_seeds PRIVATE vlf_vtp_scene)
  add_executable(read_scene_file read_scene_file.cpp)
  target_link_libraries(read_scene_file PRIVATE vlf_vtp_scene)
  add_executable(test_vtp_seeds test_vtp_seeds.cpp)
  target_link_libraries(test_vtp_seeds PRIVATE vlf_vtp_scene GTest::gtest_main)
  add_dependencies(test_vtp_seeds read_scene_file)
  target_compile_definitions(test_vtp_seeds PRIVATE
    VLF_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}" VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    VLF_READ_SCENE_FILE="$<TARGET_FILE:read_scene_file>")
  gtest_discover_tests(test_vtp_seeds PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

foreach(name ${vlf_fuzz_targets})
  add_executable(replay_${name} replay.cpp fuzz_${name}.cpp)
  target_link_libraries(replay_${name} PRIVATE vlfcore TBB::tbb)
  if(name STREQUAL vtp_scene)
    target_link_libraries(replay_${name} PRIVATE vlf_vtp_scene)
  endif()
  add_test(NAME fuzz_replay.${name}
    COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# The seeds stay meaningful: the field seeds load (so mutations of them reach
# the grids), and the OBJ they were built from is the fuzz target's scene.
add_executable(test_fuzz_seeds test_fuzz_seeds.cpp)
target_link_libraries(test_fuzz_seeds PRIVATE vlfcore GTest::gtest_main)
target_compile_definitions(test_fuzz_seeds PRIVATE VLF_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(test_fuzz_seeds PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(VLF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VLF_FUZZ needs clang (libFuzzer); configure with CC=clang CXX=clang++, as ./vlf fuzz does")
  endif()
  foreach(name ${vlf_fuzz_targets})
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE vlfcore TBB::tbb)
    if(name STREQUAL vtp_scene)
      target_link_libraries(fuzz_${name} PRIVATE vlf_vtp_scene)
    endif()
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
else()
  # Bounded fuzzing in the suite: ./vlf fuzz builds build-fuzz/ once (a few
  # minutes the first time), then each entry fuzzes for vlf_fuzz_seconds. One
  # at a time: they share build-fuzz/ and the machine's cores.
  foreach(name ${vlf_fuzz_targets})
    add_test(NAME fuzz.${name} COMMAND ${PROJECT_SOURCE_DIR}/vlf fuzz ${name} ${vlf_fuzz_seconds})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 1200 RESOURCE_LOCK vlf_build_fuzz)
  endforeach()
endif()
