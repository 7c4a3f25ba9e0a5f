# Benchmarks (Google Benchmark): built with the suite, never run as tests.
# Commands and recorded figures: docs/BENCHMARKS.md.
add_executable(bench_field bench_field.cpp)
target_link_libraries(bench_field PRIVATE vlfcore benchmark::benchmark embree)
target_compile_definitions(bench_field PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE vlfcore benchmark::benchmark embree)
target_compile_definitions(bench_render PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_executable(bench_field_file bench_field_file.cpp)
target_link_libraries(bench_field_file PRIVATE vlfcore benchmark::benchmark)
target_compile_definitions(bench_field_file PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# `vlf render --field` as a whole process: only where the command is built.
if(TARGET vlf)
  target_compile_definitions(bench_field_file PRIVATE VLF_EXECUTABLE="$<TARGET_FILE:vlf>")
  add_dependencies(bench_field_file vlf)
endif()
add_executable(bench_shadows bench_shadows.cpp)
target_link_libraries(bench_shadows PRIVATE vlfcore benchmark::benchmark embree)
target_compile_definitions(bench_shadows PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
