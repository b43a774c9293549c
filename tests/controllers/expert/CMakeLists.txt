tts_test(ompl_planner_test SRCS ompl_planner_test.cc DEPS tts_controller_expert)
tts_test(primitive_executor_test SRCS primitive_executor_test.cc DEPS tts_controller_expert)
tts_test(human_style_test SRCS human_style_test.cc DEPS tts_controller_expert)
# End to end in the simulator; needs the episode runner (harness/episode).
if(TARGET tts_episode)
  tts_test(expert_episode_test SRCS expert_episode_test.cc DEPS tts_episode tts_controller_expert tts_config)
endif()
tts_test(expert_options_test SRCS expert_options_test.cc DEPS tts_controllers tts_controller_expert tts_config)
