# Training data and evaluation of the learned models from recorded datasets.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
tts_library(tts_learn
  SRCS ltp_examples.cc ltp_evaluation.cc pan_mirror.cc temporal_graph.cc verifier_examples.cc monitor_evaluation.cc
       track_examples.cc track_evaluation.cc track_video.cc policy_examples.cc waypoint_labels.cc
  DEPS tts_dataset tts_ltp tts_verifier tts_track tts_policy tts_task_planner tts_scenarios tts_metrics tts_inspect nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
