tts_test(safety_limits_test SRCS safety_limits_test.cc DEPS tts_safety)
tts_test(joint_limiter_test SRCS joint_limiter_test.cc DEPS tts_safety)
tts_test(safe_backend_test SRCS safe_backend_test.cc DEPS tts_safety tts_sim_backend tts_world)
