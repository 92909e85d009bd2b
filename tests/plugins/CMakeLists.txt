# SPDX-License-Identifier: GPL-3.0-or-later
# Suites for the stage plugins, each loading the real built module through the PluginRegistry
# from <build>/lib/callipack/plugins.
set(CALLIPACK_BUILT_PLUGIN_DIR "${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")

callipack_add_test(tst_style_solid SOURCES tst_style_solid.cpp)
add_dependencies(tst_style_solid style-solid)
target_compile_definitions(tst_style_solid PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_STYLE_SOLID_JSON="${PROJECT_SOURCE_DIR}/plugins/style-solid/style_solid.json")
