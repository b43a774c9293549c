# Training data and evaluation of the learned models from recorded datasets.
tts_library(tts_learn
  SRCS ltp_examples.cc ltp_evaluation.cc temporal_graph.cc verifier_examples.cc monitor_evaluation.cc
  DEPS tts_dataset tts_ltp tts_verifier tts_metrics tts_inspect nlohmann_json::nlohmann_json)
