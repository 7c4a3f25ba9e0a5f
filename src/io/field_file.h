#pragma once
// A light field on disk: an OpenVDB file (format version 2).
//
// Grids, in this order:
//   pair_00000 .. pair_NNNNN  one Int32Grid per antipodal direction pair p, in
//       the subfield's own index space: voxel (i, j, k) holds the element id of
//       the k-th crossing (k = 0, 1, ... along +w) of ray c = j * n + i; the
//       background is -1 and only real crossings are active. k counts
//       crossings, it is not a depth: the file keeps the order of the
//       elements along a ray, not where they are.
//   radiance, irradiance, direct_irradiance  Vec3DGrids, the solution per
//       element side x = 2 * element + side (side 0 front, 1 back) at voxel
//       (x / 64, x / 8 % 8, x % 8): leaf x / 512 holds sides 512 at a time,
//       every voxel in use, so that reading them is a few blocks. Doubles, as
//       the build holds them, so that a loaded field renders bit for bit as
//       the built one; 16-bit halves on disk with FieldFileOptions::halfFloat.
// The element mesh is not stored: ElementMesh(scene, elementSize) rebuilds it
// exactly, so only the scene hash (that it is the same scene) and a checksum
// of the subdivision (that this vlf subdivides as the writer did) are kept.
// Nor is the transport, which assembleTransport rebuilds from the subfields.
//
// Each pair grid's transform places its voxels on the ray grid in the world:
// indexToWorld(i, j, k) = rayOrigin(i, j) + k * spacing * w, voxel size the
// spacing on all three axes. OpenVDB centres voxel (i, j, k) on that index
// point, so the voxel of a ray's first crossing covers exactly the ray's tube
// where it enters the window; the crossings that follow stack up along w one
// cell each, a picture of their order and not of where they are.
// Grid metadata (vlf_ prefixed): pair, direction_index, antipode_index,
// frame_u, frame_v, frame_w (= the direction), window_centre, window_radius,
// resolution, spacing, solid_angle, traced_rays, skipped_cells. The solution
// grids keep OpenVDB's identity transform: their index space is not a place.
// File metadata: format_version, scene_hash (hex), the build parameters
// (directions, resolution, element_size, tolerance, max_iterations,
// direct_samples: whether the field carries the emitters' first bounce),
// elements, element_mesh_checksum, iterations, converged, build_stats and
// ledger (JSON text), and file_checksum: 64 bits over every byte of the file,
// its own 16 hex digits taken as '0's. The checksum is verified before
// OpenVDB decodes anything, since neither its codecs nor its reader detect
// damage (OpenVDB 10 can even overrun a buffer on a damaged size); then
// vdb_walk.h bounds every size in the raw bytes, which a checksum cannot do
// for a file made on purpose.
//
// Only field_file.cpp includes OpenVDB headers, which compile slowly.
#include "field/light_field.h"
#include "geometry/scene.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vlf {

struct FieldFileOptions {
  bool halfFloat = false; // solution as 16-bit floats: half the size, 3 significant digits
  // Blosc (or zlib when OpenVDB lacks Blosc) on the voxel buffers. Without it
  // the inactive voxels of a node are still left out, which costs nothing.
  bool compress = true;
  bool quiet = true; // no progress on the terminal
};

// Throws InputError naming the file when it cannot be written; leaves no
// partial file behind (AtomicFile). std::invalid_argument when the field does
// not belong to the scene or is internally inconsistent.
void saveLightField(const LightField& field, const Scene& scene, const std::filesystem::path& path,
                    const FieldFileOptions& options = {});

// The field as saved, without tracing or propagating: the element mesh is
// rebuilt from the scene, the solution is the stored one. What rendering does
// not need is left in the file until first used (LightField::subfields,
// transport): the pair grids are decoded then, in parallel, and the transport
// assembled from them. InputError naming the file for a missing, unreadable,
// foreign, out-of-version, damaged or inconsistent file (the checksum and the
// structure walk cover every byte at once; the pair grids' own consistency is
// checked when they are decoded) or when it was built for another scene.
// Unless quiet, rebuilding the element mesh (seconds at a million
// triangles) shows progress.
LightField loadLightField(const std::filesystem::path& path, const Scene& scene, bool quiet = true);

struct PairGridInfo {
  std::string name; // pair_00042
  std::size_t pair = 0;
  std::size_t direction = 0, antipode = 0; // indices into DirectionSet::withCount(parameters.directions)
  SubfieldGrid grid;                       // frame, window centre and radius, resolution
  double spacing = 0.0;                    // cell size, scene units
  double solidAngle = 0.0;                 // of each of the two directions
  std::uint64_t crossings = 0;             // active voxels
  std::uint64_t tracedRays = 0, skippedCells = 0;
  glm::dmat4 indexToWorld{1.0}; // the grid's transform, acting on (i, j, k, 1)
};

struct FieldFileInfo {
  int formatVersion = 0;
  std::uint64_t sceneHash = 0;
  FieldParameters parameters;
  std::size_t grids = 0;           // pair grids and the three solution grids
  std::vector<PairGridInfo> pairs; // in pair order
  std::uint64_t elements = 0;
  std::uint64_t elementMeshChecksum = 0; // of every triangle's subdivision
  int iterations = 0;
  bool converged = false;
  BuildStats stats; // of the build that wrote the file
  std::vector<LedgerEntry> ledger;
  bool halfFloat = false;  // solution stored as 16-bit floats
  std::string compression; // as OpenVDB names it, e.g. "blosc + active values"
};

// Metadata only, for `vlf inspect`: the file is read once for its checksum,
// but no voxel is decoded. InputError as for loadLightField, except that no
// scene is needed or compared.
FieldFileInfo readFieldFileInfo(const std::filesystem::path& path);

} // namespace vlf
