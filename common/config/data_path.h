#pragma once
// Where the project's data files (URDFs, configs, scenes) are: $TTS_DATA_DIR if set, else the
// source tree the binary was built from.

#include <string>

namespace tts::config {

std::string DataRoot();
// A path inside a project file (a scenario's `scene:`, a scene's `urdf:`, a sweep's
// `config:`): as given if absolute, else relative to DataRoot().
std::string ResolveDataPath(const std::string& path);

// A path a user gave on the command line: as given if absolute; else relative to the current
// directory if it exists there (returned absolute, so it is the file that is both checked and
// read); else relative to DataRoot() — so the shipped files' paths work from any directory.
std::string ResolveInputPath(const std::string& path);

}  // namespace tts::config
