# SPDX-License-Identifier: GPL-3.0-or-later
# callipack: the Qt Widgets editor — the main window here, and its rooms: canvas/, tools/,
# docks/, dialogs/, jobs/ (docs/architecture.md).

# Everything but main.cpp: tests/app compiles the window from these same sources (one target
# per folder, so no library target here). Read them with
#   get_target_property(<var> callipack CALLIPACK_WINDOW_SOURCES)
set(window_sources
  # the main window and what it shows above the canvas
  document_lifecycle.h
  document_lifecycle.cpp
  main_window.h
  main_window.cpp
  main_window_dialogs.cpp
  main_window_files.cpp
  main_window_actions.cpp
  main_window_common.h
  main_window_frame.cpp
  main_window_stages.cpp
  dialogs/message_bar.h
  dialogs/message_bar.cpp
  plugin_text.h
  # canvas/: the scene, the view, its items and overlays
  canvas/canvas_scene.h
  canvas/canvas_scene.cpp
  canvas/canvas_scene_badges.cpp
  canvas/canvas_scene_layers.cpp
  canvas/canvas_view.h
  canvas/canvas_view.cpp
  canvas/container_overlay.h
  canvas/container_overlay.cpp
  canvas/letter_item.h
  canvas/letter_item.cpp
  # tools/: the canvas tools and node editing
  tools/canvas_tool.h
  tools/curve_tool.h
  tools/curve_tool.cpp
  tools/move_letter_tool.h
  tools/move_letter_tool.cpp
  tools/node_edit_tool.h
  tools/node_edit_tool.cpp
  tools/path_nodes.h
  tools/path_nodes.cpp
  # docks/: the dock widgets and the forms inside them
  docks/correspondence_plot.h
  docks/correspondence_plot.cpp
  docks/layers_widget.h
  docks/layers_widget.cpp
  docks/letters_widget.h
  docks/letters_widget.cpp
  docks/letters_widget_candidates.cpp
  docks/letters_widget_text.h
  docks/parameter_form.h
  docks/parameter_form.cpp
  docks/stage_settings_widget.h
  docks/stage_settings_widget.cpp
  docks/style_widget.h
  docks/style_widget.cpp
  docks/transform_widget.h
  docks/transform_widget.cpp
  # dialogs/: dialogs and the user guide window
  dialogs/export_dialog.h
  dialogs/export_dialog.cpp
  dialogs/guide_browser.h
  dialogs/guide_browser.cpp
  dialogs/plugins_dialog.h
  dialogs/plugins_dialog.cpp
  dialogs/preferences_dialog.h
  dialogs/preferences_dialog.cpp
  # jobs/: the stage runner and the background jobs
  jobs/container_job.h
  jobs/container_job.cpp
  jobs/legibility_watcher.h
  jobs/legibility_watcher.cpp
  jobs/stage_jobs.h
  jobs/stage_jobs.cpp
  jobs/stage_runner.h
  jobs/stage_runner.cpp
)
list(TRANSFORM window_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")

add_executable(callipack main.cpp ${window_sources})
# Sources include each other by room ("canvas/canvas_scene.h"), from this folder.
target_include_directories(callipack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(callipack PRIVATE Callipack::Core Qt6::Widgets)
target_compile_definitions(callipack PRIVATE CALLIPACK_VERSION="${PROJECT_VERSION}")
callipack_set_warnings(callipack)
set_target_properties(callipack PROPERTIES
  CALLIPACK_WINDOW_SOURCES "${window_sources}"
  CALLIPACK_WINDOW_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

install(TARGETS callipack RUNTIME DESTINATION bin)

# Help › User Guide (issue 18) shows docs/user-guide.md and its pictures, installed beside the
# other documentation; the build tree gets a copy at the same place relative to bin/.
file(GLOB guide_images "${PROJECT_SOURCE_DIR}/docs/images/guide-*.png")
set(guide_dir "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DOCDIR}")
add_custom_command(OUTPUT "${guide_dir}/user-guide.md"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${guide_dir}/images"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${PROJECT_SOURCE_DIR}/docs/user-guide.md" "${guide_dir}/user-guide.md"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${guide_images} "${guide_dir}/images/"
  DEPENDS "${PROJECT_SOURCE_DIR}/docs/user-guide.md" ${guide_images}
  COMMENT "Copying the user guide into the build tree")
add_custom_target(user_guide ALL DEPENDS "${guide_dir}/user-guide.md")
add_dependencies(callipack user_guide)
install(FILES "${PROJECT_SOURCE_DIR}/docs/user-guide.md" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(FILES ${guide_images} DESTINATION "${CMAKE_INSTALL_DOCDIR}/images")
