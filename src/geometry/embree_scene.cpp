#include "geometry/embree_scene.h"

#include <cmath>

#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace vlf {

namespace {
// Embree's own words for its last error (it may report from any of its
// threads), for the exception that follows.
std::mutex embreeErrorMutex;
std::string embreeErrorText;
void recordEmbreeError(void*, RTCError code, const char* message) {
  const std::lock_guard<std::mutex> lock(embreeErrorMutex);
  embreeErrorText = std::string(message ? message : "no message") + " (error " + std::to_string(int(code)) + ")";
}
std::string lastEmbreeError() {
  const std::lock_guard<std::mutex> lock(embreeErrorMutex);
  return embreeErrorText;
}
} // namespace

void EmbreeScene::startRay(RTCRay8& ray, int k, const glm::dvec3& origin, const glm::dvec3& direction) const {
  const glm::dvec3 o = toLocal(origin);
  ray.org_x[k] = float(o.x);
  ray.org_y[k] = float(o.y);
  ray.org_z[k] = float(o.z);
  ray.dir_x[k] = float(direction.x);
  ray.dir_y[k] = float(direction.y);
  ray.dir_z[k] = float(direction.z);
  ray.tnear[k] = 0.0f;
  ray.time[k] = 0.0f;
  ray.mask[k] = ~0u;
  ray.id[k] = unsigned(k);
  ray.flags[k] = 0;
}

RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice created = rtcNewDevice(nullptr);
    if (!created) throw std::runtime_error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(created, recordEmbreeError, nullptr);
    return created;
  }();
  return device;
}

EmbreeScene::EmbreeScene(const Scene& scene) {
  const Bounds bounds = scene.bounds();
  centre_ = bounds.centre();
  scale_ = bounds.radius() > 0.0 ? bounds.radius() : 1.0;

  RTCDevice device = embreeDevice();
  scene_ = rtcNewScene(device);
  // Parallel rays at grid spacing meet shared edges often: the robust mode keeps
  // them from slipping through cracks between neighbouring triangles.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), scene.positions.size()));
  for (std::size_t i = 0; i < scene.positions.size(); ++i) {
    const glm::dvec3 p = toLocal(scene.positions[i]);
    vertices[3 * i + 0] = float(p.x);
    vertices[3 * i + 1] = float(p.y);
    vertices[3 * i + 2] = float(p.z);
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), scene.triangles.size()));
  for (std::size_t i = 0; i < scene.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c) indices[3 * i + c] = scene.triangles[i][c];
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
    throw std::runtime_error("Embree: scene build failed: " + lastEmbreeError());
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

namespace {
RTCRay makeRay(const EmbreeScene& s, const glm::dvec3& origin, const glm::dvec3& direction, double tnear, double tfar) {
  const glm::dvec3 o = s.toLocal(origin);
  RTCRay ray{};
  ray.org_x = float(o.x);
  ray.org_y = float(o.y);
  ray.org_z = float(o.z);
  ray.dir_x = float(direction.x);
  ray.dir_y = float(direction.y);
  ray.dir_z = float(direction.z);
  ray.tnear = float(tnear / s.scale());
  ray.tfar = std::isinf(tfar) ? std::numeric_limits<float>::infinity() : float(tfar / s.scale());
  ray.mask = ~0u;
  return ray;
}
} // namespace

std::optional<EmbreeScene::Hit> EmbreeScene::intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                                       double tnear, double tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayHit{};
  rayHit.ray = makeRay(*this, origin, direction, tnear, tfar);
  rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rayHit);
  if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return Hit{double(rayHit.ray.tfar) * scale_, rayHit.hit.primID, double(rayHit.hit.u), double(rayHit.hit.v)};
}

bool EmbreeScene::occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tnear, double tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = makeRay(*this, origin, direction, tnear, tfar);
  rtcOccluded1(scene_, &context, &ray);
  return ray.tfar < 0.0f;
}

} // namespace vlf
