// the fuzz targets' seed corpora and the reproducers of what they found
// (tests/fuzz/corpus/TARGET/, tests/fuzz/regressions/TARGET/) replayed through the normal
// build: each input either loads or throws hbal::Error, never anything else, never a crash.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/fuzz_inputs.h"
#include "test_paths.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;
using Runner = std::function<fuzz::Outcome(std::string_view, const std::string&)>;

std::vector<fs::path> Files(const std::string& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// temporaries in the test's working folder (the build folder), removed by the runner
struct Result {
  int inputs = 0, loaded = 0;
  std::string errors;  // file: message, one a line
};

Result Replay(const std::string& folder, const Runner& run) {
  Result result;
  const std::string work = fs::current_path().string();
  for (const fs::path& file : Files(folder)) {
    ++result.inputs;
    try {
      fuzz::Outcome outcome = run(Read(file), work);
      if (outcome.loaded) {
        ++result.loaded;
      } else {
        result.errors += file.filename().string() + ": " + outcome.error + "\n";
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": threw a non-hbal::Error: " << e.what();
    }
  }
  return result;
}

TEST(FuzzRegressions, ScenarioLoaderCorpusLoadsEveryShippedScenario) {
  // the seed corpus is the shipped scenarios: all of them must load
  Result r = Replay(testing::RepoPath("tests/fuzz/corpus/scenario_loader"),
                    fuzz::RunScenarioLoader);
  EXPECT_GE(r.inputs, 10);
  EXPECT_EQ(r.loaded, r.inputs) << r.errors;
}

TEST(FuzzRegressions, ScenarioOverridesCorpusMostlyLoads) {
  // the seeds are valid overrides but for one (an empty contact list): at most one fails
  Result r = Replay(testing::RepoPath("tests/fuzz/corpus/scenario_overrides"),
                    fuzz::RunScenarioOverrides);
  EXPECT_GE(r.inputs, 10);
  EXPECT_GE(r.loaded, r.inputs - 1) << r.errors;
}

TEST(FuzzRegressions, ModelIoCorpusLoads) {
  Result r = Replay(testing::RepoPath("tests/fuzz/corpus/model_io"), fuzz::RunModelIo);
  EXPECT_GE(r.inputs, 1);
  EXPECT_EQ(r.loaded, r.inputs) << r.errors;
}

TEST(FuzzRegressions, MjcfStepCorpusStepsEveryRobot) {
  // the seeds are the project's robots: each loads and takes its 10 steps under a controller
  Result r = Replay(testing::RepoPath("tests/fuzz/corpus/mjcf_step"), fuzz::RunMjcfStep);
  EXPECT_GE(r.inputs, 4);
  EXPECT_EQ(r.loaded, r.inputs) << r.errors;
}

// the reproducers: an hbal::Error or a load, nothing else (a crash fails the test binary)
TEST(FuzzRegressions, ScenarioLoaderFindings) {
  Replay(testing::RepoPath("tests/fuzz/regressions/scenario_loader"), fuzz::RunScenarioLoader);
}

TEST(FuzzRegressions, ScenarioOverridesFindings) {
  Replay(testing::RepoPath("tests/fuzz/regressions/scenario_overrides"),
         fuzz::RunScenarioOverrides);
}

TEST(FuzzRegressions, ModelIoFindings) {
  Replay(testing::RepoPath("tests/fuzz/regressions/model_io"), fuzz::RunModelIo);
}

// what each reproducer found, and the error it now gives: a substring of the message
struct Finding {
  const char* target;
  const char* file;
  const char* message;
};

TEST(FuzzRegressions, EachFindingIsAnErrorNamingItsCause) {
  // the loader's and --set's: an ASan stack-overflow (a cycle recursed for ever) or a libFuzzer
  // timeout (a value copied 10^8 times)
  const Finding findings[] = {
      {"scenario_loader", "alias_cycle.yaml", ":4: lists and maps nested deeper than 64"},
      {"scenario_loader", "alias_cycle_in_map.yaml", ":5: lists and maps nested deeper than 64"},
      {"scenario_loader", "alias_laughs.yaml", "more than 1000000 values"},
      {"scenario_overrides", "alias_cycle", "--set expect.final_support=&a [*a]: the value"},
      {"scenario_overrides", "alias_cycle_in_map", "nests deeper than 64"},
      {"scenario_overrides", "alias_laughs", "holds more than 10000 values"},
      // the (fixed before the fuzzer ran): json's out_of_range escaped, an int wrapped
      {"model_io", "number_out_of_range.json", "'epsilon' holds a number out of range"},
      {"model_io", "int_out_of_range.json", "'nv' must be an integer in the range"},
  };
  const std::string work = fs::current_path().string();
  for (const Finding& f : findings) {
    const fs::path file = testing::RepoPath("tests/fuzz/regressions/") + f.target + "/" + f.file;
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const std::string bytes = Read(file);
    const std::string target = f.target;
    const Runner run = target == "scenario_loader"      ? Runner(fuzz::RunScenarioLoader)
                       : target == "scenario_overrides" ? Runner(fuzz::RunScenarioOverrides)
                                                        : Runner(fuzz::RunModelIo);
    fuzz::Outcome outcome = run(bytes, work);
    EXPECT_FALSE(outcome.loaded) << file;
    EXPECT_NE(outcome.error.find(f.message), std::string::npos)
        << file << ": " << outcome.error;
  }
}

TEST(FuzzRegressions, OverrideInputSplitsAtTheFirstEmptyLine) {
  fuzz::OverrideInput a = fuzz::SplitOverrideInput("a=1\nb=2\n\nname: x\n");
  ASSERT_EQ(a.overrides.size(), 2u);
  EXPECT_EQ(a.overrides[1], "b=2");
  EXPECT_EQ(a.base, "name: x\n");
  fuzz::OverrideInput b = fuzz::SplitOverrideInput("a=1");
  ASSERT_EQ(b.overrides.size(), 1u);
  EXPECT_EQ(b.base, fuzz::kOverrideBase);
}

}  // namespace
}  // namespace hbal
