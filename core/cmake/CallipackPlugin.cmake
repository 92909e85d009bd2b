# SPDX-License-Identifier: GPL-3.0-or-later
# callipack_add_plugin(<target> SOURCES <files…> [LIBRARIES <libs…>] [STATIC CLASS_NAME <cls>] [NO_INSTALL]
#                      [OUTPUT_DIRECTORY <dir>])
#
# Builds one Callipack stage plugin as a Qt plugin MODULE library (or a STATIC one for
# Q_IMPORT_PLUGIN(<cls>); CLASS_NAME is then required). Its JSON metadata file sits next to the
# sources, is named in the Q_PLUGIN_METADATA macro, and should be listed in SOURCES (AUTOMOC
# rebuilds the plugin when it changes). By default the module lands in
# <build>/lib/callipack/plugins, the folder the registry searches, and installs to
# <prefix>/lib/callipack/plugins. The file is named <target>.so (no "lib" prefix).
function(callipack_add_plugin target)
  cmake_parse_arguments(ARG "STATIC;NO_INSTALL" "OUTPUT_DIRECTORY;CLASS_NAME" "SOURCES;LIBRARIES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "callipack_add_plugin(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "callipack_add_plugin(${target}): SOURCES is required")
  endif()
  if(ARG_STATIC)
    # Qt would derive the class name from the target name, which is no C++ identifier here.
    if(NOT ARG_CLASS_NAME)
      message(FATAL_ERROR "callipack_add_plugin(${target} STATIC): CLASS_NAME is required")
    endif()
    qt_add_plugin(${target} STATIC CLASS_NAME ${ARG_CLASS_NAME})
  elseif(ARG_CLASS_NAME)
    qt_add_plugin(${target} SHARED CLASS_NAME ${ARG_CLASS_NAME})
  else()
    qt_add_plugin(${target} SHARED)
  endif()
  target_sources(${target} PRIVATE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE Callipack::Core ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  if(COMMAND callipack_set_warnings)
    callipack_set_warnings(${target})
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(DEFINED CALLIPACK_PLUGIN_SUBDIR)
      set(ARG_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CALLIPACK_PLUGIN_SUBDIR}")
    else()
      set(ARG_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    endif()
  endif()
  if(DEFINED CALLIPACK_PLUGIN_SUBDIR)
    set(_install_dir "${CALLIPACK_PLUGIN_SUBDIR}")
  else()
    set(_install_dir "lib/callipack/plugins")
  endif()
  # The module sits two levels below lib/, both in the build tree and when installed.
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}"
    INSTALL_RPATH "$ORIGIN/../..")
  # Multi-config generators would otherwise add a <config>/ folder the registry does not search.
  foreach(_config IN LISTS CMAKE_CONFIGURATION_TYPES)
    string(TOUPPER "${_config}" _config)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY_${_config} "${ARG_OUTPUT_DIRECTORY}")
  endforeach()
  if(NOT ARG_STATIC AND NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${_install_dir}")
  endif()
endfunction()
