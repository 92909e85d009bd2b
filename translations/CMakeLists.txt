# SPDX-License-Identifier: GPL-3.0-or-later
# Translations of the user-visible strings (translations/README.md).
#   all (the normal build): lrelease callipack_<lang>.ts → <build>/share/callipack/translations/
#   update_translations:    lupdate the .ts files from the sources below (run it by hand)
# The .qm files install to <prefix>/share/callipack/translations, where
# callipack::i18n::installTranslators() looks next to the executable's folder.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)

set(callipack_ts_files callipack_de.ts)

# The strings come from every in-tree target that has some: the editor, the CLI, the core
# library (undo command names) and the stage plugins (progress, notes, errors).
set(callipack_tr_targets callipack callipack-cli callipack-core
  match-shapecontext segment-grabcut segment-common segment-lazysnapping style-rough
  style-solid style-streamlines subdivide-levelset warp-meanvalue warp-meanvalue-geometry)
set(callipack_tr_sources "")
set(callipack_tr_includes "${PROJECT_SOURCE_DIR}/core/include")
foreach(tr_target IN LISTS callipack_tr_targets)
  if(NOT TARGET ${tr_target})
    continue()
  endif()
  get_target_property(tr_dir ${tr_target} SOURCE_DIR)
  get_target_property(tr_files ${tr_target} SOURCES)
  list(APPEND callipack_tr_includes "${tr_dir}")
  foreach(tr_file IN LISTS tr_files)
    # C++ only: no generator expressions, metadata JSON or generated files.
    if(NOT tr_file MATCHES "\\.(cpp|h)$" OR tr_file MATCHES "^\\$<")
      continue()
    endif()
    if(NOT IS_ABSOLUTE "${tr_file}")
      set(tr_file "${tr_dir}/${tr_file}")
    endif()
    if(NOT tr_file MATCHES "^${PROJECT_BINARY_DIR}/")
      list(APPEND callipack_tr_sources "${tr_file}")
    endif()
  endforeach()
endforeach()
# The in-tree plugins' metadata strings (names, descriptions, parameter labels), as
# QT_TRANSLATE_NOOP entries generated from their JSON (read by lupdate, not compiled).
list(APPEND callipack_tr_sources "${CMAKE_CURRENT_SOURCE_DIR}/plugin_metadata_strings.cpp")
list(REMOVE_DUPLICATES callipack_tr_sources)
list(REMOVE_DUPLICATES callipack_tr_includes)

# The .qm files go where the un-installed build looks for them.
set_source_files_properties(${callipack_ts_files} PROPERTIES
  OUTPUT_LOCATION "${PROJECT_BINARY_DIR}/${CALLIPACK_TRANSLATIONS_SUBDIR}")

# lrelease is part of `all` (one small file); lupdate only through update_translations.
add_custom_target(callipack-translations ALL)
qt_add_translations(callipack-translations
  TS_FILES ${callipack_ts_files}
  SOURCES ${callipack_tr_sources}
  INCLUDE_DIRECTORIES ${callipack_tr_includes}
  LUPDATE_OPTIONS -no-obsolete -locations absolute
  LRELEASE_OPTIONS -silent
  QM_FILES_OUTPUT_VARIABLE callipack_qm_files)

install(FILES ${callipack_qm_files} DESTINATION "${CALLIPACK_TRANSLATIONS_SUBDIR}")

# For the translation_catalogue_current test (tests/app): lupdate and its inputs, so that the
# test can run lupdate into a scratch copy and see whether the sources have strings the .ts lacks.
list(TRANSFORM callipack_ts_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/" OUTPUT_VARIABLE ts_paths)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/catalogue_check.cmake" CONTENT
"set(LUPDATE \"$<TARGET_FILE:Qt6::lupdate>\")
set(TS_FILES \"${ts_paths}\")
set(SOURCES \"${callipack_tr_sources}\")
set(INCLUDE_DIRECTORIES \"${callipack_tr_includes}\")
")
