#pragma once
// Table I as GitHub-flavoured Markdown: the table, a legend, the number of result files read,
// the notes (stand-ins used), any warnings, and per controller its failures by reason.
//
// A cell reads "78.6% (11/14) [52.4–92.4]": success rate, successes/episodes, 95% Wilson
// interval in percent; an empty cell is "—". Average is the unweighted mean of the non-empty
// cells, followed by "(k/7 columns)" when some are empty.

#include <ostream>
#include <string>

#include "metrics/report_writer.h"

namespace tts::metrics {

class MarkdownWriter final : public TableWriter {
 public:
  void Write(const Table1& table, std::ostream& out) override;
};

// The text of one cell as above (exposed for tests and for other tables).
std::string MarkdownCell(const Table1Cell& cell);

}  // namespace tts::metrics
