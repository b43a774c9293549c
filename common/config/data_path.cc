#include "common/config/data_path.h"

#include <cstdlib>
#include <filesystem>

namespace tts::config {

std::string DataRoot() {
  const char* dir = std::getenv("TTS_DATA_DIR");
  return dir && *dir ? dir : TTS_SOURCE_DATA_DIR;
}

std::string ResolveDataPath(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  return DataRoot() + "/" + path;
}

std::string ResolveInputPath(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return std::filesystem::absolute(path, ec).lexically_normal().string();
  return ResolveDataPath(path);
}

}  // namespace tts::config
