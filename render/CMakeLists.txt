# sfgm_render: the camera and the batched 2D OpenGL renderer that implements the core's
# DebugDraw callbacks. Knows GL, not ImGui or GLFW.
add_library(sfgm_render STATIC camera.cpp batch_renderer.cpp gl_shader.cpp framebuffer_capture.cpp grid.cpp
                               offscreen_target.cpp batch_cache.cpp batch_circles.cpp)
target_include_directories(sfgm_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sfgm_render PUBLIC sfgm_core OpenGL::GL)
target_compile_definitions(sfgm_render PUBLIC GL_GLEXT_PROTOTYPES)
sfgm_precompile(sfgm_render ${SFGM_PCH_STD} <Eigen/Core>)
