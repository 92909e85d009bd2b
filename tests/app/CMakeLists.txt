# SPDX-License-Identifier: GPL-3.0-or-later

# The editor window, compiled from the editor's own sources (all but its main.cpp).
if(TARGET callipack)
  get_target_property(callipack_window_sources callipack CALLIPACK_WINDOW_SOURCES)
  get_target_property(callipack_window_include callipack CALLIPACK_WINDOW_INCLUDE_DIR)
  callipack_add_test(tst_main_window
    SOURCES tst_main_window.cpp ${callipack_window_sources}
    LIBRARIES Qt6::Widgets
    LABELS app gui)
  target_include_directories(tst_main_window PRIVATE ${callipack_window_include})
endif()

# callipack-cli driven as a real process.
callipack_add_test(tst_cli SOURCES tst_cli.cpp LABELS app cli)
add_dependencies(tst_cli callipack-cli style-solid)
target_compile_definitions(tst_cli PRIVATE
  CALLIPACK_CLI="$<TARGET_FILE:callipack-cli>"
  CALLIPACK_SAMPLE="${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack")

# `cmake --install` reproduces the build tree's layout and the installed tree runs on its own.
add_test(NAME install_layout
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DPREFIX=${PROJECT_BINARY_DIR}/tests/install-prefix
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_layout PROPERTIES LABELS "app;install" TIMEOUT 120)
