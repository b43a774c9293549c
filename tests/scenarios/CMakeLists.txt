tts_test(scenario_spec_test SRCS scenario_spec_test.cc DEPS tts_scenarios)
tts_test(task_test SRCS task_test.cc DEPS tts_scenarios tts_sim_backend)
tts_test(relations_test SRCS relations_test.cc DEPS tts_scenarios tts_sim_backend tts_demo)
tts_test(perturbation_test SRCS perturbation_test.cc DEPS tts_scenarios tts_sim_backend)
