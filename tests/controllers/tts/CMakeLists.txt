tts_test(perception_stand_in_test SRCS perception/perception_stand_in_test.cc DEPS tts_perception)
tts_test(change_flag_test SRCS relation/change_flag_test.cc DEPS tts_relation_base)
tts_test(relation_monitor_test SRCS relation/relation_monitor_test.cc DEPS tts_relation_base)
tts_test(ltp_input_test SRCS relation/ltp_input_test.cc DEPS tts_relation_base)
tts_test(checkpoint_meta_test SRCS learning/checkpoint_meta_test.cc DEPS tts_learning_base)
tts_test(ltp_model_test SRCS relation/ltp_model_test.cc DEPS tts_ltp)
# Forks a training run and kills it with SIGKILL: its own binary, so no LibTorch thread pool
# exists in the process before the fork.
tts_test(train_resume_test SRCS learning/train_resume_test.cc DEPS tts_ltp)
tts_test(verifier_input_test SRCS relation/verifier_input_test.cc DEPS tts_relation_base)
tts_test(verifier_monitors_test SRCS relation/verifier_monitors_test.cc DEPS tts_relation_base)
tts_test(verifier_model_test SRCS relation/verifier_model_test.cc DEPS tts_verifier tts_ltp)
tts_test(chat_client_test SRCS endpoint/chat_client_test.cc DEPS tts_endpoint tts::httplib)
tts_test(endpoint_verifier_test SRCS relation/endpoint_verifier_test.cc DEPS tts_endpoint_verifier tts::httplib)
