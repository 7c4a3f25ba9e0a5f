# Bad command-line input: test_cli runs the built vlf executable as a child
# process and checks the message, the exit status 2 and that no output file is
# left or clobbered. Label cli. vlf exists only in builds with VLF_WITH_VTK.
if(TARGET vlf)
  add_executable(test_cli test_cli.cpp)
  target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE
    VLF_EXECUTABLE="$<TARGET_FILE:vlf>" VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_dependencies(test_cli vlf)
  gtest_discover_tests(test_cli PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)
endif()

# The commands through the ./vlf script, from a temporary folder with relative
# paths: outputs there only, the source tree unchanged. Label cli.
if(TARGET vlf)
  add_executable(test_working_folder test_working_folder.cpp)
  target_link_libraries(test_working_folder PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_working_folder PRIVATE VLF_SCRIPT="${PROJECT_SOURCE_DIR}/vlf"
    VLF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VLF_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(test_working_folder vlf)
  gtest_discover_tests(test_working_folder PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)
endif()

# The ./vlf script's package and build stamps, on a copy of it in a small
# CMake project of its own. Label cli.
add_executable(test_vlf_script test_vlf_script.cpp)
target_link_libraries(test_vlf_script PRIVATE GTest::gtest_main)
target_compile_definitions(test_vlf_script PRIVATE VLF_SCRIPT="${PROJECT_SOURCE_DIR}/vlf")
gtest_discover_tests(test_vlf_script PROPERTIES LABELS cli ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)

# `vlf bench --quick` end to end (label bench), from a temporary folder with
# relative paths: the table, the plots and the summary are written there and
# hold together, the source tree is unchanged. Minutes of work; its plots are
# drawn with VTK without an X server.
if(TARGET vlf)
  add_executable(test_bench_quick test_bench_quick.cpp)
  target_link_libraries(test_bench_quick PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_bench_quick PRIVATE VLF_EXECUTABLE="$<TARGET_FILE:vlf>"
    VLF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VLF_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(test_bench_quick vlf)
  add_test(NAME bench_quick COMMAND test_bench_quick)
  set_tests_properties(bench_quick PROPERTIES LABELS bench ${VLF_WITHOUT_X} TIMEOUT 1200)
endif()
