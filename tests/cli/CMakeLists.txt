# A test program that runs the built vlf executable (so it exists only in
# builds with VLF_WITH_VTK): NAME.cpp, built after vlf, with the remaining
# arguments as its compile definitions.
function(vlf_command_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vlfcore GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  add_dependencies(${name} vlf)
endfunction()

if(TARGET vlf)
  # Bad command-line input: test_cli runs vlf as a child process and checks
  # the message, the exit status 2 and that no output file is left or
  # clobbered. Label cli.
  vlf_command_test(test_cli VLF_EXECUTABLE="$<TARGET_FILE:vlf>" VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(test_cli PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)

  # The commands through the ./vlf script, from a temporary folder with
  # relative paths: outputs there only, the source tree unchanged. Label cli.
  # With the ParaView plugin built, `vlf pvpython|pvbatch|paraview` too.
  if(VLF_PARAVIEW_PLUGIN)
    set(with_paraview 1)
  else()
    set(with_paraview 0)
  endif()
  vlf_command_test(test_working_folder VLF_SCRIPT="${PROJECT_SOURCE_DIR}/vlf"
    VLF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VLF_BUILD_DIR="${CMAKE_BINARY_DIR}" VLF_WITH_PARAVIEW=${with_paraview})
  gtest_discover_tests(test_working_folder PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)

  # `vlf bench --quick` end to end (label bench), from a temporary folder with
  # relative paths: the table, the plots and the summary are written there and
  # hold together, the source tree is unchanged. Minutes of work; its plots
  # are drawn with VTK without an X server.
  vlf_command_test(test_bench_quick VLF_EXECUTABLE="$<TARGET_FILE:vlf>"
    VLF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VLF_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME bench_quick COMMAND test_bench_quick)
  set_tests_properties(bench_quick PROPERTIES LABELS bench ${VLF_WITHOUT_X} TIMEOUT 1200)

  # pipelines/make_building.py, the scaling study's scenes (issue 14): what it
  # writes, a draft build of it, its errors. Label cli.
  vlf_command_test(test_make_building VLF_EXECUTABLE="$<TARGET_FILE:vlf>" VLF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_make_building PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)

  # `mpirun -np K vlf build` over loopback (issue 14): the same bytes for K =
  # 1, 2 and 3, the memory limit per rank, failed and killed ranks. Label mpi.
  vlf_command_test(test_mpi_build VLF_EXECUTABLE="$<TARGET_FILE:vlf>" VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(test_mpi_build PROPERTIES LABELS mpi ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)
endif()

# The ./vlf script's package and build stamps, on a copy of it in a small
# CMake project of its own. Label cli.
add_executable(test_vlf_script test_vlf_script.cpp)
target_link_libraries(test_vlf_script PRIVATE GTest::gtest_main)
target_compile_definitions(test_vlf_script PRIVATE VLF_SCRIPT="${PROJECT_SOURCE_DIR}/vlf")
gtest_discover_tests(test_vlf_script PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)
