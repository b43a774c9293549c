tts_library(tts_config
  SRCS yaml_config.cc data_path.cc
  DEPS Eigen3::Eigen yaml-cpp)
