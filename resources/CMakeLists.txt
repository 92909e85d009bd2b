# SPDX-License-Identifier: GPL-3.0-or-later
# The bundled sample project, copied into the build tree so it runs without installing, and
# installed to <prefix>/share/callipack/samples.
configure_file(sample/sample.callipack
  "${PROJECT_BINARY_DIR}/share/callipack/samples/sample.callipack" COPYONLY)
install(FILES sample/sample.callipack DESTINATION share/callipack/samples)
