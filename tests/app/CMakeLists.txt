# SPDX-License-Identifier: GPL-3.0-or-later

# The editor window, compiled from the editor's own sources (all but its main.cpp).
if(TARGET callipack)
  get_target_property(callipack_window_sources callipack CALLIPACK_WINDOW_SOURCES)
  get_target_property(callipack_window_include callipack CALLIPACK_WINDOW_INCLUDE_DIR)
  # 32 s in the Release build; about 120 s under the sanitizers (the asan preset), hence 300.
  callipack_add_test(tst_main_window
    SOURCES tst_main_window.cpp ${callipack_window_sources}
    LIBRARIES Qt6::Widgets
    LABELS app gui
    TIMEOUT 300)
  target_include_directories(tst_main_window PRIVATE ${callipack_window_include})
  add_dependencies(tst_main_window fixture-hostile-style style-engraving style-rough style-streamlines)
  # The Edit Nodes tool's path edits, on their own.
  callipack_add_test(tst_path_nodes
    SOURCES tst_path_nodes.cpp ${callipack_window_include}/tools/path_nodes.cpp
    LABELS app)
  target_include_directories(tst_path_nodes PRIVATE ${callipack_window_include})
  # The workflow's stage runs load the real plugins through the default discovery.
  callipack_add_test(tst_stage_runs
    SOURCES tst_stage_runs.cpp ${callipack_window_sources}
    LIBRARIES Qt6::Widgets
    LABELS app gui
    TIMEOUT 600)
  target_include_directories(tst_stage_runs PRIVATE ${callipack_window_include})
  add_dependencies(tst_stage_runs subdivide-levelset warp-meanvalue match-shapecontext style-solid)
  # The editor as a real process killed with SIGKILL, then recovered (~5 s).
  callipack_add_test(tst_crash_recovery SOURCES tst_crash_recovery.cpp LABELS app gui TIMEOUT 120)
  add_dependencies(tst_crash_recovery callipack subdivide-levelset style-solid fixture-hostile-style fixture-crash-on-load)
  target_compile_definitions(tst_crash_recovery PRIVATE
    CALLIPACK_EDITOR="$<TARGET_FILE:callipack>"
    CALLIPACK_FIXTURE_STYLES="${PROJECT_BINARY_DIR}/tests/fixture-plugins/c"
    CALLIPACK_FIXTURE_CRASHING="${PROJECT_BINARY_DIR}/tests/fixture-plugins/d"
    CALLIPACK_SAMPLE="${PROJECT_SOURCE_DIR}/resources/sample/sample.callipack")
endif()

# callipack-cli driven as a real process.
# 18 s in Release; about 2.5 minutes under the asan preset.
callipack_add_test(tst_cli SOURCES tst_cli.cpp LABELS app cli TIMEOUT 400)
add_dependencies(tst_cli callipack-cli style-solid fixture-crash-on-load fixture-hang-on-load fixture-exit-on-load)
target_compile_definitions(tst_cli PRIVATE
  CALLIPACK_CLI="$<TARGET_FILE:callipack-cli>"
  CALLIPACK_FIXTURE_PLUGIN_DIR="${CALLIPACK_FIXTURE_PLUGIN_DIR}"
  CALLIPACK_SAMPLE="${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack")

# The gallery (examples/figures/): rebuilt with the real CLI and checked against its pictures.
callipack_add_test(tst_gallery SOURCES tst_gallery.cpp LABELS app gallery TIMEOUT 120)
add_dependencies(tst_gallery callipack-cli subdivide-levelset warp-meanvalue match-shapecontext style-solid style-rough)
target_compile_definitions(tst_gallery PRIVATE
  CALLIPACK_CLI="$<TARGET_FILE:callipack-cli>"
  CALLIPACK_FIGURES="${PROJECT_SOURCE_DIR}/examples/figures")

# `cmake --install` reproduces the build tree's layout and the installed tree runs on its own.
add_test(NAME install_layout
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DPREFIX=${PROJECT_BINARY_DIR}/tests/install-prefix
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_layout PROPERTIES LABELS "app;install" TIMEOUT 120)

# The plugin SDK: install, build examples/style-plugin out of tree against the prefix, load it
# into the installed CLI through CALLIPACK_PLUGIN_PATH and pack a word with it.
add_test(NAME sdk_example_plugin
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/sdk-example
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sdk.cmake)
set_tests_properties(sdk_example_plugin PROPERTIES LABELS "app;install;sdk" TIMEOUT 300)

# The German translation (translations/README.md): the built callipack_de.qm through core's
# loader, the .ts complete and consistent, the editor window in German; the loader again under a
# German and a C system locale; and lupdate finding no string the .ts lacks.
if(TARGET callipack AND TARGET callipack-translations)
  get_target_property(tr_window_sources callipack CALLIPACK_WINDOW_SOURCES)
  get_target_property(tr_window_include callipack CALLIPACK_WINDOW_INCLUDE_DIR)
  callipack_add_test(tst_translation
    SOURCES tst_translation.cpp ${tr_window_sources}
    LIBRARIES Qt6::Widgets
    LABELS app gui i18n)
  target_include_directories(tst_translation PRIVATE ${tr_window_include})
  add_dependencies(tst_translation callipack-translations)
  foreach(tr_case IN ITEMS "de;LANG=de_DE.UTF-8;LANGUAGE=de" "en;LANG=C;LANGUAGE=")
    list(POP_FRONT tr_case tr_expect)
    string(REPLACE "en" "c" tr_suffix "${tr_expect}")
    add_test(NAME tst_translation_system_${tr_suffix} COMMAND tst_translation systemLocale)
    set_tests_properties(tst_translation_system_${tr_suffix} PROPERTIES LABELS "app;i18n" TIMEOUT 60
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CALLIPACK_PLUGIN_PATH=;LC_ALL=;LC_MESSAGES=;${tr_case};CALLIPACK_TEST_EXPECT_LANGUAGE=${tr_expect}")
  endforeach()
  add_test(NAME translation_catalogue_current
    COMMAND ${CMAKE_COMMAND} -DCONFIG=${PROJECT_BINARY_DIR}/translations/catalogue_check.cmake
            -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/translation-check
            -P ${PROJECT_SOURCE_DIR}/translations/check_catalogue.cmake)
  set_tests_properties(translation_catalogue_current PROPERTIES LABELS "app;i18n" TIMEOUT 120)
  add_test(NAME plugin_metadata_strings_current
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/plugin-strings-check
            -P ${PROJECT_SOURCE_DIR}/translations/check_plugin_strings.cmake)
  set_tests_properties(plugin_metadata_strings_current PROPERTIES LABELS "app;i18n" TIMEOUT 60)
endif()
