tts_test(temporal_graph_test SRCS temporal_graph_test.cc DEPS tts_learn)
