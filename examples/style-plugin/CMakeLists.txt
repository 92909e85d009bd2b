# SPDX-License-Identifier: GPL-3.0-or-later
# A third-party rendering style built out of tree against an installed Callipack SDK:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<callipack prefix>
#   cmake --build build
#   CALLIPACK_PLUGIN_PATH=$PWD/build callipack-cli plugins
# See docs/plugin-sdk.md.
cmake_minimum_required(VERSION 3.25)
project(CallipackHatching VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Callipack 0.1 REQUIRED)

callipack_add_plugin(style-hatching SOURCES
  hatching_style.cpp
  style_hatching.json)
