# SPDX-License-Identifier: GPL-3.0-or-later
# style-rough: each glyph's boundary perturbed along its normal by smooth 1-D noise, then filled
# (§4, the rough outlines after the Veja advertisement's Lincoln beard).
callipack_add_plugin(style-rough SOURCES
  rough_style.h
  rough_style.cpp
  style_rough.json)
