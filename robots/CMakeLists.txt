pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

tts_library(tts_robot_description
  SRCS robot_description.cc urdf_parser.cc urdf_checks.cc
  DEPS Eigen3::Eigen
  PRIVATE_DEPS tts_config tts::urdfdom PkgConfig::TINYXML)

# Camera rigs: what each camera is and where it sits, and their YAML (scenes, scenarios, a real
# robot's calibration).
tts_library(tts_camera_rig
  SRCS cameras/camera_spec.cc cameras/camera_rig_yaml.cc
  DEPS Eigen3::Eigen tts_vision tts_config nlohmann_json::nlohmann_json)

add_subdirectory(kinematics)

tts_library(tts_bullet_robot
  SRCS bullet/collision_shapes.cc bullet/bullet_robot.cc
  DEPS tts_robot_description tts::bullet)

tts_library(tts_sim_backend
  SRCS sim/sim_gripper.cc sim/sim_robot_backend.cc sim/human_hand_backend.cc
  DEPS tts_bullet_robot tts_kinematics)

# The safety layer in front of every backend (sim and franka) and the servo-rate joint limiter.
tts_library(tts_safety
  SRCS safety/safety_limits.cc safety/safe_backend.cc safety/joint_limiter.cc
  DEPS tts_kinematics tts_config)

if(TTS_HAVE_FRANKA AND TTS_FRANKA_COMMON_INCLUDE_DIR)
  find_package(Threads REQUIRED)
  add_subdirectory(franka)
endif()
