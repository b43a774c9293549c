tts_library(tts_episode
  SRCS action_applier.cc wall_clock_runner.cc trace_writer.cc provenance.cc resolved_config.cc episode_runner.cc grasp_probe.cc sim_ground_truth.cc
       video_recorder.cc segmentation_labels.cc
  DEPS tts_rig tts_scenarios tts_metrics tts_controller_api tts_safety nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_videoio)
target_compile_definitions(tts_episode PRIVATE TTS_VERSION="${PROJECT_VERSION}")
