#include "io/scene_bytes.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace vlf {

namespace {

// Values in the machine's own layout: both ends are the same build.
class ByteWriter {
public:
  void raw(const void* data, std::size_t size) { bytes_.append(static_cast<const char*>(data), size); }
  template <typename T> void value(const T& v) { raw(&v, sizeof v); }
  void count(std::size_t n) { value(std::uint64_t(n)); }
  void string(const std::string& s) {
    count(s.size());
    raw(s.data(), s.size());
  }
  template <typename T> void vector(const std::vector<T>& values) {
    count(values.size());
    raw(values.data(), values.size() * sizeof(T));
  }
  std::string take() { return std::move(bytes_); }

private:
  std::string bytes_;
};

class ByteReader {
public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  void raw(void* data, std::size_t size) {
    need(size);
    std::memcpy(data, bytes_.data() + at_, size);
    at_ += size;
  }
  template <typename T> T value() {
    T v;
    raw(&v, sizeof v);
    return v;
  }
  // A count of items of `itemSize` bytes each, refused when the bytes left cannot hold them.
  std::size_t count(std::size_t itemSize) {
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - at_) / itemSize) throw std::runtime_error("the scene's bytes are cut short");
    return std::size_t(n);
  }
  std::string string() {
    std::string s(count(1), '\0');
    raw(s.data(), s.size());
    return s;
  }
  template <typename T> std::vector<T> vector() {
    std::vector<T> values(count(sizeof(T)));
    raw(values.data(), values.size() * sizeof(T));
    return values;
  }
  void finish() const {
    if (at_ != bytes_.size()) throw std::runtime_error("the scene's bytes have bytes left over");
  }

private:
  void need(std::size_t size) const {
    if (size > bytes_.size() - at_) throw std::runtime_error("the scene's bytes are cut short");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

// The smallest a material takes: its name's length, reflectance and emission.
constexpr std::size_t minimumMaterialBytes = sizeof(std::uint64_t) + 2 * sizeof(glm::dvec3);

} // namespace

std::string sceneToBytes(const Scene& scene, const LoadReport& report) {
  ByteWriter out;
  out.vector(scene.positions);
  out.vector(scene.triangles);
  out.vector(scene.triangleMaterial);
  out.count(scene.materials.size());
  for (const Material& m : scene.materials) {
    out.string(m.name);
    out.value(m.reflectance);
    out.value(m.emission);
  }
  out.count(report.droppedDegenerate);
  out.count(report.warnings.size());
  for (const std::string& warning : report.warnings) out.string(warning);
  return out.take();
}

Scene sceneFromBytes(std::string_view bytes, LoadReport* report) {
  ByteReader in(bytes);
  Scene scene;
  scene.positions = in.vector<glm::dvec3>();
  scene.triangles = in.vector<glm::uvec3>();
  scene.triangleMaterial = in.vector<std::uint32_t>();
  scene.materials.resize(in.count(minimumMaterialBytes));
  for (Material& m : scene.materials) {
    m.name = in.string();
    m.reflectance = in.value<glm::dvec3>();
    m.emission = in.value<glm::dvec3>();
  }
  LoadReport read;
  read.droppedDegenerate = in.value<std::uint64_t>();
  read.warnings.resize(in.count(sizeof(std::uint64_t)));
  for (std::string& warning : read.warnings) warning = in.string();
  in.finish();
  if (report) *report = std::move(read);
  return scene;
}

} // namespace vlf
