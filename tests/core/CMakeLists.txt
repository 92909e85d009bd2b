# SPDX-License-Identifier: GPL-3.0-or-later
# Suites for callipack-core, one per unit.

# --- model, commands, io
callipack_add_test(tst_commands SOURCES tst_commands.cpp test_projects.h)
callipack_add_test(tst_project_file SOURCES tst_project_file.cpp test_projects.h)
# The text of issue 14: grapheme clusters, words, lines.
callipack_add_test(tst_text SOURCES tst_text.cpp)
callipack_add_test(tst_style_helpers SOURCES tst_style_helpers.cpp)
# A text in columns: the subdivider works on the container turned a quarter turn.
callipack_add_test(tst_text_flow SOURCES tst_text_flow.cpp)
callipack_add_test(tst_image_io SOURCES tst_image_io.cpp)
callipack_add_test(tst_svg_writer SOURCES tst_svg_writer.cpp test_projects.h)
callipack_add_test(tst_export SOURCES tst_export.cpp test_projects.h)
callipack_add_test(tst_container_from_mask SOURCES tst_container_from_mask.cpp)
callipack_add_test(tst_seeds_file SOURCES tst_seeds_file.cpp)
# SVG drawings as shape letters; shape letters in project files.
callipack_add_test(tst_shape_import SOURCES tst_shape_import.cpp)
# 10,000 random edits, undos and redos with invariants after each (issue 8, item 5).
callipack_add_test(tst_undo_property SOURCES tst_undo_property.cpp test_projects.h)
# --- geometry (glyph outlines, paths)
callipack_add_test(tst_glyph_provider SOURCES tst_glyph_provider.cpp)
callipack_add_test(tst_path_utils SOURCES tst_path_utils.cpp)
# Pieces and holes of drawn glyphs, the judge's image (issue 13).
callipack_add_test(tst_topology SOURCES tst_topology.cpp)
# Connected parts on row runs, the segmenters' and the subdivision's (issue 16).
callipack_add_test(tst_row_runs SOURCES tst_row_runs.cpp)
# A word's glyphs moved onto one baseline after matching (issue 14).
callipack_add_test(tst_baseline_alignment SOURCES tst_baseline_alignment.cpp)
# The allocator keeps freed rasters for reuse (issue 16).
callipack_add_test(tst_allocator SOURCES tst_allocator.cpp)
# Stage plugins that throw or answer garbage: an error, never the model (issue 8, item 8).
callipack_add_test(tst_hostile_stages SOURCES tst_hostile_stages.cpp)
# --- stages and plugins (parameters, registry)
callipack_add_test(tst_parameter_schema SOURCES tst_parameter_schema.cpp)
# The fixture plugins come from tests/fixtures (added before this folder); fixture-static is
# linked in and imported with Q_IMPORT_PLUGIN.
callipack_add_test(tst_plugin_registry SOURCES tst_plugin_registry.cpp LIBRARIES fixture-static)
add_dependencies(tst_plugin_registry ${CALLIPACK_FIXTURE_PLUGINS})
target_compile_definitions(tst_plugin_registry PRIVATE
  CALLIPACK_FIXTURE_PLUGIN_DIR="${CALLIPACK_FIXTURE_PLUGIN_DIR}")
