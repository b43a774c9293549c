tts_library(tts_config
  SRCS yaml_config.cc data_path.cc text_file.cc
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
# The data root compiled in (the source tree); only data_path.cc sees it, so that the other
# objects do not depend on where the tree is checked out.
set_source_files_properties(data_path.cc PROPERTIES COMPILE_DEFINITIONS TTS_SOURCE_DATA_DIR="${TTS_SOURCE_DATA_DIR}")
