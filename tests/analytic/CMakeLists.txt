# Agreement of the field with the reference path tracer on real scenes (label
# analytic): seconds of work each in Release, too slow for the sanitizer
# build, which runs only the unit label.
foreach(name test_reference_agreement test_object_delta test_contact_elements)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vlfcore GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS analytic DISCOVERY_TIMEOUT 60)
endforeach()
