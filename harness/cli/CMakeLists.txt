tts_library(tts_cli_commands
  SRCS cli_support.cc cli_validators.cc output_path.cc robot_command.cc render_command.cc demo_command.cc eval_command.cc collect_command.cc dataset_command.cc train_command.cc tracks_command.cc sweep_command.cc
  DEPS tts_rig tts_demo tts_kinematics tts_eval tts_collect tts_inspect tts_learn tts_episode CLI11::CLI11)

if(TARGET tts_franka_backend)
  # The hardware path (issue 14): tts franka-emulator, tts robot move.
  tts_library(tts_cli_franka_commands
    SRCS franka_command.cc
    DEPS tts_cli_commands tts_rig tts_fci_emulator tts_franka_backend tts_safety tts_video_cameras tts_episode CLI11::CLI11)
  target_include_directories(tts_cli_franka_commands PRIVATE ${TTS_FRANKA_COMMON_INCLUDE_DIR})
  tts_binary(tts SRCS main.cc DEPS tts_cli_commands tts_cli_franka_commands)
  target_compile_definitions(tts PRIVATE TTS_HAVE_FRANKA)
else()
  tts_binary(tts SRCS main.cc DEPS tts_cli_commands)
endif()
