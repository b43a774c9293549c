tts_library(tts_collect
  SRCS relation_segments.cc episode_recorder.cc segment_tracks.cc noisy_demonstrator.cc collection.cc
  DEPS tts_dataset tts_vision tts_episode tts_eval tts_process tts_controllers nlohmann_json::nlohmann_json)
