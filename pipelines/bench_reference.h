#pragma once
// Path-traced ground truths for vlf bench, kept in its output folder between
// runs (path tracing them is most of a run's time): a key file beside each
// image says what it is of, and a stale or missing one is traced anew.
#include "render/camera.h"
#include "render/path_tracer.h"
#include "geometry/scene.h"

#include <filesystem>
#include <string>

namespace vlf::cli {

// `name` names the files in `folder`: reference-NAME.exr, .variance.exr, .key.
ReferenceImage cachedReference(const Scene& scene, const Camera& camera, int spp, std::uint32_t seed,
                               const std::filesystem::path& folder, const std::string& name);

} // namespace vlf::cli
