# SPDX-License-Identifier: GPL-3.0-or-later
# Distribution (packaging/, docs/packaging.md): the desktop entry, AppStream metainfo, MIME type
# and manual pages pass their tools, and cpack makes a complete DEB (check_packaging.cmake).
set(check_args
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DAPP_ID=${CALLIPACK_APP_ID} -DVERSION=${PROJECT_VERSION})
set(check_script ${CMAKE_CURRENT_SOURCE_DIR}/check_packaging.cmake)

# The manual pages against the programs' real --help.
add_test(NAME man_pages
  COMMAND ${CMAKE_COMMAND} -DCHECK=man ${check_args} -P ${check_script})
set_tests_properties(man_pages PROPERTIES LABELS "packaging" TIMEOUT 60)

# The desktop files and the package's contents exist with the editor (CALLIPACK_BUILD_EDITOR).
if(TARGET callipack)
  add_test(NAME desktop_file_validate
    COMMAND ${CMAKE_COMMAND} -DCHECK=desktop ${check_args} -P ${check_script})
  add_test(NAME appstream_validate
    COMMAND ${CMAKE_COMMAND} -DCHECK=appstream ${check_args} -P ${check_script})
  set_tests_properties(desktop_file_validate appstream_validate PROPERTIES
    LABELS "packaging" TIMEOUT 60)

  # update-mime-database on the package's XML, read back through QMimeDatabase.
  callipack_add_test(mime_database SOURCES tst_mime_database.cpp LABELS packaging TIMEOUT 60)
  target_compile_definitions(mime_database PRIVATE CALLIPACK_APP_ID="${CALLIPACK_APP_ID}")

  # cpack -G DEB of this build (about 5 s), inspected with dpkg-deb and run unpacked.
  string(REPLACE ";" "," icon_sizes "${CALLIPACK_ICON_SIZES}")
  add_test(NAME deb_package
    COMMAND ${CMAKE_COMMAND} -DCHECK=deb ${check_args}
            -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/deb-package -DCPACK=${CMAKE_CPACK_COMMAND}
            -DICON_SIZES=${icon_sizes} -DDOCDIR=${CMAKE_INSTALL_DOCDIR}
            -P ${check_script})
  set_tests_properties(deb_package PROPERTIES LABELS "packaging;install" TIMEOUT 300)
endif()
