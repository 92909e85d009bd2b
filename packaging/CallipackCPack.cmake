# SPDX-License-Identifier: GPL-3.0-or-later
# `cpack -G DEB` from a build folder (docs/packaging.md): one package, callipack, with everything
# the install rules put under the prefix — the editor, the CLI, libcallipack-core, the stage
# plugins, the sample, translations, desktop integration, manual pages and the plugin SDK
# (headers and CMake package). Included at the end of the top-level CMakeLists.txt.
set(CPACK_VERBATIM_VARIABLES ON)                    # quotes in the description stay quotes
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "callipack")
set(CPACK_PACKAGE_VENDOR "The Callipack developers")
set(CPACK_PACKAGE_CONTACT "The Callipack developers <dev@callipack.invalid>")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_HOMEPAGE_URL "${PROJECT_HOMEPAGE_URL}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "calligraphic packing editor")
set(CPACK_PACKAGE_DESCRIPTION
  "Callipack packs the letters of a word into a shape, after Xu and Kaplan's
\"Calligraphic Packing\" (Graphics Interface 2007). The editor extracts the
container from a photo with a few brush strokes, divides it among the
letters, warps every letter to its region and picks the best fitting glyph
among several typefaces; every step can be adjusted by hand and undone, and
the result exports to SVG, PDF, PostScript or PNG. callipack-cli runs the
same stages in batch. The stages are plugins, and the package includes the
SDK (headers and CMake package) to build new ones.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)            # callipack_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_COMPRESSION_TYPE "xz")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The shared libraries' packages, computed by dpkg-shlibdeps (dpkg-dev) from the binaries, plus
# what is loaded at run time and so not linked: the paper's four typefaces (the default candidate
# set and the sample's), fontconfig to find them, Qt's platform plugins (xcb) for the editor
# and Qt's SVG image format and icon engine (SVG containers, the SVG icon), and the English
# language data the legibility judge (judge-tesseract) reads with.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "fontconfig, fonts-urw-base35, ttf-bitstream-vera, fonts-dejavu-core, qt6-qpa-plugins, libqt6svg6, tesseract-ocr-eng")
# TIFF and WebP photos; a native Wayland window.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-image-formats-plugins, qt6-wayland, fonts-wqy-microhei")
# libcallipack-core.so.0 in /usr/lib: a shlibs file for plugins packaged elsewhere, and ldconfig
# through a dpkg trigger (CPack's postinst/postrm call it too). CPack warns that the plugin
# modules have no soname: they need none.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY "=")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_LIST_DIR}/debian/triggers")

include(CPack)
