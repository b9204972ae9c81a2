# hcut-view: GLFW + Dear ImGui (Debian's libimgui-dev, backends included) + GLM + OpenGL 3.3 core.
# GL entry points come from <GL/glcorearb.h> prototypes linked against libGL (see gl.h).
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
include(${CMAKE_SOURCE_DIR}/third_party/imgui.cmake)

# GL-free part (camera maths, picking BVH, worker, options, shortcuts, panel state and layout, file
# browser logic): unit-tested without a context.
add_library(hcut_viewer_core STATIC camera.cpp camera_pair.cpp bvh.cpp worker.cpp view_options.cpp colormap.cpp
            shortcuts.cpp ui_state.cpp control_availability.cpp job_status.cpp output_path.cpp text_fit.cpp
            help_content.cpp panel_layout.cpp file_browser.cpp view_layout.cpp cut_segments.cpp viewer_settings.cpp)
target_include_directories(hcut_viewer_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
# hcut_pipeline: the options check sizes and names as the engine does (valid_geometry_image_size).
target_link_libraries(hcut_viewer_core PUBLIC glm::glm hcut_mesh hcut_pipeline Threads::Threads)

# The worker's one kind of job (load, field, pipeline) and the scene it builds, still GL-free: the
# cancellation test runs the viewer's Worker with this very job.
add_library(hcut_viewer_jobs STATIC job.cpp scene_data.cpp isoline_set.cpp)
target_link_libraries(hcut_viewer_jobs PUBLIC hcut_viewer_core hcut_pipeline hcut_geodesic)

# Shaders are embedded at build time, so the binary works from anywhere.
file(GLOB hcut_shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(hcut_shader_cpp ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${hcut_shader_cpp}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders -DOUT=${hcut_shader_cpp}
          -P ${CMAKE_SOURCE_DIR}/third_party/embed_shaders.cmake
  DEPENDS ${hcut_shader_files} ${CMAKE_SOURCE_DIR}/third_party/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl")

# The GL programs and ImGui's renderer with its window cache (tested with a GL context under xvfb).
add_library(hcut_viewer_gl STATIC gl_program.cpp imgui_renderer.cpp imgui_window_cache.cpp ${hcut_shader_cpp})
target_include_directories(hcut_viewer_gl PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(hcut_viewer_gl PUBLIC glm::glm hcut::imgui OpenGL::GL)

add_executable(hcut-view
  main.cpp app.cpp app_views.cpp app_input.cpp app_panels.cpp app_overlays.cpp app_headless.cpp
  file_browser_draw.cpp report_json.cpp surface_probe.cpp isoline_gpu.cpp
  gpu_buffers.cpp scene_gpu.cpp renderer.cpp offscreen_target.cpp)
target_link_libraries(hcut-view PRIVATE hcut_version hcut_viewer_gl hcut_viewer_jobs hcut_viewer_core hcut_pipeline
                      hcut_geodesic hcut::imgui glfw OpenGL::GL)
