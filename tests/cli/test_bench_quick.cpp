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

bool isFraction(const nlohmann::json& v) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0.0 && v.get<double>() < 1.0;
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
    // The path tracer converges: its error falls as the samples grow.
    const nlohmann::json& curve = c["path_tracer"];
    ASSERT_GE(curve.size(), 3u);
    for (std::size_t i = 1; i < curve.size(); ++i)
      EXPECT_LT(curve[i]["relative_rmse"].get<double>(), curve[i - 1]["relative_rmse"].get<double>());
    ASSERT_EQ(c["field"].size(), 3u); // the presets
    for (const nlohmann::json& point : c["field"]) {
      SCOPED_TRACE(point["label"].get<std::string>());
      EXPECT_TRUE(isFraction(point["block_error"])) << point["block_error"];
      EXPECT_TRUE(isFraction(point["relative_rmse"])) << point["relative_rmse"];
      EXPECT_GT(point["build_seconds"].get<double>(), 0.0);
      EXPECT_GT(point["file_bytes"].get<double>(), 0.0);
      EXPECT_GT(point["peak_memory_bytes"].get<double>(), 0.0);
      EXPECT_FALSE(point["surfaces"].empty());
    }
    // More directions, rays and elements: less bias.
    EXPECT_LT(c["field"][2]["block_error"].get<double>(), c["field"][0]["block_error"].get<double>());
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
