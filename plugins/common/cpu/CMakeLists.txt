# SPDX-License-Identifier: GPL-3.0-or-later
# plugin-cpu-clones: the one macro that builds a plugin's hot function for AVX2 as well as the
# baseline (cpu_clones.h); headers only, used by warp-meanvalue and subdivide-levelset.
add_library(plugin-cpu-clones INTERFACE)
target_include_directories(plugin-cpu-clones INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
