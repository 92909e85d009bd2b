# SPDX-License-Identifier: GPL-3.0-or-later
# style-engraving: hatch lines, cross-hatching or stipple dots inside each glyph, with an optional
# outline band — built on the SDK's style helpers (callipack/stages/style_helpers.h).
callipack_add_plugin(style-engraving SOURCES
  engraving_style.h
  engraving_style.cpp
  style_engraving.json)
