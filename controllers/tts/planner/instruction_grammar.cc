#include "controllers/tts/planner/instruction_grammar.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "common/relations/vocabulary.h"

namespace tts::planner {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\n.");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\n.");
  return s.substr(a, b - a + 1);
}

bool StartsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// Splits "a, b and c" / "a and b" / "a, b, c" into its items.
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::string rest = text;
  while (true) {
    size_t comma = rest.find(',');
    size_t und = rest.find(" and ");
    size_t at = std::min(comma, und);
    if (at == std::string::npos) {
      items.push_back(Trim(rest));
      break;
    }
    items.push_back(Trim(rest.substr(0, at)));
    rest = rest.substr(at + (at == comma ? 1 : 5));
    if (StartsWith(Trim(rest), "and ")) rest = Trim(rest).substr(4);
  }
  return items;
}

class Grounding {
 public:
  Grounding(const std::string& instruction, const std::vector<std::string>& nouns)
      : instruction_(instruction), nouns_(nouns) {}

  std::string Noun(std::string phrase) const {
    phrase = Trim(phrase);
    if (StartsWith(phrase, "the ")) phrase = phrase.substr(4);
    std::string name = Trim(phrase);
    std::replace(name.begin(), name.end(), ' ', '_');
    for (const std::string& n : nouns_)
      if (Lower(n) == name) return n;
    std::string known;
    for (const std::string& n : nouns_) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("instruction \"" + instruction_ + "\": '" + phrase +
                                "' names no noun of the scene (perceived: " + known + ")");
  }
  [[noreturn]] void Fail(const std::string& expected) const {
    throw std::invalid_argument("instruction \"" + instruction_ + "\": expected " + expected);
  }

 private:
  const std::string& instruction_;
  const std::vector<std::string>& nouns_;
};

}  // namespace

std::string ToString(TaskForm form) {
  switch (form) {
    case TaskForm::kBalance:
      return "balance";
    case TaskForm::kStack:
      return "stack";
    case TaskForm::kPlace:
      return "place";
  }
  return "?";
}

ParsedInstruction ParseInstruction(const std::string& instruction, const std::vector<std::string>& scene_nouns) {
  const Grounding g(instruction, scene_nouns);
  const std::string text = Lower(Trim(instruction));
  ParsedInstruction out;
  const std::string balance = "balance the scale";
  const std::string stack = "stack the blocks from bottom to top:";
  const std::string put = "put ";
  if (StartsWith(text, balance)) {
    for (const char* pan : {relations::kLeftPan, relations::kRightPan})
      if (std::find(scene_nouns.begin(), scene_nouns.end(), pan) == scene_nouns.end())
        g.Fail(std::string("a scene with the scale's ") + pan + " (it is not perceived)");
    out.form = TaskForm::kBalance;
    out.goal.push_back({relations::kLeftPan, relations::kLevel, relations::kRightPan});
    return out;
  }
  if (StartsWith(text, stack)) {
    out.form = TaskForm::kStack;
    const std::vector<std::string> items = SplitList(text.substr(stack.size()));
    if (items.size() < 2) g.Fail("at least two blocks after 'bottom to top:'");
    std::vector<std::string> order;
    for (const std::string& item : items) {
      if (item.empty()) g.Fail("a block's name between the commas");
      order.push_back(g.Noun(item));
    }
    for (size_t i = 1; i < order.size(); ++i) out.goal.push_back({order[i], relations::kOn, order[i - 1]});
    return out;
  }
  if (StartsWith(text, put)) {
    out.form = TaskForm::kPlace;
    for (const std::string& phrase : SplitList(text.substr(put.size()))) {
      const size_t into = phrase.find(" into ");
      if (into == std::string::npos) g.Fail("phrases of the form 'the <object> into the <container>'");
      out.goal.push_back({g.Noun(phrase.substr(0, into)), relations::kIn, g.Noun(phrase.substr(into + 6))});
    }
    return out;
  }
  g.Fail(
      "one of the forms 'balance the scale ...', 'stack the blocks from bottom to top: ...', 'put the <object> "
      "into the <container> ...'");
}

}  // namespace tts::planner
