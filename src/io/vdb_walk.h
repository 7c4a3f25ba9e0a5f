#pragma once
// A bounded walk over the raw bytes of a field file, before OpenVDB reads it.
//
// OpenVDB 10.0.1's reader trusts what it reads: it allocates any string or
// metadata length, any compressed block size, loads bytes into bools, and
// reads an uncompressed block into a buffer before checking its size. The
// checksum stops damage, not a file made on purpose, so this walk follows the
// reader through everything io::File::open and readGrid will read (header,
// file metadata, grid descriptors, each grid's metadata, transform, tree
// topology and leaf buffers) and checks each length, count, offset and bool
// against the bytes left and against what vlf writes: Int32 and Vec3D grids
// with 5-4-3 trees, vlf's metadata types, affine and uniform scale maps, Blosc,
// zip or no compression. Compressed blocks are not decoded, only their size
// prefixes (and Blosc's own header) are bounded by the node's value count.
//
// Every node takes bytes of the file and every internal node must have a
// child (vlf's trees are built leaf by leaf), so the tree OpenVDB then builds
// is at most some 64 times the file's size, nothing a length can inflate.
//
// No OpenVDB headers: the format is read here as bytes.
#include <string>
#include <string_view>

namespace vlf {

// Throws InputError "<fileName>: inconsistent: <problem> (at byte N)" at the
// first thing out of bounds or unlike a vlf field file.
void walkVdbStructure(std::string_view file, const std::string& fileName);

} // namespace vlf
