tts_test(perception_stand_in_test SRCS perception/perception_stand_in_test.cc DEPS tts_perception)
tts_test(change_flag_test SRCS relation/change_flag_test.cc DEPS tts_relation_base)
tts_test(relation_monitor_test SRCS relation/relation_monitor_test.cc DEPS tts_relation_base)
tts_test(ltp_input_test SRCS relation/ltp_input_test.cc DEPS tts_relation_base)
tts_test(checkpoint_meta_test SRCS learning/checkpoint_meta_test.cc DEPS tts_learning_base)
tts_test(ltp_model_test SRCS relation/ltp_model_test.cc DEPS tts_ltp)
# Forks a training run and kills it with SIGKILL: its own binary, so no LibTorch thread pool
# exists in the process before the fork.
tts_test(train_resume_test SRCS learning/train_resume_test.cc DEPS tts_ltp)
tts_test(track_model_test SRCS track/track_model_test.cc DEPS tts_track)
