#pragma once
// vlf bench's object sections (issue #12): what the object changes in the
// image against the path tracer, per case of data/object-cases.json and per
// mode (the delta error, src/render/image_metrics.h), and what a move costs:
// its split, and how it grows with the object's size and with directions x
// resolution.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace vlf::cli {

struct BenchObjectOptions {
  std::filesystem::path folder; // where the references are cached
  int size = 128;               // of the case images
  int referenceSpp = 4096;
  bool quick = false;           // the first case, and no growth table
};

// Both sections as bench.json, summary.md and bench.csv have them (CSV rows of
// configuration "object-case" and "object-move").
struct BenchObjectSections {
  nlohmann::json json;
  std::string markdown, csv;
};
BenchObjectSections benchObject(const BenchObjectOptions& options);

} // namespace vlf::cli
