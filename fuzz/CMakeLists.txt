# libFuzzer targets (docs/fuzzing.md): -DTTS_FUZZ=ON with clang; scripts/fuzz.sh builds and runs them.
tts_fuzzer(scenario_fuzzer SRCS scenario_fuzzer.cc DEPS tts_scenarios tts_config)
tts_fuzzer(urdf_fuzzer SRCS urdf_fuzzer.cc DEPS tts_robot_description tts_kinematics)
tts_fuzzer(dataset_fuzzer SRCS dataset_fuzzer.cc DEPS tts_dataset)
tts_fuzzer(checkpoint_meta_fuzzer SRCS checkpoint_meta_fuzzer.cc DEPS tts_learning_base)
tts_fuzzer(chat_reply_fuzzer SRCS chat_reply_fuzzer.cc DEPS tts_endpoint tts_config)
add_custom_target(fuzzers DEPENDS scenario_fuzzer urdf_fuzzer dataset_fuzzer checkpoint_meta_fuzzer chat_reply_fuzzer)

# Writes the dataset seed of fuzz/corpus/dataset/ with the project's own writer (not built by
# scripts/fuzz.sh; run by hand when the format changes).
tts_binary(make_dataset_seed SRCS make_dataset_seed.cc DEPS tts_dataset)
