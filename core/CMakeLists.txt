# SPDX-License-Identifier: GPL-3.0-or-later
# callipack-core: the document model, undo commands, stage interfaces, plugin registry,
# project files, glyph outlines and export. Qt6::Gui only — never Widgets.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)

# Where i18n::installTranslators() looks, under the executable's folder's parent (build tree and
# install prefix alike); translations/ puts the .qm files there. Also for the parent scope.
set(CALLIPACK_TRANSLATIONS_SUBDIR "share/callipack/translations")
set(CALLIPACK_TRANSLATIONS_SUBDIR "${CALLIPACK_TRANSLATIONS_SUBDIR}" PARENT_SCOPE)

add_library(callipack-core SHARED)
add_library(Callipack::Core ALIAS callipack-core)

target_sources(callipack-core PRIVATE
  # model
  include/callipack/core_export.h
  include/callipack/model/types.h
  include/callipack/model/project.h
  include/callipack/model/document.h
  src/model/document.cpp
  src/model/types.cpp
  src/model/project.cpp
  src/model/project_text.cpp
  src/model/bidi.cpp
  src/model/project_images.cpp
  # commands
  include/callipack/commands/command_ids.h
  include/callipack/commands/value_command.h
  include/callipack/commands/project_commands.h
  src/commands/project_commands.cpp
  # stages
  include/callipack/stages/progress.h
  include/callipack/stages/parameters.h
  include/callipack/stages/stage_error.h
  include/callipack/stages/segmenter.h
  include/callipack/stages/subdivider.h
  include/callipack/stages/warper.h
  include/callipack/stages/matcher.h
  include/callipack/stages/render_style.h
  include/callipack/stages/judge.h
  src/stages/progress.cpp
  src/stages/parameters.cpp
  src/stages/stage_error.cpp
  src/stages/render_style.cpp
  include/callipack/stages/style_helpers.h
  src/stages/style_helpers.cpp
  include/callipack/stages/glyph_matching.h
  src/stages/glyph_matching.cpp
  src/stages/matching_internal.h
  src/stages/matching_search.cpp
  src/stages/matching_words.cpp
  include/callipack/stages/locked_glyphs.h
  src/stages/locked_glyphs.cpp
  include/callipack/stages/allocator.h
  src/stages/allocator.cpp
  include/callipack/stages/baseline_alignment.h
  src/stages/baseline_alignment.cpp
  include/callipack/stages/subdivision_run.h
  src/stages/subdivision_run.cpp
  include/callipack/stages/legibility.h
  src/stages/legibility.cpp
  # plugins
  include/callipack/plugins/plugin_info.h
  include/callipack/plugins/plugin_probe.h
  include/callipack/plugins/plugin_registry.h
  src/plugins/plugin_info.cpp
  src/plugins/plugin_probe.cpp
  src/plugins/plugin_registry.cpp
  # geometry
  include/callipack/geometry/glyph_provider.h
  include/callipack/geometry/path_utils.h
  include/callipack/geometry/letter_shapes.h
  src/geometry/letter_shapes.cpp
  src/geometry/glyph_provider.cpp
  src/geometry/font_lookup.h
  src/geometry/font_lookup.cpp
  src/geometry/path_utils.cpp
  include/callipack/geometry/trace.h
  src/geometry/trace.cpp
  include/callipack/geometry/curve_fit.h
  src/geometry/curve_fit.cpp
  include/callipack/geometry/topology.h
  src/geometry/topology.cpp
  include/callipack/geometry/row_runs.h
  src/geometry/row_runs.cpp
  # io
  include/callipack/io/image_io.h
  src/io/json_reader.h
  src/io/path_text.h
  src/io/path_text.cpp
  include/callipack/io/project_file.h
  include/callipack/io/drawing.h
  include/callipack/io/svg_writer.h
  include/callipack/io/export.h
  src/io/export.cpp
  include/callipack/io/container_image.h
  include/callipack/io/seeds_file.h
  src/io/container_image.cpp
  src/io/seeds_file.cpp
  src/io/image_io.cpp
  src/io/json_reader.cpp
  src/io/project_file.cpp
  src/io/project_json.h
  src/io/project_json.cpp
  src/io/drawing.cpp
  src/io/svg_writer.cpp
  include/callipack/io/shape_import.h
  src/io/shape_import.cpp
  # i18n
  include/callipack/i18n/translations.h
  src/i18n/translations.cpp
)

target_include_directories(callipack-core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(callipack-core PRIVATE CALLIPACK_CORE_BUILDING
  CALLIPACK_VERSION="${PROJECT_VERSION}"
  CALLIPACK_PLUGIN_SUBDIR="${CALLIPACK_PLUGIN_SUBDIR}"
  CALLIPACK_TRANSLATIONS_SUBDIR="${CALLIPACK_TRANSLATIONS_SUBDIR}")
target_link_libraries(callipack-core
  PUBLIC Qt6::Core Qt6::Gui
  PRIVATE PkgConfig::FREETYPE PkgConfig::FONTCONFIG PkgConfig::HARFBUZZ Qt6::Svg Callipack::Potrace)
callipack_set_warnings(callipack-core)
set_target_properties(callipack-core PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  OUTPUT_NAME callipack-core)

# Exported as Callipack::Core, the name in-tree code uses through the alias above.
set_target_properties(callipack-core PROPERTIES EXPORT_NAME Core)

# The SDK (docs/plugin-sdk.md): the library with its development link, the public headers, and a
# CMake package so that find_package(Callipack) gives Callipack::Core and callipack_add_plugin().
install(TARGETS callipack-core EXPORT CallipackTargets
  LIBRARY DESTINATION lib
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/callipack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
set(CALLIPACK_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Callipack")
install(EXPORT CallipackTargets NAMESPACE Callipack:: FILE CallipackTargets.cmake
  DESTINATION "${CALLIPACK_CMAKE_INSTALL_DIR}")
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/CallipackConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/CallipackConfig.cmake"
  INSTALL_DESTINATION "${CALLIPACK_CMAKE_INSTALL_DIR}")
# 0.x: a minor release may change the interfaces (and bump their IIDs), so only the same minor
# version is compatible.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/CallipackConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/CallipackConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/CallipackConfigVersion.cmake"
  cmake/CallipackPlugin.cmake
  cmake/CallipackWarnings.cmake
  DESTINATION "${CALLIPACK_CMAKE_INSTALL_DIR}")
