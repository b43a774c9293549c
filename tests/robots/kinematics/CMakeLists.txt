tts_test(kinematic_chain_test SRCS kinematic_chain_test.cc DEPS tts_kinematics)
tts_test(inverse_kinematics_test SRCS inverse_kinematics_test.cc DEPS tts_kinematics)
# It interposes malloc to count calls, which AddressSanitizer does too (its allocator cannot
# free what glibc's gave): left out of the sanitizer build (scripts/sanitize.sh).
if(NOT TTS_SANITIZE)
  tts_test(kinematic_chain_malloc_test SRCS kinematic_chain_malloc_test.cc DEPS tts_kinematics)
endif()
