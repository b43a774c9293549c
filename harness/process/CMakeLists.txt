tts_library(tts_process
  SRCS worker_pool.cc progress.cc)
