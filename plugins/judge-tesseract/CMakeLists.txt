# SPDX-License-Identifier: GPL-3.0-or-later
# judge-tesseract: reads each drawn glyph as one character with Tesseract's C++ API (Debian
# libtesseract-dev, language data tesseract-ocr-eng) — the legibility judge of issue 13.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET tesseract)
callipack_add_plugin(judge-tesseract
  SOURCES
    judge_tesseract.json
    tesseract_judge.h
    tesseract_judge.cpp
  LIBRARIES PkgConfig::TESSERACT)
