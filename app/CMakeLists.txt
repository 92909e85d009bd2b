# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(cli)
if(CALLIPACK_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
