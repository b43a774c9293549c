tts_test(grasp_test SRCS grasp_test.cc DEPS tts_demo)
tts_test(scene_config_test SRCS scene_config_test.cc DEPS tts_world)
tts_test(world_test SRCS world_test.cc DEPS tts_world tts_sim_backend)
tts_test(collision_checker_test SRCS collision_checker_test.cc DEPS tts_world tts_sim_backend)
