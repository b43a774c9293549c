#include "common/config/data_path.h"

#include <cstdlib>

namespace tts::config {

std::string DataRoot() {
  const char* dir = std::getenv("TTS_DATA_DIR");
  return dir && *dir ? dir : TTS_SOURCE_DATA_DIR;
}

std::string ResolveDataPath(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  return DataRoot() + "/" + path;
}

}  // namespace tts::config
