#include "harness/inspect/dataset_input.h"

#include <exception>
#include <new>

#include <nlohmann/json.hpp>

namespace tts::inspect {

void RethrowAsInputError(const std::string& path, const std::string& where) {
  std::string what;
  try {
    throw;
  } catch (const DatasetInputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    what = "out of memory (corrupt sizes?)";
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "unknown error";
  }
  // Keep it one line.
  for (char& c : what)
    if (c == '\n' || c == '\r') c = ' ';
  if (what.find(path) != std::string::npos) throw DatasetInputError(what);
  throw DatasetInputError(path + ": " + (where.empty() ? "" : where + ": ") + what);
}

dataset::DatasetReader OpenDataset(const std::string& path) {
  return GuardRead(path, "", [&] { return dataset::DatasetReader(path); });
}

std::optional<int> RecordEvery(const std::string& env_args_json) {
  const nlohmann::json env = nlohmann::json::parse(env_args_json, nullptr, /*allow_exceptions=*/false);
  if (env.is_discarded() || !env.is_object()) return std::nullopt;
  const auto c = env.find("collection");
  if (c == env.end() || !c->is_object()) return std::nullopt;
  const auto k = c->find("record_every");
  if (k == c->end() || !k->is_number_integer()) return std::nullopt;
  const long long v = k->get<long long>();
  if (v < 1 || v > 1000000) return std::nullopt;
  return static_cast<int>(v);
}

std::string DemoNames(const std::vector<dataset::DemoInfo>& demos) {
  if (demos.empty()) return "none";
  std::string out;
  size_t i = 0;
  while (i < demos.size()) {
    size_t j = i;
    while (j + 1 < demos.size() && demos[j + 1].index == demos[j].index + 1) ++j;
    if (!out.empty()) out += ", ";
    out += demos[i].name;
    if (j > i) out += (j == i + 1 ? ", " : " .. ") + demos[j].name;
    i = j + 1;
  }
  return out;
}

const dataset::DemoInfo& FindDemo(const dataset::DatasetReader& reader, const std::string& which) {
  const std::string name = which.rfind("demo_", 0) == 0 ? which : "demo_" + which;
  for (const dataset::DemoInfo& d : reader.demos())
    if (d.name == name) return d;
  throw DatasetInputError(reader.path() + ": no demo '" + which + "'; the file has " +
                          std::to_string(reader.demos().size()) + " demos: " + DemoNames(reader.demos()));
}

}  // namespace tts::inspect
