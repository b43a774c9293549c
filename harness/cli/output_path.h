#pragma once
// One rule for every path a command writes (docs/cli.md): it must be given (an empty --out
// would write under the filesystem root), it must not be one of the command's inputs however
// it is spelled (`--trace X.yaml` over the scenario X.yaml, `dataset graph D.h5 --out D.h5`),
// and an existing path must be of the kind written — a file output is not an existing
// directory, a directory output not an existing file. Violations are UsageErrors (exit 2)
// naming the flag, and nothing has been written.

#include <string>
#include <vector>

namespace tts::cli {

struct NamedInput {
  std::string path;
  std::string flag;  // how the user gave it, e.g. "--scenario"
};

void RequireOutputFile(const std::string& path, const std::string& flag, const std::vector<NamedInput>& inputs = {});
void RequireOutputDirectory(const std::string& path, const std::string& flag,
                            const std::vector<NamedInput>& inputs = {});

}  // namespace tts::cli
