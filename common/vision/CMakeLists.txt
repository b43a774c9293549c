# Vision that touches no simulator, for the harness and for controllers alike: pinhole camera
# maths, point seeds in instance masks, ground-truth tracks from poses and depth, OpenCV
# Lucas-Kanade tracking and the error between tracks. OpenCV stays inside lk_tracker.cc.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video)
tts_library(tts_vision
  SRCS camera_model.cc point_seeds.cc ground_truth_tracks.cc lk_tracker.cc track_error.cc
  DEPS Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_video)
