// `vlf bench --quick`, end to end, from a temporary folder with relative
// paths: it runs, writes bench.json, bench.csv, a plot per configuration and
// the summary to -o, and replaces its own section of the --markdown file,
// leaving the rest of it alone; nothing else is written there, and nothing in
// the source tree.
#include "source_listing.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The slope of log(relative RMSE) against log(samples per pixel), least squares.
double convergenceSlope(const nlohmann::json& curve) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = double(curve.size());
  for (const nlohmann::json& p : curve) {
    const double x = std::log(p["spp"].get<double>()), y = std::log(p["relative_rmse"].get<double>());
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace

TEST(BenchQuick, WritesTheTablePlotsAndSummary) {
  const fs::path work = fs::temp_directory_path() / ("vlf-bench-quick-" + std::to_string(getpid()));
  const fs::path folder = work / "bench", docs = work / "docs", markdown = docs / "BENCHMARKS.md";
  fs::remove_all(work);
  fs::create_directories(docs);
  const auto source = vlf::test::sourceListing();
  const std::string head = "# Benchmarks\n\nText before.\n\n", tail = "\nText after.\n";
  const std::string stale = "<!-- vlf bench quick: begin (written by vlf bench, do not edit) -->\nstale figures\n"
                            "<!-- vlf bench quick: end -->\n";
  std::ofstream(markdown) << head << stale << tail;

  const std::string command = "cd " + work.string() + " && " + VLF_EXECUTABLE +
                              " bench --quick -o bench --markdown docs/BENCHMARKS.md > log.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << readText(work / "log.txt");

  const nlohmann::json report = nlohmann::json::parse(readText(folder / "bench.json"));
  EXPECT_FALSE(report["machine"]["cpu"].get<std::string>().empty());
  ASSERT_EQ(report["configurations"].size(), 2u);
  for (const nlohmann::json& c : report["configurations"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    // The path tracer is unbiased and its samples independent of the ground
    // truth's: its error goes as 1/sqrt(samples), that is 1/sqrt(time), the
    // time of a path being the same at any count (measured slopes -0.52 and
    // -0.53 over 4..256 spp; a correlated or biased estimate strays from it).
    const nlohmann::json& curve = c["path_tracer"];
    ASSERT_GE(curve.size(), 5u);
    EXPECT_NEAR(convergenceSlope(curve), -0.5, 0.08) << curve;
    // The presets, draft to high: each finer one has less per-pixel error
    // (measured 6.8%, 4.5%, 3.2% for the Cornell box, 10.2%, 5.4%, 3.9% with
    // the sphere) and less bias (block error 1.12%, 0.70%, 0.56% and 1.09%,
    // 0.68%, 0.55%; the path tracer's at 256 paths is 0.49%). The runs are
    // deterministic: the margins are the code's, not noise.
    const nlohmann::json& field = c["field"];
    ASSERT_EQ(field.size(), 3u);
    for (std::size_t i = 1; i < field.size(); ++i) {
      SCOPED_TRACE(field[i]["label"].get<std::string>());
      EXPECT_LT(field[i]["block_error"].get<double>(), field[i - 1]["block_error"].get<double>());
      EXPECT_LT(field[i]["relative_rmse"].get<double>(), 0.8 * field[i - 1]["relative_rmse"].get<double>());
      EXPECT_FALSE(field[i]["surfaces"].empty());
    }
    const fs::path plot = folder / ("quick-" + c["name"].get<std::string>() + ".png");
    EXPECT_GT(fs::file_size(plot), 10000u) << plot;
    EXPECT_TRUE(fs::exists(docs / "bench" / plot.filename())) << "the picture beside the Markdown file";
  }
  EXPECT_EQ(report["configurations"][1]["object_modes"].size(), 20u); // 4 shading x 5 shadow modes

  // The object's effect against the path tracer: in --quick the first case,
  // each mode's delta error, the field mode's well below the former default's.
  const nlohmann::json& cases = report["object"]["cases"];
  ASSERT_EQ(cases.size(), 1u);
  const nlohmann::json& modes = cases[0]["modes"];
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_EQ(modes[0]["shading"], "field");
  EXPECT_EQ(modes[2]["shadows"], "soft");
  EXPECT_LT(modes[0]["delta_error"].get<double>(), 0.5 * modes[2]["delta_error"].get<double>());
  // What a move costs: a row per object at the default preset, each with rays cut and a solve.
  const nlohmann::json& moves = report["object"]["moves"];
  ASSERT_EQ(moves.size(), 5u);
  for (const nlohmann::json& m : moves) {
    EXPECT_GT(m["cut_rays"].get<double>(), 1000.0);
    EXPECT_GT(m["iterations"].get<int>(), 0);
  }

  const std::string csv = readText(folder / "bench.csv");
  EXPECT_EQ(csv.rfind("configuration,kind,label,", 0), 0u);
  EXPECT_NE(csv.find("cornell-sphere,field,default,"), std::string::npos);

  const std::string summary = readText(folder / "summary.md"), updated = readText(markdown);
  EXPECT_NE(summary.find("| default |"), std::string::npos) << summary;
  EXPECT_EQ(updated.find("stale figures"), std::string::npos) << updated;
  EXPECT_EQ(updated.rfind(head, 0), 0u) << "the text before the section is kept";
  EXPECT_NE(updated.find(summary), std::string::npos);
  EXPECT_EQ(updated.substr(updated.size() - tail.size()), tail) << "the text after the section is kept";

  // Nothing but the outputs asked for, and the source tree as it was.
  std::set<std::string> written;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(work))
    if (entry.is_regular_file()) written.insert(fs::relative(entry.path(), work).string());
  for (const std::string& file : written)
    EXPECT_TRUE(file == "log.txt" || file.starts_with("bench/") || file == "docs/BENCHMARKS.md" ||
                file.starts_with("docs/bench/"))
        << "written outside the folders asked for: " << file;
  vlf::test::expectSourceUnchanged(source);
  if (!HasFailure()) fs::remove_all(work);
}
