# Google Benchmark programs; scripts/bench.sh runs them all and docs/benchmarks.md keeps the figures.
tts_benchmark(kinematics_bench SRCS kinematics_bench.cc DEPS tts_kinematics)
tts_benchmark(physics_bench SRCS physics_bench.cc DEPS tts_rig)
tts_benchmark(render_bench SRCS render_bench.cc DEPS tts_render)
tts_benchmark(ltp_bench SRCS ltp_bench.cc DEPS tts_ltp)
target_compile_definitions(ltp_bench PRIVATE TTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tts_benchmark(track_bench SRCS track_bench.cc DEPS tts_track)
target_compile_definitions(track_bench PRIVATE TTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
