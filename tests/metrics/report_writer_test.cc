#include "metrics/report_writer.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "metrics/csv_writer.h"
#include "metrics/json_writer.h"
#include "metrics/markdown_writer.h"

namespace tts::metrics {
namespace {

TEST(MakeTableWriter, OneWriterPerFormat) {
  EXPECT_NE(dynamic_cast<MarkdownWriter*>(MakeTableWriter("markdown").get()), nullptr);
  EXPECT_NE(dynamic_cast<MarkdownWriter*>(MakeTableWriter("md").get()), nullptr);
  EXPECT_NE(dynamic_cast<CsvWriter*>(MakeTableWriter("csv").get()), nullptr);
  EXPECT_NE(dynamic_cast<JsonWriter*>(MakeTableWriter("json").get()), nullptr);
  EXPECT_THROW(MakeTableWriter("html"), std::invalid_argument);
}

}  // namespace
}  // namespace tts::metrics
