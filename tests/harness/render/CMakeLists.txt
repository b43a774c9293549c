tts_test(render_mesh_test SRCS mesh_test.cc DEPS tts_render)
tts_test(render_osmesa_context_test SRCS osmesa_context_test.cc DEPS tts_render tts::osmesa)
tts_test(render_renderer_test SRCS renderer_test.cc DEPS tts_render)
