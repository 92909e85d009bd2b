# SPDX-License-Identifier: GPL-3.0-or-later
# match-shapecontext: §3.4 of the paper — Δ = αΔg + βΔo + γΔa, with Δg the mean χ² distance of
# the shape contexts (Belongie, Malik & Puzicha 2002) of corresponding points and Δo the rotation
# of the least-squares rigid fit (Umeyama 1991, through Eigen::umeyama).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
callipack_add_plugin(match-shapecontext
  SOURCES
    match_shapecontext.json
    shape_context.h
    shape_context.cpp
    shape_context_matcher.h
    shape_context_matcher.cpp
  LIBRARIES Eigen3::Eigen)
