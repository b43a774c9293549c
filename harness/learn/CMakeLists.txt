# Training data and evaluation of the learned models from recorded datasets.
tts_library(tts_learn
  SRCS ltp_examples.cc ltp_evaluation.cc
  DEPS tts_dataset tts_ltp tts_metrics)
