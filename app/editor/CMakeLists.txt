# SPDX-License-Identifier: GPL-3.0-or-later
# callipack: the Qt Widgets editor (main window, canvas, tools, docks).

# Everything but main.cpp: tests/app compiles the window from these same sources (one target
# per folder, so no library target here). Read them with
#   get_target_property(<var> callipack CALLIPACK_WINDOW_SOURCES)
set(window_sources
  canvas_scene.h
  canvas_scene.cpp
  canvas_tool.h
  canvas_view.h
  canvas_view.cpp
  container_job.h
  container_job.cpp
  container_overlay.h
  container_overlay.cpp
  correspondence_plot.h
  correspondence_plot.cpp
  curve_tool.h
  curve_tool.cpp
  export_dialog.h
  export_dialog.cpp
  layers_widget.h
  layers_widget.cpp
  legibility_watcher.h
  legibility_watcher.cpp
  letter_item.h
  letters_widget.h
  letters_widget.cpp
  letter_item.cpp
  main_window.h
  main_window.cpp
  guide_browser.h
  guide_browser.cpp
  message_bar.h
  message_bar.cpp
  move_letter_tool.h
  move_letter_tool.cpp
  node_edit_tool.h
  node_edit_tool.cpp
  parameter_form.h
  path_nodes.h
  path_nodes.cpp
  parameter_form.cpp
  plugin_text.h
  plugins_dialog.h
  plugins_dialog.cpp
  preferences_dialog.h
  preferences_dialog.cpp
  stage_jobs.h
  stage_jobs.cpp
  stage_runner.h
  stage_runner.cpp
  stage_settings_widget.h
  stage_settings_widget.cpp
  style_widget.h
  style_widget.cpp
  transform_widget.h
  transform_widget.cpp
)
list(TRANSFORM window_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")

add_executable(callipack main.cpp ${window_sources})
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
