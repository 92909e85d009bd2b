# Callipack — calligraphic packing editor (Xu & Kaplan, GI 2007).
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(Callipack VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Calligraphic packing editor"
        HOMEPAGE_URL "https://callipack.invalid")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CALLIPACK_BUILD_TESTS "Build the Qt Test suites" ON)
option(CALLIPACK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CALLIPACK_BUILD_EDITOR "Build the Qt Widgets editor" ON)

include(GNUInstallDirs)
# Debian's and the FHS's name for the documentation folder, where the Debian copyright file goes
# (packaging/), unless one was given: GNUInstallDirs' default uses the project name, "Callipack".
if(CMAKE_INSTALL_DOCDIR STREQUAL "${CMAKE_INSTALL_DATAROOTDIR}/doc/${PROJECT_NAME}")
  set(CMAKE_INSTALL_DOCDIR "${CMAKE_INSTALL_DATAROOTDIR}/doc/callipack")
  set(CMAKE_INSTALL_FULL_DOCDIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}")
endif()
# The layout a build runs from, reproduced by `cmake --install` under the prefix:
#   bin/                     executables
#   lib/                     libcallipack-core.so
#   lib/callipack/plugins/   stage plugins
set(CALLIPACK_PLUGIN_SUBDIR "lib/callipack/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# Executables find libcallipack-core.so in ../lib both in the build tree and when installed.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Svg)
if(CALLIPACK_BUILD_EDITOR)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
endif()
if(CALLIPACK_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
endif()

include(core/cmake/CallipackWarnings.cmake)
include(core/cmake/CallipackPlugin.cmake)
include(core/cmake/CallipackThirdParty.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(resources)
add_subdirectory(app)
add_subdirectory(packaging)
add_subdirectory(translations)

if(CALLIPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# `cpack -G DEB` (docs/packaging.md).
include(packaging/CallipackCPack.cmake)
