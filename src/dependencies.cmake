# The core's dependencies (docs/ARCHITECTURE.md, "Dependencies"), found by the
# main build and again by the ParaView plugin's (vtkmodules/paraview), which
# links the main build's libvlfcore.a and so needs what it links.
find_package(glm CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PNG REQUIRED)
# OpenVDB ships only a Find module whose folder also holds FindOpenEXR/FindTBB:
# the CONFIG packages above are found first so that those do not shadow them.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
set(VLF_CORE_PUBLIC_LIBRARIES glm::glm TBB::tbb nlohmann_json::nlohmann_json)
set(VLF_CORE_PRIVATE_LIBRARIES
  embree tinyobjloader::tinyobjloader_double OpenEXR::OpenEXR Imath::Imath PNG::PNG OpenVDB::openvdb)
