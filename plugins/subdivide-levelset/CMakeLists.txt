# SPDX-License-Identifier: GPL-3.0-or-later
# subdivide-levelset: §3.2 of the paper — level-set growth of letter clusters, Lloyd relaxation,
# forced-cluster and exclusion curves, regions to potrace paths; and automatic reading-order
# placement of the letters (the paper's first item of future work).
callipack_add_plugin(subdivide-levelset
  SOURCES
    subdivide_levelset.json
    levelset_subdivider.h
    levelset_subdivider.cpp
    text_order.h
    text_order.cpp
    raster.h
    raster.cpp
    level_set_growth.h
    level_set_growth.cpp
    level_set_seeding.cpp
    level_set_moves.h
    relaxation.h
    relaxation.cpp
    region_paths.h
    region_paths.cpp
    reading_order_placement.h
    reading_order_placement.cpp
    geodesic_grid.h
    geodesic_grid.cpp
    placement_layouts.h
    placement_layouts.cpp
    reading_path.h
    reading_path.cpp
    letter_fitting.h
    letter_fitting.cpp
    thin_parts.h
    thin_parts.cpp
    text_lines.h
    text_lines.cpp
    two_threads.h
    working_grid.h
    working_grid.cpp
  LIBRARIES Callipack::OpenCV Callipack::Potrace plugin-cpu-clones)
