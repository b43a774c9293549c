#pragma once
// The perceived relation table as the planner reads it: the relation of every perceived
// ordered pair (relation::RelationCheck::table, by name), nothing else.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/relations/triplet.h"

namespace tts::planner {

class RelationTable {
 public:
  void Set(const std::string& subject, const std::string& object, const std::string& relation) {
    relations_[{subject, object}] = relation;
  }
  // The pair's relation, "" when the pair is not perceived.
  std::string Get(const std::string& subject, const std::string& object) const {
    const auto it = relations_.find({subject, object});
    return it == relations_.end() ? std::string() : it->second;
  }
  bool Holds(const relations::Triplet& t) const { return Get(t.subject, t.object) == t.relation; }
  bool Perceived(const std::string& subject, const std::string& object) const { return !Get(subject, object).empty(); }
  const std::map<std::pair<std::string, std::string>, std::string>& pairs() const { return relations_; }

 private:
  std::map<std::pair<std::string, std::string>, std::string> relations_;
};

}  // namespace tts::planner
