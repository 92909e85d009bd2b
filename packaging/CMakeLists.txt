# SPDX-License-Identifier: GPL-3.0-or-later
# Desktop integration and manual pages (docs/packaging.md), installed by `cmake --install` and so
# packaged by `cpack -G DEB` (CallipackCPack.cmake):
#   share/applications/<id>.desktop               the editor's menu entry; opens .callipack files
#   share/metainfo/<id>.metainfo.xml              AppStream: software centres' description
#   share/mime/packages/<id>.xml                  shared-mime-info: application/x-callipack
#   share/icons/hicolor/{scalable,NxN}/apps/      the icon, PNGs made from the SVG by rsvg-convert
#   share/man/man1/callipack{,-cli}.1.gz          manual pages
#   share/doc/callipack/{copyright,changelog.gz}  Debian's copyright file and changelog
# The PNGs and manual pages are also made in the build tree's share/ (the `all` target).

# One id everywhere: the file names here, the desktop entry's Icon=, the metainfo's <id> and
# <launchable>, and QApplication::setDesktopFileName() in app/editor/main.cpp.
set(CALLIPACK_APP_ID "org.callipack.Callipack")
set(CALLIPACK_APP_ID "${CALLIPACK_APP_ID}" PARENT_SCOPE)
set(CALLIPACK_ICON_SIZES 16 32 48 64 128 256)
set(CALLIPACK_ICON_SIZES "${CALLIPACK_ICON_SIZES}" PARENT_SCOPE)

set(desktop_dir "${CMAKE_CURRENT_SOURCE_DIR}/desktop")
set(icon_svg "${desktop_dir}/${CALLIPACK_APP_ID}.svg")

set(generated "")
# The desktop side exists with the editor (CALLIPACK_BUILD_EDITOR) only.
if(TARGET callipack)
  install(FILES "${desktop_dir}/${CALLIPACK_APP_ID}.desktop"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
  install(FILES "${desktop_dir}/${CALLIPACK_APP_ID}.metainfo.xml"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
  install(FILES "${desktop_dir}/${CALLIPACK_APP_ID}.xml"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages")
  install(FILES "${icon_svg}"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")

  # Raster icons for the sizes desktops look up first.
  find_program(CALLIPACK_RSVG_CONVERT rsvg-convert REQUIRED)
  foreach(size IN LISTS CALLIPACK_ICON_SIZES)
    set(png_dir "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
    set(png "${png_dir}/${CALLIPACK_APP_ID}.png")
    add_custom_command(OUTPUT "${png}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${png_dir}"
      COMMAND "${CALLIPACK_RSVG_CONVERT}" --width=${size} --height=${size} --format=png
              --output "${png}" "${icon_svg}"
      DEPENDS "${icon_svg}"
      COMMENT "Rendering the ${size}x${size} icon"
      VERBATIM)
    list(APPEND generated "${png}")
    install(FILES "${png}" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
  endforeach()
endif()

# Manual pages: the version filled in, gzipped without a time stamp (reproducible).
find_program(CALLIPACK_GZIP gzip REQUIRED)
set(man_dir "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_MANDIR}/man1")
set(pages callipack-cli)
if(TARGET callipack)
  list(APPEND pages callipack)
endif()
foreach(page IN LISTS pages)
  set(roff "${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1")
  configure_file("man/${page}.1.in" "${roff}" @ONLY)
  add_custom_command(OUTPUT "${man_dir}/${page}.1.gz"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${man_dir}"
    COMMAND sh -c "\"$1\" -9 -n -c \"$2\" > \"$3\"" sh "${CALLIPACK_GZIP}" "${roff}"
            "${man_dir}/${page}.1.gz"
    DEPENDS "${roff}"
    COMMENT "Compressing the manual page ${page}.1"
    VERBATIM)
  list(APPEND generated "${man_dir}/${page}.1.gz")
  install(FILES "${man_dir}/${page}.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
endforeach()

# Debian's copyright file and changelog (a native package's: changelog.gz), where dpkg and
# lintian look for them. A new version in project() needs its changelog entry (deb_package).
set(changelog_gz "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz")
add_custom_command(OUTPUT "${changelog_gz}"
  COMMAND sh -c "\"$1\" -9 -n -c \"$2\" > \"$3\"" sh "${CALLIPACK_GZIP}"
          "${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog" "${changelog_gz}"
  DEPENDS debian/changelog
  COMMENT "Compressing the Debian changelog"
  VERBATIM)
list(APPEND generated "${changelog_gz}")
install(FILES debian/copyright "${changelog_gz}" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
add_custom_target(callipack-desktop-files ALL DEPENDS ${generated})

# The icon inside the editor too, for its window icon when the theme has none (":/icons/<id>.svg").
if(TARGET callipack)
  target_sources(callipack PRIVATE "${desktop_dir}/callipack-icon.qrc")
  set_target_properties(callipack PROPERTIES AUTORCC ON)
endif()
