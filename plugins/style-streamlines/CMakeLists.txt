# SPDX-License-Identifier: GPL-3.0-or-later
# style-streamlines: each glyph filled with long curved strokes along a direction field that is
# RBF-interpolated from the designer's guide curves (§4), placed with Jobard–Lefer seeding.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
callipack_add_plugin(style-streamlines SOURCES
  direction_field.h
  direction_field.cpp
  streamline_tracer.h
  streamline_tracer.cpp
  streamlines_style.h
  streamlines_style.cpp
  style_streamlines.json
  LIBRARIES Eigen3::Eigen)
