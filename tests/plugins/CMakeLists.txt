# SPDX-License-Identifier: GPL-3.0-or-later
# Suites for the stage plugins, each loading the real built module through the PluginRegistry
# from <build>/lib/callipack/plugins (callipack_add_test's PLUGINS, tests/CMakeLists.txt).

callipack_add_test(tst_style_solid SOURCES tst_style_solid.cpp
  PLUGINS style-solid)

# subdivide-levelset: the built module through the registry; the plugin's raster helpers are
# compiled in to rasterise paths back for the checks, its working grid and region tracing to
# test them alone.
callipack_add_test(tst_subdivide_levelset
  SOURCES tst_subdivide_levelset.cpp ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/raster.cpp
          ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/working_grid.cpp
          ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset/region_paths.cpp
  LIBRARIES Callipack::OpenCV
  PLUGINS subdivide-levelset)
target_include_directories(tst_subdivide_levelset PRIVATE ${PROJECT_SOURCE_DIR}/plugins/subdivide-levelset)

# match-shapecontext: the built module through the registry; the plugin's shape-context helpers
# are compiled in to test the histograms themselves.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
callipack_add_test(tst_match_shapecontext
  SOURCES tst_match_shapecontext.cpp ${PROJECT_SOURCE_DIR}/plugins/match-shapecontext/shape_context.cpp
  LIBRARIES Eigen3::Eigen
  PLUGINS match-shapecontext)
target_include_directories(tst_match_shapecontext PRIVATE ${PROJECT_SOURCE_DIR}/plugins/match-shapecontext)

# warp-meanvalue: the built module through the registry, and the plugin's geometry library
# (sampling, partition, mean value coordinates) linked in to test it directly.
callipack_add_test(tst_warp_meanvalue SOURCES tst_warp_meanvalue.cpp
  LIBRARIES warp-meanvalue-geometry
  PLUGINS warp-meanvalue)

# subdivide-levelset's placeLetters(): automatic placement in reading order on real silhouettes.
callipack_add_test(tst_reading_order_placement SOURCES tst_reading_order_placement.cpp TIMEOUT 300
  PLUGINS subdivide-levelset)

# style-engraving: the built module through the registry (the SDK's style helpers in use).
callipack_add_test(tst_style_engraving SOURCES tst_style_engraving.cpp
  PLUGINS style-engraving)

# style-rough: the built module through the registry.
callipack_add_test(tst_style_rough SOURCES tst_style_rough.cpp
  PLUGINS style-rough)

# segment-grabcut and segment-lazysnapping: one suite (segment_suite.h) run on each built module,
# scoring IoU on the GrabCut database photos with real scribbles in tests/data/segmentation.
foreach(_segmenter grabcut lazysnapping)
  callipack_add_test(tst_segment_${_segmenter}
    SOURCES tst_segment_${_segmenter}.cpp segment_suite.h segment_test_support.h TIMEOUT 300
    PLUGINS segment-${_segmenter})
  target_compile_definitions(tst_segment_${_segmenter} PRIVATE SEGMENTER_ID="segment-${_segmenter}")
endforeach()

# segment-common, what both segmenters share: the stroked parts, the min cut, the images that
# must not be copied (issue 16).
callipack_add_test(tst_segmentation_common SOURCES tst_segmentation_common.cpp LIBRARIES segment-common)

# style-streamlines: the built module through the registry; its direction field and tracer are
# compiled in to test them directly.
callipack_add_test(tst_style_streamlines
  SOURCES tst_style_streamlines.cpp
          ${PROJECT_SOURCE_DIR}/plugins/style-streamlines/direction_field.cpp
          ${PROJECT_SOURCE_DIR}/plugins/style-streamlines/streamline_tracer.cpp
  LIBRARIES Eigen3::Eigen
  PLUGINS style-streamlines)
target_include_directories(tst_style_streamlines PRIVATE ${PROJECT_SOURCE_DIR}/plugins/style-streamlines)

# judge-tesseract: the built module through the registry, reading FreeType glyphs (issue 13).
callipack_add_test(tst_judge_tesseract SOURCES tst_judge_tesseract.cpp
  PLUGINS judge-tesseract)

# warp-spine: the built module through the registry, and its skeleton and plan linked in.
callipack_add_test(tst_warp_spine SOURCES tst_warp_spine.cpp LIBRARIES warp-spine-geometry
  PLUGINS warp-spine)

# Locked glyphs across a new subdivision (issue 18): kept, re-fitted with the real warper and
# matcher, or dropped.
callipack_add_test(tst_locked_glyphs SOURCES tst_locked_glyphs.cpp
  PLUGINS warp-meanvalue match-shapecontext)

# Clean vectors (issue 18, item 4): Bézier-fitted glyphs from the real warper, the traced container.
callipack_add_test(tst_clean_vectors SOURCES tst_clean_vectors.cpp
  PLUGINS warp-meanvalue match-shapecontext)
