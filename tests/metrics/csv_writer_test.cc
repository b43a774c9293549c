#include "metrics/csv_writer.h"

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/metrics/metrics_test_util.h"

namespace tts::metrics {
namespace {

using testing::HandMadeRecords;
using testing::MakeRecord;

// A minimal RFC 4180 reader: rows of fields, quoted fields may hold commas and "".
std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      field.clear();
      rows.push_back(row);
      row.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

TEST(CsvWriter, ParsesBackToTheSameNumbers) {
  std::vector<ResultRecord> records = HandMadeRecords();
  records.push_back(MakeRecord("odd, \"quoted\" name", "dsb", "perturbed", 1, true));
  const Table1 t = BuildTable1(records);
  std::ostringstream out;
  CsvWriter().Write(t, out);
  const auto rows = ParseCsv(out.str());

  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"controller", "column", "successes", "n", "rate", "ci_low", "ci_high",
                                               "privileged", "perturbed", "fully_perturbed"}));
  ASSERT_EQ(rows.size(), 1 + t.rows.size() * 8);
  std::size_t at = 1;
  for (const Table1Row& row : t.rows) {
    for (std::size_t c = 0; c < row.cells.size(); ++c, ++at) {
      const auto& f = rows[at];
      ASSERT_EQ(f.size(), 10u) << out.str();
      const Table1Cell& cell = row.cells[c];
      EXPECT_EQ(f[0], row.controller);
      EXPECT_EQ(f[1], t.columns[c].label);
      EXPECT_EQ(std::stoi(f[2]), cell.successes);
      EXPECT_EQ(std::stoi(f[3]), cell.n);
      if (cell.empty()) {
        EXPECT_EQ(f[4], "");
        EXPECT_EQ(f[5], "");
        EXPECT_EQ(f[6], "");
      } else {
        EXPECT_EQ(std::strtod(f[4].c_str(), nullptr), cell.rate) << f[4];
        EXPECT_EQ(std::strtod(f[5].c_str(), nullptr), cell.ci.low) << f[5];
        EXPECT_EQ(std::strtod(f[6].c_str(), nullptr), cell.ci.high) << f[6];
      }
      EXPECT_EQ(f[7], row.privileged ? "true" : "false");
    }
    const auto& avg = rows[at++];
    EXPECT_EQ(avg[0], row.controller);
    EXPECT_EQ(avg[1], "Average");
    EXPECT_EQ(avg[2], "");
    EXPECT_EQ(avg[3], "");
    ASSERT_TRUE(row.average.has_value());
    EXPECT_EQ(std::strtod(avg[4].c_str(), nullptr), *row.average);
    EXPECT_EQ(avg[5], "");
  }
  // The quoted name survives, and the expert is marked.
  EXPECT_NE(out.str().find("\"odd, \"\"quoted\"\" name\",DSB Seen,0,0,,,,false,0,0\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("expert,DPP Perturbed,3,4,0.75,"), std::string::npos) << out.str();
}

TEST(CsvWriter, RowWithoutEpisodesHasAnEmptyAverage) {
  Table1Inputs in;
  in.controller_order = {"ghost"};
  std::ostringstream out;
  CsvWriter().Write(BuildTable1({}, in), out);
  EXPECT_NE(out.str().find("ghost,Average,,,,,,false,,\n"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace tts::metrics
