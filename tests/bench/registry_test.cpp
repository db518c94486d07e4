#include "bench/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tests/testing/temp_dir.h"

namespace posebench::bench {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = POSEBENCH_SOURCE_DIR;

TEST(RegistryTest, EveryEstimatorIsWhatItsDescriptorSaysAndBuildsWithItsDefaults) {
  ASSERT_FALSE(Estimators().empty());
  std::set<std::string> names;
  for (const EstimatorInfo& info : Estimators()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name << " twice";
    EXPECT_TRUE(std::regex_match(info.name, std::regex("[a-z][a-z0-9_]*"))) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_EQ(info.description.find('\n'), std::string::npos) << info.name << ": one line";
    EXPECT_NE(info.needs, 0u) << info.name;
    EXPECT_NE(info.gives, 0u) << info.name;
    EXPECT_EQ(FindEstimator(info.name), &info);
    std::string error;
    const auto estimator = info.create({}, &error);
    ASSERT_TRUE(estimator) << info.name << ": " << error;
    EXPECT_EQ(estimator->Name(), info.name);
    EXPECT_EQ(estimator->Needs(), info.needs);
    EXPECT_EQ(estimator->Gives(), info.gives);
    ASSERT_EQ(estimator->OptionValues().size(), info.options.size()) << info.name;
    for (std::size_t i = 0; i < info.options.size(); ++i) {
      EXPECT_EQ(estimator->OptionValues()[i].first, info.options[i].name);
      EXPECT_EQ(estimator->OptionValues()[i].second, info.options[i].default_value);
      EXPECT_FALSE(info.options[i].doc.empty()) << info.name << "." << info.options[i].name;
    }
    // A built-in estimator is the folder of its name.
    EXPECT_TRUE(fs::exists(kSource / "algorithms" / info.name / "CMakeLists.txt")) << info.name;
  }
  EXPECT_TRUE(std::is_sorted(Estimators().begin(), Estimators().end(),
                             [](const auto& a, const auto& b) { return a.name < b.name; }));
}

TEST(RegistryTest, TheReadmeTableIsTheRegistrys) {
  const std::string readme = testing::ReadText(kSource / "README.md");
  const std::string header = "| name | needs | gives | what |\n";
  const auto start = readme.find(header);
  ASSERT_NE(start, std::string::npos) << "README.md has no estimator table";
  auto end = start;
  while (end < readme.size() && readme[end] == '|') end = readme.find('\n', end) + 1;
  EXPECT_EQ(readme.substr(start, end - start), EstimatorsMarkdownTable())
      << "README.md's estimator table is not the registry's: replace it with the output of "
         "`posebench list estimators --markdown`";
}

// The estimators a folder's CMakeLists.txt declares it builds on: the names after USES in its
// posebench_add_estimator(...) call (algorithms/CMakeLists.txt), which it links.
std::set<std::string> UsedEstimators(const fs::path& folder) {
  std::set<std::string> used;
  const fs::path cmake = folder / "CMakeLists.txt";
  if (!fs::exists(cmake)) return used;
  const std::string text = testing::ReadText(cmake);
  const std::regex call("posebench_add_estimator\\(([^)]*)\\)");
  for (std::sregex_iterator m(text.begin(), text.end(), call), e; m != e; ++m) {
    std::istringstream words((*m)[1].str());
    bool after_uses = false;
    for (std::string w; words >> w;) {
      if (w == "USES") after_uses = true;
      else if (after_uses) used.insert(w);
    }
  }
  return used;
}

// The build links an estimator's tests with its own library, algorithms/common and the
// libraries of the estimators it declares it uses (USES); this holds its includes to the same,
// so that not even a header of sim/, bench/ or an undeclared estimator slips in.
TEST(RegistryTest, AnEstimatorFolderIncludesOnlyAlgorithmsCommonAndItself) {
  const std::regex include("#include \"([^\"]+)\"");
  int folders = 0;
  for (const auto& folder : fs::directory_iterator(kSource / "algorithms")) {
    if (!folder.is_directory()) continue;
    const std::string name = folder.path().filename().string();
    ++folders;
    const std::set<std::string> used = UsedEstimators(folder.path());
    for (const std::string& u : used) {
      EXPECT_TRUE(fs::exists(kSource / "algorithms" / u / "CMakeLists.txt")) << name << " USES " << u << ", no estimator";
      EXPECT_NE(u, name) << name << " USES itself";
    }
    for (const auto& file : fs::recursive_directory_iterator(folder.path())) {
      const std::string ext = file.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      const std::string text = testing::ReadText(file.path());
      for (std::sregex_iterator m(text.begin(), text.end(), include), e; m != e; ++m) {
        const std::string path = (*m)[1];
        const bool allowed = path.rfind("algorithms/common/", 0) == 0 || path.rfind("algorithms/" + name + "/", 0) == 0 ||
                             std::any_of(used.begin(), used.end(), [&path](const std::string& u) {
                               return path.rfind("algorithms/" + u + "/", 0) == 0;
                             });
        EXPECT_TRUE(allowed) << file.path() << " includes " << path
                             << (used.empty() ? "" : " (its CMakeLists.txt declares USES of others only)");
      }
    }
  }
  EXPECT_GE(folders, 3);  // common and the two reference estimators at least
}

// USES is read from the folder's own call, and only after the keyword.
TEST(RegistryTest, UsedEstimatorsAreTheNamesAfterUses) {
  EXPECT_EQ(UsedEstimators(kSource / "algorithms" / "face_pose_lsm"), std::set<std::string>{"skin_tracker"});
  EXPECT_TRUE(UsedEstimators(kSource / "algorithms" / "torso_pca").empty());
}

}  // namespace
}  // namespace posebench::bench
