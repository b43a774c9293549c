// docs/scenarios.md's table of settings says what the scenario files say: each settings file
// has its row, word for word as ScenarioSummary describes the file.

#include "scenarios/scenario_summary.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/config/data_path.h"

namespace tts::scenarios {
namespace {

TEST(ScenarioSummary, DocsTableMatchesEverySettingsFile) {
  std::ifstream f(config::ResolveDataPath("docs/scenarios.md"));
  std::stringstream docs;
  docs << f.rdbuf();
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(config::ResolveDataPath("scenarios/settings"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string row = ScenarioTableRow(LoadScenario(entry.path().string()));
    EXPECT_NE(docs.str().find(row + "\n"), std::string::npos) << "docs/scenarios.md lacks the row\n" << row;
  }
  EXPECT_GE(files, 10);
}

TEST(ScenarioSummary, NamesThePerturbationsAndTheirTriggers) {
  const std::string s = ScenarioSummary(LoadScenario(config::ResolveDataPath("scenarios/settings/dsb_perturbed.yaml")));
  EXPECT_NE(s.find("more_frogs: 2 frogs added at 6 s"), std::string::npos) << s;
  EXPECT_NE(s.find("fewer_frogs: 2 frogs removed when the goal first holds"), std::string::npos) << s;
}

}  // namespace
}  // namespace tts::scenarios
