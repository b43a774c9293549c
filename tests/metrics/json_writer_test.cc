#include "metrics/json_writer.h"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/metrics/metrics_test_util.h"

namespace tts::metrics {
namespace {

TEST(JsonWriter, WritesEveryCellAndTheFailures) {
  Table1Inputs in;
  in.notes = {"planner: embedded (stand-in for GPT-4o)"};
  in.result_files_read = 18;
  const Table1 t = BuildTable1(testing::HandMadeRecords(), in);
  std::ostringstream out;
  JsonWriter().Write(t, out);
  const nlohmann::json j = nlohmann::json::parse(out.str());

  EXPECT_EQ(j["table"], "I");
  EXPECT_EQ(j["result_files_read"], 18);
  EXPECT_EQ(j["records_used"], 16);
  EXPECT_EQ(j["notes"][0], "planner: embedded (stand-in for GPT-4o)");
  EXPECT_EQ(j["warnings"].size(), 1u);
  ASSERT_EQ(j["columns"].size(), 7u);
  EXPECT_EQ(j["columns"][6]["id"], "dpp_perturbed");
  EXPECT_EQ(j["columns"][6]["label"], "DPP Perturbed");

  ASSERT_EQ(j["rows"].size(), t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = j["rows"][r];
    EXPECT_EQ(row["controller"], t.rows[r].controller);
    EXPECT_EQ(row["label"], t.rows[r].label);
    EXPECT_EQ(row["privileged"], t.rows[r].privileged);
    EXPECT_EQ(row["average"].get<double>(), *t.rows[r].average);
    EXPECT_EQ(row["average_columns"], t.rows[r].average_columns);
    ASSERT_EQ(row["cells"].size(), 7u);
    for (std::size_t c = 0; c < 7; ++c) {
      const auto& cell = row["cells"][c];
      const Table1Cell& want = t.rows[r].cells[c];
      EXPECT_EQ(cell["column"], t.columns[c].id);
      EXPECT_EQ(cell["successes"], want.successes);
      EXPECT_EQ(cell["n"], want.n);
      EXPECT_EQ(cell["errors"], want.errors);
      if (want.empty()) {
        EXPECT_TRUE(cell["rate"].is_null());
        EXPECT_TRUE(cell["ci_low"].is_null());
      } else {
        EXPECT_EQ(cell["rate"].get<double>(), want.rate);
        EXPECT_EQ(cell["ci_low"].get<double>(), want.ci.low);
        EXPECT_EQ(cell["ci_high"].get<double>(), want.ci.high);
      }
    }
  }
  const auto& expert = j["rows"][2];
  EXPECT_EQ(expert["label"], "expert (privileged)");
  const auto& bc_failure = j["rows"][0]["failures"][0];
  EXPECT_EQ(bc_failure["outcome"], "time_limit");
  EXPECT_EQ(bc_failure["count"], 4);
  ASSERT_EQ(bc_failure["examples"].size(), 3u);
  EXPECT_EQ(bc_failure["examples"][0]["scenario"], "ss_unseen");
  EXPECT_EQ(bc_failure["examples"][0]["seed"], 1u);
}

}  // namespace
}  // namespace tts::metrics
