# Point tracks of dataset segments: seeds in the instance masks, ground truth from the
# simulator's poses and depth, OpenCV Lucas-Kanade from the frames, and the error between them.
# OpenCV stays inside lk_tracker.cc; the video module is not among the top-level components.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video)
tts_library(tts_tracking
  SRCS point_seeds.cc ground_truth_tracks.cc lk_tracker.cc track_error.cc
  DEPS tts_camera_model Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_video)
