// The grammar reads every scenario's instruction, as drawn for real episodes, into exactly the
// task's goal (without its (gripper, not_grasped, x) part), from the instruction and the nouns
// alone.

#include "controllers/tts/planner/instruction_grammar.h"

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "scenarios/task.h"

namespace tts::planner {
namespace {

TEST(InstructionGrammar, ReadsEveryScenarioInstructionIntoItsGoal) {
  const std::filesystem::path dir = config::ResolveDataPath("scenarios/settings");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const scenarios::ScenarioSpec spec = scenarios::LoadScenario(entry.path().string());
    for (int episode = 0; episode < 6; ++episode) {
      const scenarios::Task task(spec, spec.EpisodeSeed(episode));
      std::set<std::string> nouns;
      for (const auto& [x, y] : task.relevant_pairs()) {
        nouns.insert(x);
        nouns.insert(y);
      }
      std::vector<Triplet> want;
      for (const Triplet& g : task.goal())
        if (g.subject != "gripper") want.push_back(g);
      const ParsedInstruction p = ParseInstruction(task.instruction(), {nouns.begin(), nouns.end()});
      EXPECT_EQ(p.goal, want) << entry.path() << " episode " << episode << ": " << task.instruction();
    }
  }
  EXPECT_GE(files, 10);
}

TEST(InstructionGrammar, Forms) {
  const std::vector<std::string> nouns{"gripper",  "red_block", "blue_block", "bitter_melon",
                                       "blue_box", "left_pan",  "right_pan"};
  ParsedInstruction p = ParseInstruction("Stack the blocks from bottom to top: blue block, red block.", nouns);
  EXPECT_EQ(p.form, TaskForm::kStack);
  EXPECT_EQ(p.goal, (std::vector<Triplet>{{"red_block", "on", "blue_block"}}));
  p = ParseInstruction("put the bitter melon into the blue box and the red block into the blue box", nouns);
  EXPECT_EQ(p.form, TaskForm::kPlace);
  EXPECT_EQ(p.goal, (std::vector<Triplet>{{"bitter_melon", "in", "blue_box"}, {"red_block", "in", "blue_box"}}));
  p = ParseInstruction("balance the scale by placing weights in the right tray", nouns);
  EXPECT_EQ(p.form, TaskForm::kBalance);
  EXPECT_EQ(p.goal, (std::vector<Triplet>{{"left_pan", "level", "right_pan"}}));
}

std::string ErrorOf(const std::string& instruction, const std::vector<std::string>& nouns) {
  try {
    ParseInstruction(instruction, nouns);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(InstructionGrammar, RefusesUnknownFormsAndNouns) {
  const std::vector<std::string> nouns{"gripper", "red_block", "blue_block"};
  EXPECT_NE(ErrorOf("make me a sandwich", nouns).find("instruction \"make me a sandwich\": expected one of the forms"),
            std::string::npos);
  EXPECT_NE(ErrorOf("stack the blocks from bottom to top: red block, green block", nouns)
                .find("'green block' names no noun of the scene (perceived: gripper, red_block, blue_block)"),
            std::string::npos);
  EXPECT_NE(ErrorOf("stack the blocks from bottom to top: red block", nouns).find("at least two blocks"),
            std::string::npos);
  EXPECT_NE(ErrorOf("put the red block on the blue block", nouns).find("'the <object> into the <container>'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("balance the scale by placing weights in the right tray", nouns).find("left_pan"),
            std::string::npos);
}

}  // namespace
}  // namespace tts::planner
