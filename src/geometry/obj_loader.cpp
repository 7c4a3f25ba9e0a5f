#include "geometry/obj_loader.h"

#include "util/error.h"
#include "util/progress.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>

// tinyobjloader is lenient: it reads a bad number as 0, skips bad indices and
// unknown materials with a warning. So a validation pass of our own reads the
// file first, line by line, and reports the first problem with its line; only
// a file that passes is handed to tinyobjloader, whose result is then checked
// against what the validation pass saw.

namespace vlf {

namespace {

namespace fs = std::filesystem;

// Larger coordinates or colours are garbage in practice, and squaring them (for
// areas) would overflow the single precision that tinyobjloader stores.
constexpr double maxMagnitude = 1e30;
constexpr std::uint32_t noMaterial = std::numeric_limits<std::uint32_t>::max();
// tinyobjloader would take a UTF-8 byte-order mark for part of the first statement.
constexpr std::string_view byteOrderMark = "\xEF\xBB\xBF";

// Shows a token from the file in a message: quoted, shortened, control bytes hidden.
std::string quote(std::string_view token) {
  constexpr std::size_t maxShown = 40;
  std::string shown = "'";
  for (char c : token.substr(0, maxShown)) shown += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  return shown + (token.size() > maxShown ? "...'" : "'");
}

// The lines of a text, ended by "\n", "\r\n" or "\r" as tinyobjloader ends
// them, so that line numbers agree with its own messages.
class Lines {
public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find_first_of("\r\n", position_), text_.size());
    line = text_.substr(position_, end - position_);
    position_ = end + 1;
    if (end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n') ++position_;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  std::size_t position() const { return position_; }

private:
  std::string_view text_;
  std::size_t position_ = 0, number_ = 0;
};

// Words separated by spaces and tabs, the separators tinyobjloader uses.
class Words {
public:
  explicit Words(std::string_view line) : rest_(line) {}
  std::optional<std::string_view> next() {
    const std::size_t start = rest_.find_first_not_of(" \t");
    if (start == std::string_view::npos) return std::nullopt;
    const std::size_t end = std::min(rest_.find_first_of(" \t", start), rest_.size());
    const std::string_view word = rest_.substr(start, end - start);
    rest_.remove_prefix(end);
    return word;
  }

private:
  std::string_view rest_;
};

// std::from_chars rejects a leading '+', which OBJ writers may emit.
std::string_view withoutPlus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  return token;
}

// The exponent written in a number ("1e-5": -5), 0 when there is none or it
// is not all digits (from_chars then decides).
long writtenExponent(std::string_view token) {
  const std::size_t e = token.find_first_of("eE");
  if (e == std::string_view::npos) return 0;
  std::string_view digits = withoutPlus(token.substr(e + 1));
  long exponent = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
  return error == std::errc() && end == digits.data() + digits.size() ? exponent : 0;
}

// Nothing on success, else the problem with the token.
std::optional<std::string> parseNumber(std::string_view token, double& value) {
  const std::string_view digits = withoutPlus(token);
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) return quote(token) + " is out of range (overflows)";
  if (error != std::errc() || end != digits.data() + digits.size()) return quote(token) + " is not a number";
  // tinyobjloader scales the digits by 10^exponent in two factors, so "0e400",
  // which is 0, becomes 0 * infinity: NaN.
  constexpr long kLargestExponent = std::numeric_limits<double>::max_exponent10;
  if (std::abs(writtenExponent(token)) > kLargestExponent)
    return quote(token) + " has an exponent beyond " + std::to_string(kLargestExponent) + " in magnitude";
  if (!std::isfinite(value)) return quote(token) + " is not a finite number";
  if (std::abs(value) > maxMagnitude) return quote(token) + " exceeds 1e30 in magnitude (overflowing)";
  return std::nullopt;
}

std::size_t lineNumberAt(std::string_view text, std::size_t offset) {
  Lines lines(text);
  std::string_view line;
  while (lines.next(line) && lines.position() <= offset) {
  }
  return lines.number();
}

// The whole file, which must be text, without a byte-order mark; `kind` names
// it in messages.
std::string readTextFile(const fs::path& path, const std::string& kind) {
  std::error_code ignored;
  if (fs::is_directory(path, ignored)) throw InputError(path.string() + ": cannot read " + kind + ": is a directory");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(path.string() + ": cannot open " + kind + ": " + std::strerror(errno));
  std::ostringstream content;
  content << stream.rdbuf();
  if (stream.bad()) throw InputError(path.string() + ": cannot read " + kind + ": " + std::strerror(errno));
  std::string text = std::move(content).str();
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError(path.string() + ":" + std::to_string(lineNumberAt(text, nul)) + ": NUL byte: binary data, not a text " +
                     kind);
  if (text.starts_with(byteOrderMark)) text.erase(0, byteOrderMark.size());
  return text;
}

// The scanned text, handed to tinyobjloader a megabyte at a time: it reads
// the file in one call, and each chunk it takes advances `progress`.
class ChunkedText final : public std::streambuf {
public:
  ChunkedText(std::string_view text, Progress& progress) : text_(text), progress_(progress) {}

private:
  int_type underflow() override {
    if (position_ >= text_.size()) return traits_type::eof();
    const std::size_t size = std::min(chunk, text_.size() - position_);
    char* begin = const_cast<char*>(text_.data()) + position_; // the get area is only read
    setg(begin, begin, begin + size);
    position_ += size;
    progress_.advance(size);
    return traits_type::to_int_type(*begin);
  }

  static constexpr std::size_t chunk = std::size_t(1) << 20;
  std::string_view text_;
  Progress& progress_;
  std::size_t position_ = 0;
};

// Opens a file for tinyobjloader, past a byte-order mark.
std::ifstream openForTinyObj(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return stream;
  char start[byteOrderMark.size()] = {};
  if (!stream.read(start, sizeof start) || std::string_view(start, sizeof start) != byteOrderMark) {
    stream.clear();
    stream.seekg(0);
  }
  return stream;
}

std::string_view withoutTrailingBlanks(std::string_view text) { return text.substr(0, text.find_last_not_of(" \t") + 1); }

std::string_view trimmed(std::string_view text) {
  const std::size_t start = text.find_first_not_of(" \t");
  return start == std::string_view::npos ? std::string_view() : withoutTrailingBlanks(text.substr(start));
}

// tinyobjloader may pass the name with a trailing tab.
fs::path resolveMtlPath(const fs::path& objDirectory, std::string_view name) { return objDirectory / trimmed(name); }

struct MaterialDefinition {
  fs::path file;
  std::size_t line = 0;
  std::string where() const { return file.string() + ":" + std::to_string(line); }
};

// Validates an MTL file: Kd and Ke of every material, numbers and ranges.
// Adds its material names to `defined`.
void scanMtl(const fs::path& path, std::string_view text, std::map<std::string, MaterialDefinition, std::less<>>& defined) {
  Lines lines(text);
  std::string_view line;
  std::string material; // the one the current line belongs to
  const auto reject = [&](const std::string& problem) {
    throw InputError(path.string() + ":" + std::to_string(lines.number()) + ": " +
                     (material.empty() ? "" : "material " + quote(material) + ": ") + problem);
  };
  while (lines.next(line)) {
    Words words(line);
    const std::optional<std::string_view> keyword = words.next();
    if (!keyword || keyword->front() == '#') continue;
    if (*keyword == "newmtl") {
      // tinyobjloader names the material by the rest of the line after one
      // blank, whereas usemtl takes one word: only such a name is usable.
      const std::size_t nameStart = static_cast<std::size_t>(keyword->data() - line.data()) + keyword->size() + 1;
      const std::string_view name = withoutTrailingBlanks(nameStart < line.size() ? line.substr(nameStart) : "");
      material.clear();
      if (name.empty()) reject("newmtl needs a material name");
      if (name.find_first_of(" \t") != std::string_view::npos)
        reject("material name " + quote(name) + " must be one word, one blank after newmtl");
      material = name;
      if (const auto [previous, isNew] = defined.try_emplace(material, MaterialDefinition{path, lines.number()}); !isNew)
        reject("defined twice (first at " + previous->second.where() + ")");
    } else if (*keyword == "Kd" || *keyword == "Ke") {
      if (material.empty()) reject(std::string(*keyword) + " before any newmtl");
      glm::dvec3 value(0.0);
      int count = 0;
      while (const std::optional<std::string_view> word = words.next()) {
        if (count == 3) reject(std::string(*keyword) + " has more than 3 values (r g b)");
        if (const auto problem = parseNumber(*word, value[count])) reject(std::string(*keyword) + ": " + *problem);
        ++count;
      }
      if (count < 3) reject(std::string(*keyword) + " needs 3 values (r g b), found " + std::to_string(count));
      if (const auto problem = *keyword == "Kd" ? reflectanceProblem(value) : emissionProblem(value)) reject(*problem);
    }
  }
}

// What the validation pass learnt about the OBJ file.
struct ObjStructure {
  std::size_t vertexCount = 0;
  std::vector<std::size_t> faceVertexCounts;
  std::vector<std::uint32_t> faceMaterial; // index into usedMaterials, or noMaterial
  std::vector<std::string> usedMaterials;  // in order of first use
  std::map<std::string, MaterialDefinition, std::less<>> definedMaterials;
  std::vector<std::string> warnings;
};

// The validation pass. It keeps the first problem and reads on only to count:
// a mostly unknown file is reported as not OBJ rather than by its first
// oddity, and a face index beyond the vertices so far is told apart from one
// beyond the whole file.
class ObjScanner {
public:
  ObjScanner(fs::path path, bool requireMaterial) : path_(std::move(path)), requireMaterial_(requireMaterial) {}

  // `progress` advances by the bytes scanned.
  ObjStructure scan(std::string_view text, Progress& progress) {
    if (text.empty()) throw InputError(path_.string() + ": empty file (no faces)");
    Lines lines(text);
    std::string_view line;
    std::size_t reported = 0;
    while (lines.next(line)) {
      lineNumber_ = lines.number();
      if (lineNumber_ % 4096 == 0) {
        // The position passes the end by one after a last line without its end of line.
        const std::size_t scanned = std::min(lines.position(), text.size());
        progress.advance(scanned - reported);
        reported = scanned;
      }
      Words words(line);
      const std::optional<std::string_view> keyword = words.next();
      if (!keyword || keyword->front() == '#') continue;
      ++statementCount_;
      statement(*keyword, words, line);
    }
    progress.advance(text.size() - reported);
    finish();
    return std::move(structure_);
  }

private:
  struct ForwardReference {
    std::size_t line, index, verticesBefore;
  };

  void statement(std::string_view keyword, Words& words, std::string_view line) {
    if (line.back() == '\\') fail("line continuation ('\\' at the end) is not supported");
    if (keyword == "v") {
      if (!failed()) vertex(words);
      ++structure_.vertexCount;
    } else if (keyword == "vt") {
      ++texcoordCount_;
    } else if (keyword == "vn") {
      ++normalCount_;
    } else if (keyword == "f") {
      if (!failed()) face(words);
    } else if (keyword == "usemtl") {
      if (!failed()) useMaterial(words);
    } else if (keyword == "mtllib") {
      if (!failed()) materialLibrary(words);
    } else if (!isIgnoredObjKeyword(keyword)) {
      if (unknownCount_++ == 0) firstUnknown_ = {lineNumber_, quote(keyword)};
    }
  }

  // Valid OBJ that does not describe our triangles: normals, groups, lines,
  // free-form geometry, display attributes.
  static bool isIgnoredObjKeyword(std::string_view keyword) {
    for (const char* known : {"vp", "l", "p", "o", "g", "s", "mg", "cstype", "deg", "bmat", "step", "curv", "curv2",
                              "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "lod", "usemap", "maplib",
                              "bevel", "c_interp", "d_interp", "shadow_obj", "trace_obj", "ctech", "stech", "call",
                              "csh"})
      if (keyword == known) return true;
    return false;
  }

  void vertex(Words& words) {
    int count = 0;
    while (const std::optional<std::string_view> word = words.next()) {
      double value = 0.0;
      if (const auto problem = parseNumber(*word, value)) return fail("vertex coordinate " + *problem);
      ++count;
    }
    if (count < 3) fail("vertex needs 3 coordinates (x y z), found " + std::to_string(count));
  }

  void face(Words& words) {
    const std::size_t faceNumber = structure_.faceVertexCounts.size() + 1;
    std::size_t corners = 0;
    while (const std::optional<std::string_view> word = words.next()) {
      if (!vertexReference(*word)) return;
      ++corners;
    }
    if (corners < 3)
      return fail("face " + std::to_string(faceNumber) + " has " + std::to_string(corners) +
                  (corners == 1 ? " vertex" : " vertices") + "; a face needs at least 3");
    if (currentMaterial_ == noMaterial) {
      if (requireMaterial_) return fail("face " + std::to_string(faceNumber) + " has no material: no usemtl before it");
      ++facesWithoutMaterial_;
    }
    structure_.faceVertexCounts.push_back(corners);
    structure_.faceMaterial.push_back(currentMaterial_);
  }

  // One corner of a face: v, v/vt, v//vn or v/vt/vn. False when it failed.
  bool vertexReference(std::string_view reference) {
    std::string_view parts[3];
    std::size_t partCount = 0;
    for (std::string_view rest = reference;;) {
      if (partCount == 3) return failBadReference(reference);
      const std::size_t slash = rest.find('/');
      parts[partCount++] = rest.substr(0, slash);
      if (slash == std::string_view::npos) break;
      rest.remove_prefix(slash + 1);
    }
    // tinyobjloader reads an empty part as index 0, which it rejects; only the
    // texture part of v//vn may be empty.
    if (parts[0].empty() || (partCount >= 2 && parts[partCount - 1].empty())) return failBadReference(reference);
    if (!index(parts[0], structure_.vertexCount, "vertex", true)) return false;
    if (partCount >= 2 && !parts[1].empty() && !index(parts[1], texcoordCount_, "texture coordinate", false)) return false;
    return partCount < 3 || index(parts[2], normalCount_, "normal", false);
  }

  bool failBadReference(std::string_view reference) {
    fail("face corner " + quote(reference) + " is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
    return false;
  }

  // OBJ indices count from 1; negative ones count back from the last element
  // defined so far. False when it failed.
  bool index(std::string_view text, std::size_t definedSoFar, const std::string& element, bool isVertex) {
    long long value = 0;
    const std::string_view digits = withoutPlus(text);
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const auto available = static_cast<long long>(definedSoFar);
    if (error != std::errc() || end != digits.data() + digits.size()) {
      fail("face " + element + " index " + quote(text) + " is not an integer index");
    } else if (value == 0) {
      fail("face " + element + " index 0 is out of range: OBJ indices start at 1");
    } else if (value > available && isVertex) {
      forwardReference_ = ForwardReference{lineNumber_, static_cast<std::size_t>(value), definedSoFar};
    } else if (value < -available || value > available) {
      fail("face " + element + " index " + std::to_string(value) + " is out of range: only " + std::to_string(definedSoFar) +
           " defined before this line");
    } else {
      return true;
    }
    return false;
  }

  void useMaterial(Words& words) {
    const std::optional<std::string_view> name = words.next();
    if (!name) return fail("usemtl needs a material name");
    if (!structure_.definedMaterials.contains(*name)) {
      std::string libraries;
      for (const fs::path& library : mtlFiles_) libraries += (libraries.empty() ? "" : ", ") + library.string();
      return fail("usemtl " + quote(*name) + ": no such material " +
                  (libraries.empty() ? "(no mtllib before this line)" : "in " + libraries));
    }
    const auto [used, isNew] =
        usedMaterialIndex_.try_emplace(std::string(*name), static_cast<std::uint32_t>(structure_.usedMaterials.size()));
    if (isNew) structure_.usedMaterials.emplace_back(*name);
    currentMaterial_ = used->second;
  }

  void materialLibrary(Words& words) {
    const std::optional<std::string_view> name = words.next();
    if (!name) return fail("mtllib needs a file name");
    // tinyobjloader stops at the first file of a line that it can read.
    if (words.next()) return fail("mtllib names several files; give each its own mtllib line");
    if (!loadedLibraries_.emplace(*name).second) return; // tinyobjloader reads each once
    const fs::path mtlPath = resolveMtlPath(path_.parent_path(), *name);
    std::string text;
    try {
      text = readTextFile(mtlPath, "MTL file");
    } catch (const InputError& error) {
      return fail(std::string("mtllib: ") + error.what());
    }
    mtlFiles_.push_back(mtlPath);
    try {
      scanMtl(mtlPath, text, structure_.definedMaterials);
    } catch (const InputError& error) {
      firstProblem_ = error.what(); // names the MTL file and its line
    }
  }

  bool failed() const { return firstProblem_ || forwardReference_; }

  void fail(const std::string& problem) {
    if (!failed()) firstProblem_ = path_.string() + ":" + std::to_string(lineNumber_) + ": " + problem;
  }

  void finish() {
    const std::string file = path_.string();
    if (unknownCount_ * 2 > statementCount_)
      throw InputError(file + ": not an OBJ file: " + std::to_string(unknownCount_) + " of " +
                       std::to_string(statementCount_) + " statements are unknown (line " +
                       std::to_string(firstUnknown_.first) + ": " + firstUnknown_.second + ")");
    if (firstProblem_) throw InputError(*firstProblem_);
    if (const auto& forward = forwardReference_) {
      const std::string where = file + ":" + std::to_string(forward->line) + ": face refers to vertex " +
                                std::to_string(forward->index);
      if (forward->index <= structure_.vertexCount)
        throw InputError(where + ", which is defined after the face (only " + std::to_string(forward->verticesBefore) +
                         " vertices before this line)");
      throw InputError(where + ", which is out of range: the file has " + std::to_string(structure_.vertexCount) +
                       " vertices");
    }
    if (structure_.faceVertexCounts.empty())
      throw InputError(file + ": no faces (" + std::to_string(structure_.vertexCount) + " vertices, 0 faces)");
    if (unknownCount_ > 0)
      structure_.warnings.push_back(file + ": ignored " + std::to_string(unknownCount_) +
                                    " unknown statements (first on line " + std::to_string(firstUnknown_.first) + ": " +
                                    firstUnknown_.second + ")");
    if (facesWithoutMaterial_ > 0)
      structure_.warnings.push_back(file + ": " + std::to_string(facesWithoutMaterial_) +
                                    " faces have no usemtl; they get the default grey reflectance 0.8");
  }

  const fs::path path_;
  const bool requireMaterial_;
  ObjStructure structure_;
  std::size_t lineNumber_ = 0, statementCount_ = 0, unknownCount_ = 0, facesWithoutMaterial_ = 0;
  std::size_t texcoordCount_ = 0, normalCount_ = 0;
  std::pair<std::size_t, std::string> firstUnknown_;
  std::uint32_t currentMaterial_ = noMaterial;
  std::set<std::string, std::less<>> loadedLibraries_;
  std::map<std::string, std::uint32_t, std::less<>> usedMaterialIndex_;
  std::vector<fs::path> mtlFiles_;
  std::optional<std::string> firstProblem_;
  std::optional<ForwardReference> forwardReference_;
};

// Opens MTL files beside the OBJ file, as the validation pass did.
class MtlFileReader final : public tinyobj::MaterialReader {
public:
  explicit MtlFileReader(fs::path objDirectory) : objDirectory_(std::move(objDirectory)) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* materialIndex, std::string* warning, std::string* error) override {
    if (trimmed(name).empty()) return false; // the directory itself would open
    std::ifstream stream = openForTinyObj(resolveMtlPath(objDirectory_, name));
    if (!stream) return false;
    tinyobj::LoadMtl(materialIndex, materials, &stream, warning, error);
    return true;
  }

private:
  fs::path objDirectory_;
};

glm::dvec3 toVector(const tinyobj::real_t (&rgb)[3]) { return glm::dvec3(rgb[0], rgb[1], rgb[2]); }

// Turns tinyobjloader's result into a Scene, fan-triangulating each polygon
// (which keeps its winding), after checking it against the validation pass.
class SceneBuilder {
public:
  SceneBuilder(const fs::path& path, const ObjStructure& structure) : file_(path.string()), structure_(structure) {}

  Scene build(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
              const std::vector<tinyobj::material_t>& materials) {
    Scene scene;
    if (attrib.vertices.size() != 3 * structure_.vertexCount) inconsistent("vertex count");
    // Through tinyobjloader's real_t: single precision in the build vlfcore
    // links, about 1e-7 relative, far below what a render can show.
    scene.positions.reserve(structure_.vertexCount);
    for (std::size_t i = 0; i < structure_.vertexCount; ++i) {
      scene.positions.emplace_back(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
      // Every number passed the validation pass; tinyobjloader's own parsing
      // must not make one infinite or NaN behind its back.
      const glm::dvec3& p = scene.positions.back();
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(file_ + ": vertex " + std::to_string(i + 1) +
                         ": tinyobjloader reads a coordinate as infinite or NaN (a number too long or too large)");
    }
    addMaterials(scene, materials);
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : shapes) {
      const tinyobj::mesh_t& mesh = shape.mesh;
      std::size_t offset = 0;
      for (std::size_t k = 0; k < mesh.num_face_vertices.size(); ++k, ++face) {
        if (face >= structure_.faceVertexCounts.size()) inconsistent("face count");
        // tinyobjloader keeps a polygon's size in a byte: the validation pass
        // has the real size.
        const std::size_t corners = structure_.faceVertexCounts[face];
        if (mesh.num_face_vertices[k] != static_cast<unsigned char>(corners) || offset + corners > mesh.indices.size())
          inconsistent("face " + std::to_string(face + 1) + " size");
        const std::uint32_t material = sceneMaterial(face, mesh.material_ids[k], materials);
        const auto corner = [&](std::size_t i) {
          const int vertex = mesh.indices[offset + i].vertex_index;
          if (vertex < 0 || static_cast<std::size_t>(vertex) >= structure_.vertexCount)
            inconsistent("face " + std::to_string(face + 1) + " index");
          return static_cast<std::uint32_t>(vertex);
        };
        for (std::size_t i = 1; i + 1 < corners; ++i) {
          scene.triangles.emplace_back(corner(0), corner(i), corner(i + 1));
          scene.triangleMaterial.push_back(material);
        }
        offset += corners;
      }
      if (offset != mesh.indices.size()) inconsistent("face corner count");
    }
    if (face != structure_.faceVertexCounts.size()) inconsistent("face count");
    return scene;
  }

private:
  // The used materials in order, then the default for faces without usemtl.
  void addMaterials(Scene& scene, const std::vector<tinyobj::material_t>& materials) {
    std::map<std::string, std::size_t, std::less<>> byName;
    for (std::size_t i = 0; i < materials.size(); ++i) byName.try_emplace(materials[i].name, i);
    for (const std::string& name : structure_.usedMaterials) {
      const auto found = byName.find(name);
      if (found == byName.end()) inconsistent("material " + quote(name));
      const tinyobj::material_t& loaded = materials[found->second];
      Material material{name, toVector(loaded.diffuse), toVector(loaded.emission)};
      // The validation pass checked the decimal values; these are as stored.
      if (const std::optional<std::string> problem = materialProblem(material))
        throw InputError(structure_.definedMaterials.at(name).where() + ": material " + quote(name) + ": " + *problem);
      scene.materials.push_back(material);
    }
    defaultMaterial_ = static_cast<std::uint32_t>(scene.materials.size());
    if (std::find(structure_.faceMaterial.begin(), structure_.faceMaterial.end(), noMaterial) !=
        structure_.faceMaterial.end())
      scene.materials.push_back(Material{"default", glm::dvec3(0.8), glm::dvec3(0.0)});
  }

  std::uint32_t sceneMaterial(std::size_t face, int loadedMaterial, const std::vector<tinyobj::material_t>& materials) {
    const std::uint32_t expected = structure_.faceMaterial[face];
    const bool agrees = expected == noMaterial
                            ? loadedMaterial == -1
                            : loadedMaterial >= 0 && static_cast<std::size_t>(loadedMaterial) < materials.size() &&
                                  materials[static_cast<std::size_t>(loadedMaterial)].name == structure_.usedMaterials[expected];
    if (!agrees) inconsistent("material of face " + std::to_string(face + 1));
    return expected == noMaterial ? defaultMaterial_ : expected;
  }

  [[noreturn]] void inconsistent(const std::string& what) const {
    throw InputError(file_ + ": tinyobjloader read the " + what +
                     " differently from the validation pass, from the same bytes");
  }

  std::string file_;
  const ObjStructure& structure_;
  std::uint32_t defaultMaterial_ = noMaterial;
};

} // namespace

Scene loadObj(const std::filesystem::path& path, bool requireEmitter, LoadReport* report, bool quiet) {
  const std::string file = path.string();
  const std::string text = readTextFile(path, "OBJ file");
  // Two passes over the bytes: the validation, then tinyobjloader's.
  Progress progress("reading " + path.filename().string(), 2 * text.size(), "bytes", quiet);
  const ObjStructure structure = ObjScanner(path, requireEmitter).scan(text, progress);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  ChunkedText chunks(text, progress);
  std::istream stream(&chunks);
  MtlFileReader mtlReader(path.parent_path());
  // Not triangulated: tinyobjloader's triangulation may reorder corners, and
  // we fan-triangulate in linear time keeping the winding.
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &stream, &mtlReader,
                        /*triangulate=*/false, /*default_vcols_fallback=*/false))
    throw InputError(file + ": tinyobjloader: " +
                     (error.empty() ? "cannot read the file" : error.substr(0, error.find_last_not_of(" \n") + 1)));
  // tinyobjloader's warnings are not passed on: the validation pass rejects
  // or reports everything they can be about.

  progress.finish();
  Scene scene = SceneBuilder(path, structure).build(attrib, shapes, materials);
  const std::size_t dropped = dropDegenerateTriangles(scene, file);
  if (requireEmitter && !scene.hasEmitter()) throw InputError(file + ": no emitter: no material has Ke > 0");
  if (report) {
    report->droppedDegenerate = dropped;
    report->warnings = structure.warnings;
    if (dropped > 0)
      report->warnings.push_back(file + ": dropped " + std::to_string(dropped) + " degenerate (zero-area) triangles");
  }
  return scene;
}

} // namespace vlf
