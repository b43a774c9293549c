tts_library(tts_sensors
  SRCS camera_noise.cc sim_cameras.cc mask_extents.cc png_io.cc image_views.cc
  DEPS tts_world tts_render tts_camera_rig
  PRIVATE_DEPS tts::png)

# Real cameras (OpenCV VideoCapture: V4L2, GStreamer, video files) for the hardware path.
tts_library(tts_video_cameras
  SRCS video_cameras.cc
  DEPS tts_camera_rig tts_config
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_videoio)
