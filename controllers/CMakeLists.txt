# Controllers see camera frames, proprioception and the instruction, never the simulator: no
# library here links Bullet or the world. The privileged expert sees the simulator only
# through controllers/ground_truth.h.

# The plug-in interface alone (controller.h, ground_truth.h and the observation types of
# robots/): what the episode runner needs, without any controller's dependencies.
tts_interface_library(tts_controller_api
  DEPS Eigen3::Eigen tts_relations tts_robot_description)

find_package(ompl REQUIRED)
# OMPL_LIBRARIES also names Boost's development libraries, which libompl.so links itself and
# which are not installed here: link libompl alone.
set(TTS_OMPL_LIBRARIES "")
foreach(lib IN LISTS OMPL_LIBRARIES)
  if(lib MATCHES "libompl")
    list(APPEND TTS_OMPL_LIBRARIES ${lib})
  endif()
endforeach()

tts_library(tts_controller_expert
  SRCS expert/arm_model.cc expert/ompl_planner.cc expert/trajectory.cc expert/primitive_executor.cc
       expert/scene_geometry.cc expert/task_logic.cc expert/scale_logic.cc expert/human_style.cc
       expert/expert_options.cc expert/expert_controller.cc
  DEPS tts_controller_api tts_kinematics tts_config ${TTS_OMPL_LIBRARIES})
target_include_directories(tts_controller_expert SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})

# The registry: every controller by name (what sweeps and the CLI create controllers from).
add_subdirectory(tts)
tts_library(tts_controllers
  SRCS registry.cc idle/idle_controller.cc scripted/tcp_square_controller.cc
  DEPS tts_controller_api tts_controller_expert tts_planner_oracle tts_controller_tts)
