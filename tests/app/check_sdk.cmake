# SPDX-License-Identifier: GPL-3.0-or-later
# The plugin SDK end to end (docs/plugin-sdk.md): install the build into a fresh prefix, build
# examples/style-plugin OUT OF TREE against that prefix only (find_package(Callipack) through
# CMAKE_PREFIX_PATH, Ninja), load it into the INSTALLED callipack-cli through
# CALLIPACK_PLUGIN_PATH and pack a word with it.
# Run as: cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… -P check_sdk.cmake
cmake_minimum_required(VERSION 3.25) # current policies: if() does not dereference quoted words
set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/example-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f include/callipack/stages/render_style.h include/callipack/core_export.h
          lib/cmake/Callipack/CallipackConfig.cmake lib/cmake/Callipack/CallipackConfigVersion.cmake
          lib/cmake/Callipack/CallipackTargets.cmake lib/cmake/Callipack/CallipackPlugin.cmake
          lib/libcallipack-core.so)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the SDK misses ${f}")
  endif()
endforeach()

# Configure and build the example against the installed prefix alone (a copy of its folder, so
# nothing can reach back into the source tree).
# _build_plugin(SRC BUILD WHAT): configures and builds an out-of-tree plugin folder against the
# installed prefix alone (Ninja, Release, no package registry); WHAT names it in the errors.
function(_build_plugin src bin what)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${src}" -B "${bin}" -G Ninja
                          -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
                          -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${bin}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building ${what} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()
file(COPY "${SOURCE_DIR}/examples/style-plugin/" DESTINATION "${WORK_DIR}/example-src")
_build_plugin("${WORK_DIR}/example-src" "${build}" "the example")
if(NOT EXISTS "${build}/style-hatching.so")
  message(FATAL_ERROR "the example did not produce ${build}/style-hatching.so")
endif()

# Loaded by the installed CLI from CALLIPACK_PLUGIN_PATH.
set(cli "${prefix}/bin/callipack-cli")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "CALLIPACK_PLUGIN_PATH=${build}" LD_LIBRARY_PATH=
                        "${cli}" plugins --json
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed callipack-cli plugins failed (${rc})")
endif()
string(JSON count LENGTH "${out}")
set(found FALSE)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON id GET "${out}" ${i} id)
  if(id STREQUAL "style-hatching")
    string(JSON status GET "${out}" ${i} status)
    string(JSON path GET "${out}" ${i} path)
    if(status STREQUAL "loaded" AND path STREQUAL "${build}/style-hatching.so")
      set(found TRUE)
    endif()
  endif()
endforeach()
if(NOT found)
  message(FATAL_ERROR "style-hatching is not listed as loaded from ${build}:\n${out}")
endif()

# Rendered with it: every glyph hatched, i.e. stroked paths in the SVG.
execute_process(COMMAND ${CMAKE_COMMAND} -E env "CALLIPACK_PLUGIN_PATH=${build}" LD_LIBRARY_PATH=
                        "${cli}" pack --container "${SOURCE_DIR}/tests/data/silhouettes/Heart-1.png"
                        --text ab --style style-hatching --param style.spacing=5
                        --out "${WORK_DIR}/hatched.svg"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/hatched.svg")
  message(FATAL_ERROR "pack --style style-hatching failed (${rc}):\n${out}\n${err}")
endif()
file(READ "${WORK_DIR}/hatched.svg" svg)
string(REGEX MATCHALL "stroke-width=\"[0-9.]+\"" strokes "${svg}")
list(LENGTH strokes stroke_count)
if(stroke_count LESS 2)
  message(FATAL_ERROR "the packed SVG holds ${stroke_count} stroked paths, expected one per glyph")
endif()
string(FIND "${svg}" "<image" raster)
if(NOT raster EQUAL -1)
  message(FATAL_ERROR "the hatched SVG contains a raster image")
endif()
message(STATUS "style-hatching built out of tree, loaded and rendered ${stroke_count} stroked paths")

# docs/plugin-sdk.md as printed (issue 17): its JSON (section 2), C++ (section 3) and CMake
# (section 4) blocks are written to files and built the same way, then the installed CLI draws
# the installed sample with it, as section 5 shows. A page that stops compiling fails here.
file(READ "${SOURCE_DIR}/docs/plugin-sdk.md" doc)
function(_doc_block heading lang file)
  string(FIND "${doc}" "${heading}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "docs/plugin-sdk.md has no section '${heading}'")
  endif()
  string(SUBSTRING "${doc}" ${at} -1 rest)
  string(FIND "${rest}" "\n```${lang}\n" open)
  if(open EQUAL -1)
    message(FATAL_ERROR "docs/plugin-sdk.md: no ```${lang} block after '${heading}'")
  endif()
  string(LENGTH "\n```${lang}\n" skip)
  math(EXPR begin "${open} + ${skip}")
  string(SUBSTRING "${rest}" ${begin} -1 rest)
  string(FIND "${rest}" "\n```" close)
  string(SUBSTRING "${rest}" 0 ${close} block)
  file(WRITE "${file}" "${block}\n")
endfunction()
# _doc_plugin(HEADING NAME): the page's JSON (section 2), the C++ block after HEADING and the CMake
# (section 4) built in WORK_DIR/NAME-src, then the installed CLI draws the installed sample with it.
function(_doc_plugin heading name)
  set(src "${WORK_DIR}/${name}-src")
  _doc_block("## 2. The metadata" "json" "${src}/style_hatching.json")
  _doc_block("${heading}" "cpp" "${src}/hatching_style.cpp")
  _doc_block("## 4. The build" "cmake" "${src}/CMakeLists.txt")
  _build_plugin("${src}" "${WORK_DIR}/${name}-build" "docs/plugin-sdk.md's ${name}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "CALLIPACK_PLUGIN_PATH=${WORK_DIR}/${name}-build" LD_LIBRARY_PATH=
                          "${cli}" render "${prefix}/share/callipack/samples/sample.callipack"
                          --style style-hatching --param style.spacing=3 --param style.cross=true
                          --out "${WORK_DIR}/${name}.svg"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/${name}.svg")
    message(FATAL_ERROR "render --style style-hatching (docs/plugin-sdk.md's ${name}) failed (${rc}):\n${out}\n${err}")
  endif()
  file(READ "${WORK_DIR}/${name}.svg" svg)
  string(REGEX MATCHALL "class=\"glyph\"" glyphs "${svg}")
  list(LENGTH glyphs glyph_count)
  if(glyph_count LESS 8)
    message(FATAL_ERROR "docs/plugin-sdk.md's ${name} drew ${glyph_count} glyphs of the sample's 8")
  endif()
  message(STATUS "docs/plugin-sdk.md's ${name} built from the page and drew the sample's ${glyph_count} glyphs")
endfunction()
_doc_plugin("## 3. The code" "style")
# The helpers' version (section 3's "Helpers for styles"): stroked hatch lines.
_doc_plugin("### Helpers for styles" "helpers-style")
file(READ "${WORK_DIR}/helpers-style.svg" svg)
if(NOT svg MATCHES "stroke-width=\"[0-9.]+\"")
  message(FATAL_ERROR "docs/plugin-sdk.md's helpers-style drew no stroked lines")
endif()
if(NOT KEEP) # -DKEEP=1 leaves the builds and pictures to look at
  file(REMOVE_RECURSE "${WORK_DIR}")
endif()
