# Bad command-line input: test_cli runs the built vlf executable as a child
# process and checks the message, the exit status 2 and that no output file is
# left or clobbered. Label cli. vlf exists only in builds with VLF_WITH_VTK.
if(TARGET vlf)
  add_executable(test_cli test_cli.cpp)
  target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE
    VLF_EXECUTABLE="$<TARGET_FILE:vlf>" VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_dependencies(test_cli vlf)
  gtest_discover_tests(test_cli PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
endif()

# `vlf bench --quick` end to end (label bench): the table, the plots and the
# summary are written and hold together. Minutes of work; draws with VTK, so
# it needs the X server that ./vlf test provides.
if(TARGET vlf)
  add_executable(test_bench_quick test_bench_quick.cpp)
  target_link_libraries(test_bench_quick PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_bench_quick PRIVATE VLF_EXECUTABLE="$<TARGET_FILE:vlf>"
    VLF_BENCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/bench-quick")
  add_dependencies(test_bench_quick vlf)
  add_test(NAME bench_quick COMMAND test_bench_quick)
  set_tests_properties(bench_quick PROPERTIES LABELS bench TIMEOUT 1200)
endif()
