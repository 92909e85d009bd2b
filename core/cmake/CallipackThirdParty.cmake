# SPDX-License-Identifier: GPL-3.0-or-later
# Imported targets for Debian's split library packages that ship no CMake config of their own:
#   Callipack::OpenCV   opencv_core + opencv_imgproc (libopencv-core-dev, libopencv-imgproc-dev)
#   Callipack::Potrace  potrace (libpotrace-dev)
# Include this file where a plugin needs them; each target is made once.
if(NOT TARGET Callipack::OpenCV)
  find_path(CALLIPACK_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  add_library(Callipack::OpenCV INTERFACE IMPORTED GLOBAL)
  set(_libs)
  foreach(component core imgproc)
    find_library(CALLIPACK_OPENCV_${component} opencv_${component} REQUIRED)
    list(APPEND _libs ${CALLIPACK_OPENCV_${component}})
  endforeach()
  set_target_properties(Callipack::OpenCV PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CALLIPACK_OPENCV_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_libs}")
endif()
if(NOT TARGET Callipack::Potrace)
  find_path(CALLIPACK_POTRACE_INCLUDE_DIR potracelib.h REQUIRED)
  find_library(CALLIPACK_POTRACE_LIBRARY potrace REQUIRED)
  add_library(Callipack::Potrace INTERFACE IMPORTED GLOBAL)
  set_target_properties(Callipack::Potrace PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CALLIPACK_POTRACE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CALLIPACK_POTRACE_LIBRARY}")
endif()
