#include "harness/cli/output_path.h"

#include <filesystem>

#include "harness/cli/cli_support.h"

namespace tts::cli {
namespace {

namespace fs = std::filesystem;

// Whether two paths name the same file: the same inode when both exist, else the same
// normalised absolute path.
bool SamePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

void CheckCommon(const std::string& path, const std::string& flag, const std::vector<NamedInput>& inputs) {
  if (path.empty()) throw UsageError(flag + ": expected a path to write to, got an empty one");
  for (const NamedInput& in : inputs) {
    if (!in.path.empty() && SamePath(path, in.path))
      throw UsageError(flag + " '" + path + "' is also the input of " + in.flag + "; refusing to write over it");
  }
}

}  // namespace

void RequireOutputFile(const std::string& path, const std::string& flag, const std::vector<NamedInput>& inputs) {
  CheckCommon(path, flag, inputs);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError(flag + " '" + path + "': expected a file, it is a directory");
}

void RequireOutputDirectory(const std::string& path, const std::string& flag, const std::vector<NamedInput>& inputs) {
  CheckCommon(path, flag, inputs);
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw UsageError(flag + " '" + path + "': expected a directory, it is an existing file");
}

}  // namespace tts::cli
