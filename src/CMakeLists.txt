# The core library: no VTK. Every .cpp in its folders (geometry, field, io,
# render, object, util) is part of it; headers are included as "folder/name.h".
file(GLOB_RECURSE vlfcore_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vlfcore STATIC ${vlfcore_sources})
target_include_directories(vlfcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(vlfcore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vlfcore PUBLIC ${VLF_CORE_PUBLIC_LIBRARIES} PRIVATE ${VLF_CORE_PRIVATE_LIBRARIES})
