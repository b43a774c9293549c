tts_test(event_queue_test SRCS event_queue_test.cc DEPS Eigen3::Eigen)
tts_test(action_applier_test SRCS action_applier_test.cc DEPS tts_episode)
tts_test(episode_runner_test SRCS episode_runner_test.cc DEPS tts_episode tts_controllers)
tts_test(sim_ground_truth_test SRCS sim_ground_truth_test.cc DEPS tts_episode)
