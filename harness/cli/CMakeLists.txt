tts_library(tts_cli_commands
  SRCS cli_support.cc robot_command.cc render_command.cc demo_command.cc eval_command.cc collect_command.cc dataset_command.cc sweep_command.cc
  DEPS tts_rig tts_demo tts_kinematics tts_eval tts_collect tts_inspect CLI11::CLI11)

tts_binary(tts SRCS main.cc DEPS tts_cli_commands)
