tts_library(tts_eval
  SRCS sweep.cc output_lock.cc sweep_spec.cc sweep_runner.cc sweep_compare.cc slurm_submit.cc
  DEPS tts_episode tts_process tts_controllers)
