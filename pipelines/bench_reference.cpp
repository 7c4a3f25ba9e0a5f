#include "bench_reference.h"

#include "io/image.h"
#include "io/text_file.h"

#include <fstream>
#include <iostream>
#include <sstream>

namespace vlf::cli {

namespace fs = std::filesystem;

ReferenceImage cachedReference(const Scene& scene, const Camera& camera, int spp, std::uint32_t seed,
                               const fs::path& folder, const std::string& name) {
  std::ostringstream key;
  key << std::hex << scene.hash() << std::dec << "-" << camera.width << "x" << camera.height << "-" << spp << "-"
      << seed << "-" << camera.eye.x << "," << camera.eye.y << "," << camera.eye.z << "-" << camera.at.x << ","
      << camera.at.y << "," << camera.at.z << "-" << camera.fovDegrees;
  const fs::path exr = folder / ("reference-" + name + ".exr");
  const fs::path variance = folder / ("reference-" + name + ".variance.exr");
  const fs::path keyFile = folder / ("reference-" + name + ".key");
  if (fs::exists(exr) && fs::exists(variance) && fs::exists(keyFile)) {
    std::ifstream in(keyFile);
    std::string stored, seconds;
    std::getline(in, stored);
    std::getline(in, seconds);
    if (stored == key.str()) {
      std::cout << "bench: " << name << ": ground truth from " << exr.string() << "\n";
      ReferenceImage cached{readExr(exr), readExr(variance)};
      cached.seconds = std::stod(seconds);
      return cached;
    }
  }
  std::cout << "bench: " << name << ": ground truth, " << spp << " paths per pixel" << std::endl;
  PathTracerOptions options;
  options.samplesPerPixel = spp;
  options.seed = seed;
  const ReferenceImage truth = pathTrace(scene, camera, options);
  writeExr(truth.radiance, exr);
  writeExr(truth.variance, variance);
  writeTextFile(keyFile, key.str() + "\n" + std::to_string(truth.seconds) + "\n");
  return truth;
}

} // namespace vlf::cli
