# Tools that look at a recorded dataset (docs/dataset.md): summary, video with the tracks drawn
# on, and the triplet-transition graph of the demos. OpenCV stays inside demo_video.cc.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
tts_library(tts_inspect
  SRCS dataset_input.cc dataset_tracks.cc dataset_info.cc transition_graph.cc graph_dot.cc demo_video.cc
  DEPS tts_dataset tts_vision tts_temporal_graph
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
