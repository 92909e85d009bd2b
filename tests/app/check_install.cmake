# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the build into a fresh prefix and checks that the installed tree runs on its own:
# the layout of the build tree (bin/, lib/, lib/callipack/plugins/, share/callipack/samples/,
# share/callipack/translations/),
# the CLI finding style-solid next to itself, and the sample rendering from there.
# Run as: cmake -DBUILD_DIR=… -DPREFIX=… -P check_install.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f bin/callipack-cli lib/callipack/plugins/style-solid.so share/callipack/samples/sample.callipack
         share/callipack/translations/callipack_de.qm)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "missing from the installation: ${f}")
  endif()
endforeach()
file(GLOB core_lib "${PREFIX}/lib/libcallipack-core.so*")
if(NOT core_lib)
  message(FATAL_ERROR "missing from the installation: lib/libcallipack-core.so")
endif()
# The installed CLI must load the installed plugin, not the build tree's.
execute_process(COMMAND ${CMAKE_COMMAND} -E env CALLIPACK_PLUGIN_PATH= LD_LIBRARY_PATH=
                        "${PREFIX}/bin/callipack-cli" plugins --json
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed callipack-cli plugins failed (${rc})")
endif()
string(FIND "${out}" "\"path\": \"${PREFIX}/lib/callipack/plugins/style-solid.so\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "installed callipack-cli did not load the installed style-solid:\n${out}")
endif()
execute_process(COMMAND "${PREFIX}/bin/callipack-cli" render "${PREFIX}/share/callipack/samples/sample.callipack"
                        --out "${PREFIX}/sample.svg"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${PREFIX}/sample.svg")
  message(FATAL_ERROR "installed callipack-cli render failed (${rc}): ${err}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
