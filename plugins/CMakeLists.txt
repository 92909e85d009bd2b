# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per plugin, named <stage>-<method>; each builds with callipack_add_plugin().
# common/ holds what several plugins share (static libraries).
add_subdirectory(common)
add_subdirectory(judge-tesseract)
add_subdirectory(match-shapecontext)
add_subdirectory(segment-grabcut)
add_subdirectory(segment-lazysnapping)
add_subdirectory(style-engraving)
add_subdirectory(style-rough)
add_subdirectory(style-solid)
add_subdirectory(style-streamlines)
add_subdirectory(subdivide-levelset)
add_subdirectory(warp-meanvalue)
add_subdirectory(warp-spine)
