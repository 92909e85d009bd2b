# SPDX-License-Identifier: GPL-3.0-or-later
# callipack-cli: the batch command line (QCoreApplication; no display needed).
add_executable(callipack-cli
  main.cpp
  cli.h
  cli_common.cpp
  cli_plugins.cpp
  cli_project.cpp
  cli_run.cpp
  cli_set.cpp
  cli_stages.cpp
  cli_pack.cpp)
target_link_libraries(callipack-cli PRIVATE Callipack::Core)
target_compile_definitions(callipack-cli PRIVATE CALLIPACK_VERSION="${PROJECT_VERSION}")
callipack_set_warnings(callipack-cli)
install(TARGETS callipack-cli RUNTIME DESTINATION bin)
