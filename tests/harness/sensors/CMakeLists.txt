tts_test(sim_cameras_test SRCS sim_cameras_test.cc DEPS tts_rig)
tts_test(video_cameras_test SRCS video_cameras_test.cc DEPS tts_video_cameras opencv_core opencv_videoio)
