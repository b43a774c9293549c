#pragma once
// Where the project's data files (URDFs, configs, scenes) are: $TTS_DATA_DIR if set, else the
// source tree the binary was built from.

#include <string>

namespace tts::config {

std::string DataRoot();
// `path` as given if absolute, else relative to DataRoot().
std::string ResolveDataPath(const std::string& path);

}  // namespace tts::config
