# Viewer tests: GL-free unit tests (camera maths, linked cameras, picking, worker, options, shortcuts,
# panel state and layout, text fitting, output names, file browser, help) and the
# headless screenshots under xvfb-run with Mesa's llvmpipe, checked by png_check.
if(NOT TARGET hcut-view)
  return()
endif()
hcut_add_test(test_viewer
  SOURCES test_camera.cpp test_picking.cpp test_worker.cpp test_view_options.cpp test_shortcuts.cpp
          test_panel_state.cpp test_panel_text.cpp test_view_layout.cpp
  LIBS hcut_viewer_core
  LABELS viewer
  SLOW Picking.NearestOfSeveralLayersAndAgreesWithBruteForce)

# The suggest-v_s and geometry-image jobs (engine calls, no GL).
hcut_add_test(test_viewer_jobs SOURCES test_jobs.cpp LIBS hcut_viewer_jobs LABELS viewer)

add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE hcut_viewer_core)

find_program(HCUT_XVFB_RUN xvfb-run)
# Every Xvfb here runs with -noreset: by default it resets when its last client disconnects, and a
# process that connects again right after (a second glfwInit) can meet the reset and fail.
if(NOT HCUT_XVFB_RUN)
  message(STATUS "xvfb-run not found: headless viewer tests disabled")
  return()
endif()
# hcut_viewer_headless_test(name model WxH mode args...) ; mode: field|compare|uv|bad|obj|ui|uifit|classes, or
# "field@WxH" to check a PNG of another size (screenshots at 2x-4x).
function(hcut_viewer_headless_test name model size mode)
  set(check_size ${size})
  if(mode MATCHES "^(.*)@(.*)$")
    set(mode ${CMAKE_MATCH_1})
    set(check_size ${CMAKE_MATCH_2})
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DVIEW=$<TARGET_FILE:hcut-view> -DCHECK=$<TARGET_FILE:png_check>
            -DMODEL=${model} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.png -DSIZE=${size} -DMODE=${mode}
            -DCHECK_SIZE=${check_size}
            "-DARGS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_headless.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "viewer;xvfb;slow" TIMEOUT 300
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
endfunction()
# ImGui's window cache with a GL context: cached frames equal uncached ones pixel for pixel.
add_executable(test_imgui_window_cache test_imgui_window_cache.cpp)
target_link_libraries(test_imgui_window_cache PRIVATE hcut_viewer_gl glfw GTest::gtest GTest::gtest_main)
add_test(NAME viewer_imgui_window_cache
         COMMAND ${HCUT_XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:test_imgui_window_cache>)
set_tests_properties(viewer_imgui_window_cache PROPERTIES LABELS "viewer;xvfb" TIMEOUT 120
                     ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
hcut_viewer_headless_test(viewer_headless_field ${HCUT_SHARED_MODELS_DIR}/knot.off 1280x800 field --source 0)
hcut_viewer_headless_test(viewer_headless_compare ${HCUT_SHARED_MODELS_DIR}/eight.off 1600x800 compare
                          --source 0 --method compare --param square)
hcut_viewer_headless_test(viewer_headless_compare_helmet ${HCUT_SHARED_MODELS_DIR}/helmet.off 1200x700 compare
                          --source 5 --method compare)
hcut_viewer_headless_test(viewer_headless_compare_trees ${HCUT_SHARED_MODELS_DIR}/eight.off 1200x700 compare-trees
                          --source 0 --compare tree-cotree,greedy-basis --param square)
hcut_viewer_headless_test(viewer_headless_uv_square ${HCUT_SHARED_MODELS_DIR}/eight.off 800x800 uv
                          --source 0 --method crossing --view uv --param square)
hcut_viewer_headless_test(viewer_headless_bad_input "" 320x240 bad --source 0)
hcut_viewer_headless_test(viewer_headless_export_obj ${HCUT_SHARED_MODELS_DIR}/eight.off 640x400 obj
                          --source 0 --method crossing --colour distance)
hcut_viewer_headless_test(viewer_headless_ui_2x ${HCUT_SHARED_MODELS_DIR}/knot.off 640x400 field@1280x800
                          --source 0 --scale 2 --ui)
# The panel in a small and a large window (layout report), and overlapping class lines.
hcut_viewer_headless_test(viewer_headless_ui_small ${HCUT_SHARED_MODELS_DIR}/knot.off 800x500 ui --source 0)
hcut_viewer_headless_test(viewer_headless_ui_large ${HCUT_SHARED_MODELS_DIR}/eight.off 1600x900 uifit
                          --source 0 --method compare --classes)
hcut_viewer_headless_test(viewer_headless_ui_compare_small ${HCUT_SHARED_MODELS_DIR}/eight.off 800x500 ui
                          --source 0 --method compare)
# The layouts with the sidebar: the model wholly inside each view, none under the sidebar.
hcut_viewer_headless_test(viewer_headless_layout_single ${HCUT_SHARED_MODELS_DIR}/knot.off 1280x800 layout1
                          --source 0 --ui)
hcut_viewer_headless_test(viewer_headless_layout_compare ${HCUT_SHARED_MODELS_DIR}/eight.off 1280x800 layout2
                          --source 0 --method compare --classes --ui)
hcut_viewer_headless_test(viewer_headless_layout_uv_pair ${HCUT_SHARED_MODELS_DIR}/helmet.off 1280x800 layout2
                          --source 0 --method compare --view uv --ui)
hcut_viewer_headless_test(viewer_headless_layout_grid ${HCUT_SHARED_MODELS_DIR}/eight.off 1280x800 layout4
                          --source 0 --method compare --view 3d+uv --ui)
# Suggest v_s: the search runs in the worker and its candidates are marked on the surface (and a
# picture without the search has none of their markers: the check can fail).
hcut_viewer_headless_test(viewer_headless_suggest_source ${HCUT_SHARED_MODELS_DIR}/eight.off 1280x800 candidates
                          --source 0 --method compare --suggest-source 8)
hcut_viewer_headless_test(viewer_headless_no_candidates ${HCUT_SHARED_MODELS_DIR}/eight.off 1280x800 candidates
                          --source 0 --method compare)
set_tests_properties(viewer_headless_no_candidates PROPERTIES WILL_FAIL TRUE)
# The geometry images of both methods in their window (png_check gim: two filled squares; the 3D
# views without it fail the check).
hcut_viewer_headless_test(viewer_headless_geometry_image ${HCUT_SHARED_MODELS_DIR}/eight.off 1000x560 gim
                          --source 0 --method compare --geometry-image 129)
hcut_viewer_headless_test(viewer_headless_no_geometry_image ${HCUT_SHARED_MODELS_DIR}/eight.off 1000x560 gim
                          --source 0 --method compare)
set_tests_properties(viewer_headless_no_geometry_image PROPERTIES WILL_FAIL TRUE)
# The export report: four views in the PNG, and the JSON's numbers equal to hcut cut --json's.
find_program(HCUT_PYTHON3 python3)
if(HCUT_PYTHON3 AND EXISTS ${HCUT_SHARED_MODELS_DIR}/eight.off)
  add_test(NAME viewer_export_report
    COMMAND ${HCUT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_export_report.py $<TARGET_FILE:hcut-view>
            $<TARGET_FILE:hcut> $<TARGET_FILE:png_check> ${HCUT_SHARED_MODELS_DIR}/eight.off 0
            ${CMAKE_CURRENT_BINARY_DIR}/viewer_export_report.png)
  set_tests_properties(viewer_export_report PROPERTIES LABELS "viewer;xvfb;slow" TIMEOUT 300
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The reference cuts on the exact field's trees (--distances exact) equal hcut cut's.
  add_test(NAME viewer_export_report_exact_trees
    COMMAND ${HCUT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_export_report.py $<TARGET_FILE:hcut-view>
            $<TARGET_FILE:hcut> $<TARGET_FILE:png_check> ${HCUT_SHARED_MODELS_DIR}/eight.off 0
            ${CMAKE_CURRENT_BINARY_DIR}/viewer_export_report_exact_trees.png
            --compare tree-cotree,greedy-basis --distances exact)
  set_tests_properties(viewer_export_report_exact_trees PROPERTIES LABELS "viewer;xvfb" TIMEOUT 300
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
endif()
# "fast (approximate)": every caption of the picture says so (and without it none does).
hcut_viewer_headless_test(viewer_headless_approximate ${HCUT_SHARED_MODELS_DIR}/eight.off 1200x600 approx
                          --source 0 --method compare --approximate 1e-4)
hcut_viewer_headless_test(viewer_headless_exact_captions ${HCUT_SHARED_MODELS_DIR}/eight.off 1200x600 approx
                          --source 0 --method compare)
set_tests_properties(viewer_headless_exact_captions PROPERTIES WILL_FAIL TRUE)
# The exact isolines (solved on the windows while the exact field propagates) are drawn as lines
# of their own colour; on the approximate field the shader's stand in, and the check fails.
hcut_viewer_headless_test(viewer_headless_exact_isolines ${HCUT_SHARED_MODELS_DIR}/knot.off 1280x800 isolines
                          --source 0 --colour plain)
hcut_viewer_headless_test(viewer_headless_no_exact_isolines ${HCUT_SHARED_MODELS_DIR}/knot.off 1280x800 isolines
                          --source 0 --colour plain --approximate 1e-4)
set_tests_properties(viewer_headless_no_exact_isolines PROPERTIES WILL_FAIL TRUE)
# The same exact isolines in the UV map (each segment through its face's corners' UVs), in one UV
# view and in both of compare mode; on the approximate field the shader's stand in and the check fails.
hcut_viewer_headless_test(viewer_headless_uv_exact_isolines ${HCUT_SHARED_MODELS_DIR}/eight.off 800x800 isolines
                          --source 0 --method crossing --view uv --param square --colour plain)
hcut_viewer_headless_test(viewer_headless_uv_no_exact_isolines ${HCUT_SHARED_MODELS_DIR}/eight.off 800x800 isolines
                          --source 0 --method crossing --view uv --param square --colour plain --approximate 1e-4)
set_tests_properties(viewer_headless_uv_no_exact_isolines PROPERTIES WILL_FAIL TRUE)
hcut_viewer_headless_test(viewer_headless_uv_pair_exact_isolines ${HCUT_SHARED_MODELS_DIR}/eight.off 1600x800
                          isolines-pair --source 0 --method compare --view uv --param square --colour plain)
hcut_viewer_headless_test(viewer_headless_classes ${HCUT_SHARED_MODELS_DIR}/eight.off 900x700 classes
                          --source 0 --method crossing --classes --colour plain)

# Real key events in the interactive window (needs xdotool): short taps and Ctrl+O.
find_program(HCUT_XDOTOOL xdotool)
if(NOT HCUT_XDOTOOL)
  message(STATUS "xdotool not found: the interactive key test is disabled")
  return()
endif()
add_test(NAME viewer_interactive_keys
  COMMAND ${HCUT_XVFB_RUN} -a -s "-screen 0 1280x800x24 -noreset" ${CMAKE_CURRENT_SOURCE_DIR}/run_interactive_keys.sh
          $<TARGET_FILE:hcut-view> ${HCUT_SHARED_MODELS_DIR}/eight.off ${CMAKE_CURRENT_BINARY_DIR}/interactive_keys)
# Its own settings folder: the user's remembered settings neither change the test nor are changed by it.
set_tests_properties(viewer_interactive_keys PROPERTIES LABELS "viewer;xvfb;slow" TIMEOUT 120
                     ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/interactive_keys_config")
