# SPDX-License-Identifier: GPL-3.0-or-later
# What several suites need (issue 17, item 2): loading a built plugin and checking its schema
# against its source JSON, painting styled paths into masks and comparing them, model containers
# from the copied silhouettes or drawn, label areas. Linked into every
# test by callipack_add_test (tests/CMakeLists.txt); headers included as <support/…>.
add_library(callipack-test-support STATIC
  plugin_test_support.h
  plugin_test_support.cpp
  style_test_support.h
  style_test_support.cpp
  container_test_support.h
  container_test_support.cpp
  fake_stages.h)
target_link_libraries(callipack-test-support PUBLIC Callipack::Core Qt6::Gui)
target_include_directories(callipack-test-support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(callipack-test-support PRIVATE CALLIPACK_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
callipack_set_warnings(callipack-test-support)
