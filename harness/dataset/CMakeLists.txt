tts_library(tts_dataset
  SRCS dataset_types.cc h5_util.cc h5_filters.cc h5_heap.cc dataset_writer.cc dataset_reader.cc
  DEPS Eigen3::Eigen
  PRIVATE_DEPS ${HDF5_C_LIBRARIES})
target_include_directories(tts_dataset PRIVATE ${HDF5_C_INCLUDE_DIRS})
