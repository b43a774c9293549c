tts_library(tts_kinematics
  SRCS kinematic_chain.cc inverse_kinematics.cc
  DEPS Eigen3::Eigen tts_robot_description)
