# SPDX-License-Identifier: GPL-3.0-or-later
# style-solid: fills each warped glyph with one flat colour.
callipack_add_plugin(style-solid SOURCES
  solid_style.h
  solid_style.cpp
  style_solid.json)
