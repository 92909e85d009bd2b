# SPDX-License-Identifier: GPL-3.0-or-later
# Suites for the stage plugins, each loading the real built module through the PluginRegistry
# from <build>/lib/callipack/plugins.
set(CALLIPACK_BUILT_PLUGIN_DIR "${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")

callipack_add_test(tst_style_solid SOURCES tst_style_solid.cpp)
add_dependencies(tst_style_solid style-solid)
target_compile_definitions(tst_style_solid PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_STYLE_SOLID_JSON="${PROJECT_SOURCE_DIR}/plugins/style-solid/style_solid.json")

# subdivide-levelset: the built module through the registry; the plugin's raster helpers are
# compiled in to rasterise paths back for the checks, and its working grid to test it alone.
callipack_add_test(tst_subdivide_levelset
  SOURCES tst_subdivide_levelset.cpp ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/raster.cpp
          ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/working_grid.cpp
  LIBRARIES Callipack::OpenCV)
add_dependencies(tst_subdivide_levelset subdivide-levelset)
target_include_directories(tst_subdivide_levelset PRIVATE ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset)
target_compile_definitions(tst_subdivide_levelset PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_SUBDIVIDE_LEVELSET_JSON="${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/subdivide_levelset.json")

# match-shapecontext: the built module through the registry; the plugin's shape-context helpers
# are compiled in to test the histograms themselves.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
callipack_add_test(tst_match_shapecontext
  SOURCES tst_match_shapecontext.cpp ${PROJECT_SOURCE_DIR}/plugins/match-shapecontext/shape_context.cpp
  LIBRARIES Eigen3::Eigen)
add_dependencies(tst_match_shapecontext match-shapecontext)
target_include_directories(tst_match_shapecontext PRIVATE ${PROJECT_SOURCE_DIR}/plugins/match-shapecontext)
target_compile_definitions(tst_match_shapecontext PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_MATCH_SHAPECONTEXT_JSON="${PROJECT_SOURCE_DIR}/plugins/match-shapecontext/match_shapecontext.json")

# warp-meanvalue: the built module through the registry, and the plugin's geometry library
# (sampling, partition, mean value coordinates) linked in to test it directly.
callipack_add_test(tst_warp_meanvalue SOURCES tst_warp_meanvalue.cpp
  LIBRARIES warp-meanvalue-geometry)
add_dependencies(tst_warp_meanvalue warp-meanvalue)
target_compile_definitions(tst_warp_meanvalue PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_WARP_MEANVALUE_JSON="${PROJECT_SOURCE_DIR}/plugins/warp-meanvalue/warp_meanvalue.json")

# subdivide-levelset's placeLetters(): automatic placement in reading order on real silhouettes.
callipack_add_test(tst_reading_order_placement SOURCES tst_reading_order_placement.cpp TIMEOUT 300)
add_dependencies(tst_reading_order_placement subdivide-levelset)
target_compile_definitions(tst_reading_order_placement PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_SUBDIVIDE_LEVELSET_JSON="${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/subdivide_levelset.json")

# style-rough: the built module through the registry.
callipack_add_test(tst_style_rough SOURCES tst_style_rough.cpp)
add_dependencies(tst_style_rough style-rough)
target_compile_definitions(tst_style_rough PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_STYLE_ROUGH_JSON="${PROJECT_SOURCE_DIR}/plugins/style-rough/style_rough.json")

# segment-grabcut and segment-lazysnapping: one suite (segment_suite.h) run on each built module,
# scoring IoU on the GrabCut database photos with real scribbles in tests/data/segmentation.
foreach(_segmenter grabcut lazysnapping)
  callipack_add_test(tst_segment_${_segmenter}
    SOURCES tst_segment_${_segmenter}.cpp segment_suite.h segment_test_support.h TIMEOUT 300)
  add_dependencies(tst_segment_${_segmenter} segment-${_segmenter})
  target_compile_definitions(tst_segment_${_segmenter} PRIVATE
    SEGMENTER_ID="segment-${_segmenter}"
    CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}")
endforeach()

# style-streamlines: the built module through the registry; its direction field and tracer are
# compiled in to test them directly.
callipack_add_test(tst_style_streamlines
  SOURCES tst_style_streamlines.cpp
          ${PROJECT_SOURCE_DIR}/plugins/style-streamlines/direction_field.cpp
          ${PROJECT_SOURCE_DIR}/plugins/style-streamlines/streamline_tracer.cpp
  LIBRARIES Eigen3::Eigen)
add_dependencies(tst_style_streamlines style-streamlines)
target_include_directories(tst_style_streamlines PRIVATE ${PROJECT_SOURCE_DIR}/plugins/style-streamlines)
target_compile_definitions(tst_style_streamlines PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}"
  CALLIPACK_STYLE_STREAMLINES_JSON="${PROJECT_SOURCE_DIR}/plugins/style-streamlines/style_streamlines.json")

# judge-tesseract: the built module through the registry, reading FreeType glyphs (issue 13).
callipack_add_test(tst_judge_tesseract SOURCES tst_judge_tesseract.cpp)
add_dependencies(tst_judge_tesseract judge-tesseract)
target_compile_definitions(tst_judge_tesseract PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}")

# warp-spine: the built module through the registry, and its skeleton and plan linked in.
callipack_add_test(tst_warp_spine SOURCES tst_warp_spine.cpp LIBRARIES warp-spine-geometry)
add_dependencies(tst_warp_spine warp-spine)
target_compile_definitions(tst_warp_spine PRIVATE
  CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}")

# Locked glyphs across a new subdivision (issue 18): kept, re-fitted with the real warper and
# matcher, or dropped.
callipack_add_test(tst_locked_glyphs SOURCES tst_locked_glyphs.cpp)
add_dependencies(tst_locked_glyphs warp-meanvalue match-shapecontext)
target_compile_definitions(tst_locked_glyphs PRIVATE CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}")

# Clean vectors (issue 18, item 4): Bézier-fitted glyphs from the real warper, the traced container.
callipack_add_test(tst_clean_vectors SOURCES tst_clean_vectors.cpp)
add_dependencies(tst_clean_vectors warp-meanvalue match-shapecontext)
target_compile_definitions(tst_clean_vectors PRIVATE CALLIPACK_BUILT_PLUGIN_DIR="${CALLIPACK_BUILT_PLUGIN_DIR}")
