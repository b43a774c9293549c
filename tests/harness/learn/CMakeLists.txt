tts_test(temporal_graph_test SRCS temporal_graph_test.cc DEPS tts_learn)
tts_test(monitor_evaluation_test SRCS monitor_evaluation_test.cc DEPS tts_learn)
tts_test(track_evaluation_test SRCS track_evaluation_test.cc DEPS tts_learn)
tts_test(waypoint_labels_test SRCS waypoint_labels_test.cc DEPS tts_learn)
