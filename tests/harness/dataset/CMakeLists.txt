# Links HDF5 itself only to plant a demo_K.partial group, as a killed writer would leave one.
tts_test(dataset_round_trip_test SRCS dataset_round_trip_test.cc DEPS tts_dataset ${HDF5_C_LIBRARIES})
target_include_directories(dataset_round_trip_test PRIVATE ${HDF5_C_INCLUDE_DIRS})
