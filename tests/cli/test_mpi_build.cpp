// `mpirun -np K vlf build` (issue 14), ranks over loopback: the same file, bit
// for bit, for any K; a ledger that balances; a field refused by one process
// for its memory built across ranks whose share fits; and a rank that fails or
// is killed ends the job with nothing written.
#include "../folder_for_tests.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kVlf = VLF_EXECUTABLE;
const fs::path kScenes = fs::path(VLF_DATA_DIR) / "scenes";

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

class MpiBuild : public TestWithFolder {
protected:
  // `vlf build ARGS` in the test's folder, across `ranks` ranks (0: no
  // mpirun at all), with `environment` before it; its exit status, and its
  // stdout and stderr in `output`.
  int build(int ranks, const std::string& args, const std::string& environment = "") {
    std::string line = "cd '" + folder.string() + "' && " + environment + " ";
    // mpirun refuses root without these; CI runs as root.
    if (ranks > 0)
      line += "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun "
              "-np " + std::to_string(ranks) + " ";
    line += "'" + kVlf + "' build " + args + " > out.txt 2>&1";
    const int status = std::system(line.c_str());
    output = readText(folder / "out.txt");
    fs::remove(folder / "out.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // What the folder holds besides `keep`: a failed build must leave nothing.
  std::vector<std::string> strayFiles(const std::vector<std::string>& keep) const {
    std::vector<std::string> stray;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (std::find(keep.begin(), keep.end(), name) == keep.end()) stray.push_back(name);
    }
    return stray;
  }

  std::string output;
};

// A field whose file, report and ledger the tests compare across rank counts.
struct Built {
  std::string bytes;
  nlohmann::json report;
};

} // namespace

TEST_F(MpiBuild, OneTwoAndThreeRanksWriteTheSameBytesAndLedger) {
  struct Case {
    std::string scene, quality;
  };
  for (const Case& c : {Case{"cornell-box.obj", "default"}, Case{"rooms-with-blocks.obj", "draft"}}) {
    SCOPED_TRACE(c.scene);
    const std::string scene = (kScenes / c.scene).string();
    std::vector<Built> built;
    for (int ranks : {0, 1, 2, 3}) {
      std::string name = "k";
      name += std::to_string(ranks);
      const std::string args = "'" + scene + "' --reproducible --quality " + c.quality;
      ASSERT_EQ(build(ranks, args + " -o " + name + ".vdb --report " + name + ".json"), 0) << output;
      built.push_back({readText(folder / (name + ".vdb")), nlohmann::json::parse(readText(folder / (name + ".json")))});
      EXPECT_EQ(built.back().report["ranks"], std::max(ranks, 1));
    }
    const nlohmann::json& ledger = built[0].report["ledger"];
    ASSERT_GT(ledger.size(), 1u);
    // The emitted power is what is absorbed, escapes, is left unshot or
    // is the direct light's quadrature error: to rounding.
    EXPECT_LT(ledger.back()["imbalance"].get<double>(), 1e-9);
    EXPECT_TRUE(built[0].report["stats"]["converged"].get<bool>());
    for (std::size_t k = 1; k < built.size(); ++k) {
      SCOPED_TRACE("ranks " + std::to_string(k));
      EXPECT_EQ(built[k].report["ledger"], ledger);
      EXPECT_EQ(built[k].report["stats"], built[0].report["stats"]);
      ASSERT_EQ(built[k].bytes.size(), built[0].bytes.size());
      EXPECT_TRUE(built[k].bytes == built[0].bytes);
    }
  }
}

TEST_F(MpiBuild, AFieldTooBigForOneProcessIsBuiltAcrossRanksWhoseShareFits) {
  const std::string scene = (kScenes / "cornell-box.obj").string();
  // At the default preset one process needs about 248 MB, each of three 153 MB.
  const std::string limited = "'" + scene + "' --reproducible --max-memory 180M -o limited.vdb";
  EXPECT_EQ(build(0, limited), 2);
  EXPECT_NE(output.find("--resolution 128: the field needs about 248 MB"), std::string::npos) << output;
  EXPECT_NE(output.find("as would 3 ranks"), std::string::npos) << output;
  EXPECT_EQ(strayFiles({}), std::vector<std::string>());

  EXPECT_EQ(build(2, limited), 2);
  EXPECT_NE(output.find("needs about 197 MB per rank"), std::string::npos) << output;
  EXPECT_EQ(occurrences(output, "vlf: error:"), 1u) << output;

  ASSERT_EQ(build(3, limited), 0) << output;
  ASSERT_EQ(build(0, "'" + scene + "' --reproducible -o whole.vdb"), 0) << output;
  EXPECT_TRUE(readText(folder / "limited.vdb") == readText(folder / "whole.vdb"));
}

TEST_F(MpiBuild, BadInputIsToldOnceWithStatus2) {
  EXPECT_EQ(build(3, "missing.obj -o field.vdb"), 2);
  EXPECT_EQ(occurrences(output, "missing.obj: cannot open"), 1u) << output;
  EXPECT_EQ(strayFiles({}), std::vector<std::string>());
}

// VLF_TEST_RANK_FAILURE=RANK:COLLECTIVE:HOW (pipelines/mpi_communicator.h):
// collective 0 is the ranks' agreement on the input, 3 the exchange of the
// transport's segments, and the last ones collect the subfields at rank 0.
TEST_F(MpiBuild, ARankThatFailsMidBuildEndsTheJobWithStatus2AndWritesNothing) {
  const std::string scene = (kScenes / "cornell-box.obj").string();
  for (const std::string failure : {"1:3:error", "2:6:error", "0:4:error"}) {
    SCOPED_TRACE(failure);
    std::ofstream(folder / "field.vdb") << "an older field\n";
    EXPECT_EQ(build(3, "'" + scene + "' --quality draft -o field.vdb", "VLF_TEST_RANK_FAILURE=" + failure), 2)
        << output;
    const std::string rank = failure.substr(0, 1);
    EXPECT_NE(output.find("vlf: error: rank " + rank + " of 3: failure injected at collective"), std::string::npos)
        << output;
    EXPECT_EQ(readText(folder / "field.vdb"), "an older field\n");
    EXPECT_EQ(strayFiles({"field.vdb"}), std::vector<std::string>());
  }
}

TEST_F(MpiBuild, AKilledRankEndsTheJobAndWritesNothing) {
  const std::string scene = (kScenes / "cornell-box.obj").string();
  for (const std::string failure : {"1:3:kill", "2:6:kill"}) {
    SCOPED_TRACE(failure);
    std::ofstream(folder / "field.vdb") << "an older field\n";
    // mpirun reports the signal and exits with 128 + 9; the surviving ranks
    // are ended by it before rank 0 writes anything.
    EXPECT_EQ(build(3, "'" + scene + "' --quality draft -o field.vdb", "VLF_TEST_RANK_FAILURE=" + failure), 137)
        << output;
    EXPECT_NE(output.find("rank " + failure.substr(0, 1)), std::string::npos) << output;
    EXPECT_NE(output.find("signal 9"), std::string::npos) << output;
    EXPECT_EQ(readText(folder / "field.vdb"), "an older field\n");
    EXPECT_EQ(strayFiles({"field.vdb"}), std::vector<std::string>());
  }
}

// vlf build --ranks K runs mpirun itself: the same file as one process, and
// a killed rank is a failed build like any other, with status 2, its reason
// and nothing written, where mpirun alone exits with 137.
TEST_F(MpiBuild, RanksRunsTheJobAndAKilledRankIsStatus2) {
  const std::string scene = (kScenes / "cornell-box.obj").string();
  const std::string args = "'" + scene + "' --reproducible --quality draft";
  ASSERT_EQ(build(0, args + " -o one.vdb"), 0) << output;
  ASSERT_EQ(build(0, args + " --ranks 3 -o three.vdb"), 0) << output;
  EXPECT_TRUE(readText(folder / "three.vdb") == readText(folder / "one.vdb"));

  std::ofstream(folder / "field.vdb") << "an older field\n";
  EXPECT_EQ(build(0, args + " --ranks 3 -o field.vdb", "VLF_TEST_RANK_FAILURE=1:3:kill"), 2) << output;
  EXPECT_NE(output.find("vlf: error: the build across 3 ranks failed (mpirun: exit status 137, a rank was killed); "
                        "nothing was written"),
            std::string::npos)
      << output;
  EXPECT_EQ(readText(folder / "field.vdb"), "an older field\n");

  // A rank's own error is told once, by that rank.
  EXPECT_EQ(build(0, args + " --ranks 3 -o field.vdb", "VLF_TEST_RANK_FAILURE=2:6:error"), 2) << output;
  EXPECT_EQ(occurrences(output, "vlf: error:"), 1u) << output;
  EXPECT_EQ(readText(folder / "field.vdb"), "an older field\n");
  EXPECT_EQ(strayFiles({"one.vdb", "three.vdb", "field.vdb"}), std::vector<std::string>());

  // Under mpirun the ranks are mpirun's.
  EXPECT_EQ(build(2, args + " --ranks 3 -o other.vdb"), 2) << output;
  EXPECT_NE(output.find("--ranks cannot be given under mpirun"), std::string::npos) << output;
}
