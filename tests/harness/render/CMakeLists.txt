tts_test(render_camera_model_test SRCS camera_model_test.cc DEPS tts_camera_model)
tts_test(render_mesh_test SRCS mesh_test.cc DEPS tts_render)
tts_test(render_osmesa_context_test SRCS osmesa_context_test.cc DEPS tts_render tts::osmesa)
tts_test(render_renderer_test SRCS renderer_test.cc DEPS tts_render)
