# SPDX-License-Identifier: GPL-3.0-or-later
# The distribution checks of tests/packaging/CMakeLists.txt, one per CHECK:
#   desktop    desktop-file-validate, no message at all; Exec, Icon and MimeType agree with the rest
#   appstream  appstreamcli validate --no-net --strict; id, launchable, binaries, the newest
#              release is the project's version, screenshots are docs/images files of that size
#   man        groff -man -ww with any warning an error; every option of the programs' --help is
#              in the page and every option in the page is in a --help (no hidden ones)
#   deb        the Debian changelog's newest entry is the project's version; cpack -G DEB into a
#              fresh folder; the control fields, the files, and the extracted tree running on its
#              own (libcallipack-core and the plugins found relative to bin/)
# Run as: cmake -DCHECK=… -DSOURCE_DIR=… -DBUILD_DIR=… -DAPP_ID=… -DVERSION=…
#               [-DWORK_DIR=… -DCPACK=… -DICON_SIZES=… -DDOCDIR=…] -P check_packaging.cmake
cmake_minimum_required(VERSION 3.25)

set(desktop_dir "${SOURCE_DIR}/packaging/desktop")
string(REPLACE "," ";" ICON_SIZES "${ICON_SIZES}")

function(need_program var name package)
  find_program(${var} ${name})
  if(NOT ${var})
    message(FATAL_ERROR "${name} is missing: apt-get install ${package} "
                        "(packaging/debian-packages.txt; bash packaging/bootstrap.sh deps)")
  endif()
endfunction()

# Width and height of a PNG from its IHDR chunk.
function(png_size file out)
  file(READ "${file}" hex OFFSET 16 LIMIT 8 HEX)
  string(SUBSTRING "${hex}" 0 8 w)
  string(SUBSTRING "${hex}" 8 8 h)
  math(EXPR w "0x${w}")
  math(EXPR h "0x${h}")
  set(${out} "${w}x${h}" PARENT_SCOPE)
endfunction()

if(CHECK STREQUAL "desktop")
  need_program(validate desktop-file-validate desktop-file-utils)
  set(entry "${desktop_dir}/${APP_ID}.desktop")
  execute_process(COMMAND "${validate}" "${entry}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
    message(FATAL_ERROR "desktop-file-validate ${entry} (${rc}):\n${out}")
  endif()
  file(READ "${entry}" text)
  foreach(key Exec Icon MimeType TryExec)
    set(${key} "")
    if(text MATCHES "\n${key}=([^\n]*)")
      set(${key} "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  # The editor itself with the clicked file; an installed program's name, not a path.
  if(NOT Exec STREQUAL "callipack %f" OR NOT TryExec STREQUAL "callipack")
    message(FATAL_ERROR "${entry}: Exec=${Exec} TryExec=${TryExec}; expected callipack %f / callipack")
  endif()
  if(NOT EXISTS "${BUILD_DIR}/bin/callipack")
    message(FATAL_ERROR "Exec names callipack, which the build does not make")
  endif()
  if(NOT Icon STREQUAL APP_ID)
    message(FATAL_ERROR "${entry}: Icon=${Icon}, expected the application id ${APP_ID}")
  endif()
  if(NOT EXISTS "${desktop_dir}/${Icon}.svg")
    message(FATAL_ERROR "${entry}: no icon ${desktop_dir}/${Icon}.svg")
  endif()
  file(READ "${desktop_dir}/${APP_ID}.xml" mime)
  set(types "${MimeType}")                               # a;b; is a CMake list already
  if(NOT "application/x-callipack" IN_LIST types)
    message(FATAL_ERROR "${entry}: MimeType=${MimeType} lacks application/x-callipack")
  endif()
  foreach(type IN LISTS types)
    if(type AND NOT mime MATCHES "<mime-type type=\"${type}\"")
      message(FATAL_ERROR "${entry}: MimeType lists ${type}, which ${APP_ID}.xml does not declare")
    endif()
  endforeach()

elseif(CHECK STREQUAL "appstream")
  need_program(appstreamcli appstreamcli appstream)
  set(metainfo "${desktop_dir}/${APP_ID}.metainfo.xml")
  execute_process(COMMAND "${appstreamcli}" validate --no-net --strict --explain "${metainfo}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "appstreamcli validate ${metainfo} (${rc}):\n${out}")
  endif()
  file(READ "${metainfo}" xml)
  foreach(needed "<id>${APP_ID}</id>"
                 "<launchable type=\"desktop-id\">${APP_ID}.desktop</launchable>"
                 "<project_license>GPL-3.0-or-later</project_license>"
                 "<binary>callipack</binary>" "<binary>callipack-cli</binary>"
                 "<mediatype>application/x-callipack</mediatype>" "<content_rating")
    string(FIND "${xml}" "${needed}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${metainfo} lacks ${needed}")
    endif()
  endforeach()
  # Releases are newest first: a version bump in project() needs its <release> entry.
  if(NOT xml MATCHES "<release version=\"([^\"]+)\"")
    message(FATAL_ERROR "${metainfo} has no <release>")
  endif()
  if(NOT CMAKE_MATCH_1 STREQUAL VERSION)
    message(FATAL_ERROR "${metainfo}: the newest release is ${CMAKE_MATCH_1}, the project is "
                        "${VERSION}; add a <release version=\"${VERSION}\" date=…> entry")
  endif()
  # Each screenshot is one of the user guide's (docs/images), with its real size.
  string(REGEX MATCHALL "<image type=\"source\" width=\"[0-9]+\" height=\"[0-9]+\">[^<]+</image>"
         images "${xml}")
  if(NOT images)
    message(FATAL_ERROR "${metainfo} lists no screenshot")
  endif()
  foreach(image IN LISTS images)
    string(REGEX MATCH "width=\"([0-9]+)\" height=\"([0-9]+)\">https://[^/]+/images/([^<]+)<"
           ok "${image}")
    set(file "${SOURCE_DIR}/docs/images/${CMAKE_MATCH_3}")
    if(NOT ok OR NOT EXISTS "${file}")
      message(FATAL_ERROR "${metainfo}: the screenshot ${image} is no docs/images file")
    endif()
    png_size("${file}" size)
    if(NOT size STREQUAL "${CMAKE_MATCH_1}x${CMAKE_MATCH_2}")
      message(FATAL_ERROR "${metainfo}: ${CMAKE_MATCH_3} is ${size}, not "
                          "${CMAKE_MATCH_1}x${CMAKE_MATCH_2}")
    endif()
  endforeach()

elseif(CHECK STREQUAL "man")
  need_program(groff groff groff-base)
  # The options (long names) in a --help text: the first column of its option lines.
  function(help_options text out)
    string(REPLACE ";" "," text "${text}")
    string(REPLACE "\n" ";" lines "${text}")
    set(found "")
    foreach(line IN LISTS lines)
      if(line MATCHES "^  (-[A-Za-z], )?(--[a-z0-9-]+)")
        list(APPEND found "${CMAKE_MATCH_2}")
      endif()
    endforeach()
    set(${out} "${found}" PARENT_SCOPE)
  endfunction()
  function(run_help out)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${ARGN}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_QUIET)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${ARGN} failed (${rc})")
    endif()
    set(${out} "${text}" PARENT_SCOPE)
  endfunction()

  set(cli "${BUILD_DIR}/bin/callipack-cli")
  set(editor "${BUILD_DIR}/bin/callipack")
  # The subcommands, from `callipack-cli help`: "  name       summary" after "Subcommands:".
  run_help(usage "${cli}" help)
  string(REGEX REPLACE "^.*Subcommands:\n" "" list "${usage}")
  string(REPLACE ";" "," list "${list}")
  string(REPLACE "\n" ";" list "${list}")
  set(subcommands "")
  foreach(line IN LISTS list)
    if(line MATCHES "^  ([a-z]+)  ")
      list(APPEND subcommands "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  if(NOT subcommands)
    message(FATAL_ERROR "callipack-cli help lists no subcommands:\n${usage}")
  endif()
  set(pages "")
  set(cli_options "")
  foreach(sub IN LISTS subcommands)
    run_help(text "${cli}" "${sub}" --help)
    help_options("${text}" options)
    list(APPEND cli_options ${options})
    list(APPEND "options_${sub}" ${options})
  endforeach()
  # main.cpp's own, before any subcommand.
  list(APPEND cli_options --version --help)
  if(EXISTS "${editor}")
    run_help(text "${editor}" --help)
    help_options("${text}" editor_options)
    list(APPEND pages callipack)
  endif()
  list(APPEND pages callipack-cli)

  foreach(page IN LISTS pages)
    set(roff "${BUILD_DIR}/packaging/man/${page}.1")
    execute_process(COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C.UTF-8
                            "${groff}" -man -ww -z -K utf8 "${roff}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
      message(FATAL_ERROR "groff -man -ww ${roff} (${rc}):\n${out}")
    endif()
    if(NOT EXISTS "${BUILD_DIR}/share/man/man1/${page}.1.gz")
      message(FATAL_ERROR "the build made no share/man/man1/${page}.1.gz")
    endif()
    file(READ "${roff}" text)
    string(REPLACE "\\-" "-" text "${text}")
    string(REPLACE ";" "," text "${text}")
    if(text MATCHES "@[A-Z_]+@")
      message(FATAL_ERROR "${roff}: ${CMAKE_MATCH_0} was not filled in")
    endif()
    if(NOT text MATCHES "\n\\.TH [^\n]*\"Callipack ${VERSION}\"")
      message(FATAL_ERROR "${roff}: the .TH line does not name Callipack ${VERSION}")
    endif()
    string(REGEX MATCHALL "--[a-z0-9][a-z0-9-]*" documented "${text}")
    list(REMOVE_DUPLICATES documented)
    if(page STREQUAL "callipack")
      set(real ${editor_options})
    else()
      set(real ${cli_options})
      # Each subcommand's section lists exactly its own options (--help and --help-all are
      # described once, under COMMON OPTIONS).
      foreach(sub IN LISTS subcommands)
        if(NOT text MATCHES "\n\\.SS \"${sub}[ \"][^\n]*\n(([^.]|\\.[^S])[^\n]*\n|\n)*")
          message(FATAL_ERROR "${roff} has no section (.SS) for the subcommand ${sub}")
        endif()
        string(REGEX MATCHALL "--[a-z0-9][a-z0-9-]*" in_section "${CMAKE_MATCH_0}")
        list(REMOVE_DUPLICATES in_section)
        set(own ${options_${sub}})
        list(REMOVE_ITEM own --help --help-all)
        foreach(option IN LISTS own)
          if(NOT option IN_LIST in_section)
            message(FATAL_ERROR "${roff}: the section for ${sub} does not describe its ${option}")
          endif()
        endforeach()
      endforeach()
    endif()
    foreach(option IN LISTS real)
      if(NOT option IN_LIST documented)
        message(FATAL_ERROR "${roff} does not describe ${option}, which --help lists")
      endif()
    endforeach()
    foreach(option IN LISTS documented)
      if(NOT option IN_LIST real)
        message(FATAL_ERROR "${roff} describes ${option}, which no --help lists "
                            "(a hidden, removed or misspelt option)")
      endif()
    endforeach()
  endforeach()

elseif(CHECK STREQUAL "deb")
  need_program(dpkg_deb dpkg-deb dpkg)
  need_program(dpkg_shlibdeps dpkg-shlibdeps dpkg-dev)
  need_program(readelf readelf binutils)
  # The changelog's newest entry is this version.
  need_program(parsechangelog dpkg-parsechangelog dpkg-dev)
  execute_process(COMMAND "${parsechangelog}" -l "${SOURCE_DIR}/packaging/debian/changelog" -S Version
                  OUTPUT_VARIABLE logged OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT logged STREQUAL VERSION)
    message(FATAL_ERROR "packaging/debian/changelog: the newest entry is '${logged}', the project "
                        "is ${VERSION}; add an entry (${err})")
  endif()
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
  execute_process(COMMAND "${CPACK}" -G DEB -B "${WORK_DIR}" --config "${BUILD_DIR}/CPackConfig.cmake"
                  WORKING_DIRECTORY "${BUILD_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cpack -G DEB failed (${rc}):\n${out}")
  endif()
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE arch
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(deb "${WORK_DIR}/callipack_${VERSION}_${arch}.deb")
  if(NOT EXISTS "${deb}")
    file(GLOB made "${WORK_DIR}/*.deb")
    message(FATAL_ERROR "cpack made ${made}, not ${deb}")
  endif()
  file(SIZE "${deb}" bytes)
  message(STATUS "${deb}: ${bytes} bytes")

  # The control file.
  foreach(field Package Version Section Architecture Maintainer Homepage Depends Description)
    execute_process(COMMAND "${dpkg_deb}" --field "${deb}" ${field} OUTPUT_VARIABLE value
                    OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0 OR value STREQUAL "")
      message(FATAL_ERROR "${deb}: no ${field} field")
    endif()
    set(field_${field} "${value}")
  endforeach()
  message(STATUS "Depends: ${field_Depends}")
  if(NOT field_Package STREQUAL "callipack" OR NOT field_Version STREQUAL VERSION
     OR NOT field_Section STREQUAL "graphics" OR NOT field_Architecture STREQUAL arch)
    message(FATAL_ERROR "${deb}: Package ${field_Package}, Version ${field_Version}, Section "
                        "${field_Section}, Architecture ${field_Architecture}")
  endif()
  # dpkg-shlibdeps' share (the libraries linked) and the run-time packages named by hand.
  string(REPLACE "," ";" depends "${field_Depends}")
  list(TRANSFORM depends REPLACE " *\\(.*\\)" "")
  list(TRANSFORM depends STRIP)
  foreach(package libqt6widgets6 libqt6gui6 libqt6core6 libfreetype6 libfontconfig1 libc6
                  fontconfig fonts-urw-base35 ttf-bitstream-vera fonts-dejavu-core
                  qt6-qpa-plugins libqt6svg6 libtesseract5 tesseract-ocr-eng)
    if(NOT package IN_LIST depends)
      message(FATAL_ERROR "${deb}: Depends lacks ${package}: ${field_Depends}")
    endif()
  endforeach()

  # The files.
  execute_process(COMMAND "${dpkg_deb}" --contents "${deb}" OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb --contents ${deb} failed")
  endif()
  set(expected
    usr/bin/callipack usr/bin/callipack-cli usr/lib/libcallipack-core.so.0
    usr/share/callipack/samples/sample.callipack
    usr/share/applications/${APP_ID}.desktop
    usr/share/metainfo/${APP_ID}.metainfo.xml
    usr/share/mime/packages/${APP_ID}.xml
    usr/share/icons/hicolor/scalable/apps/${APP_ID}.svg
    usr/share/man/man1/callipack.1.gz usr/share/man/man1/callipack-cli.1.gz
    usr/${DOCDIR}/copyright usr/${DOCDIR}/changelog.gz)
  foreach(size IN LISTS ICON_SIZES)
    list(APPEND expected "usr/share/icons/hicolor/${size}x${size}/apps/${APP_ID}.png")
  endforeach()
  # Every plugin the build made, and every translation.
  file(GLOB plugins RELATIVE "${BUILD_DIR}" "${BUILD_DIR}/lib/callipack/plugins/*.so")
  file(GLOB translations RELATIVE "${BUILD_DIR}" "${BUILD_DIR}/share/callipack/translations/*.qm")
  if(NOT plugins)
    message(FATAL_ERROR "the build has no plugins in lib/callipack/plugins")
  endif()
  foreach(file IN LISTS plugins translations)
    list(APPEND expected "usr/${file}")
  endforeach()
  foreach(file IN LISTS expected)
    string(FIND "${listing}" " ./${file}\n" at)
    string(FIND "${listing}" " ./${file} -> " link)
    if(at EQUAL -1 AND link EQUAL -1)
      message(FATAL_ERROR "${deb} lacks /${file}:\n${listing}")
    endif()
  endforeach()
  string(REGEX MATCHALL "\\./usr/lib/callipack/plugins/[^\n ]+\\.so\n" packaged_plugins "${listing}")
  list(LENGTH packaged_plugins n_plugins)
  list(LENGTH plugins n_built)
  message(STATUS "${n_plugins} plugins packaged (${n_built} built)")

  # Unpacked elsewhere, the tree runs on its own: the executables' RUNPATH reaches usr/lib, and
  # the registry finds usr/lib/callipack/plugins from usr/bin.
  set(root "${WORK_DIR}/root")
  execute_process(COMMAND "${dpkg_deb}" --extract "${deb}" "${root}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb --extract ${deb} failed")
  endif()
  # The installed tree as AppStream sees it: the metainfo with its desktop entry and icon.
  need_program(appstreamcli appstreamcli appstream)
  execute_process(COMMAND "${appstreamcli}" validate-tree --no-net --strict "${root}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "appstreamcli validate-tree of the unpacked package (${rc}):\n${out}")
  endif()
  foreach(exe callipack callipack-cli)
    execute_process(COMMAND "${readelf}" -d "${root}/usr/bin/${exe}" OUTPUT_VARIABLE dyn)
    if(NOT dyn MATCHES "(RUNPATH|RPATH)[^\n]*\\[\\$ORIGIN/\\.\\./lib\\]")
      message(FATAL_ERROR "/usr/bin/${exe}: no RUNPATH $ORIGIN/../lib:\n${dyn}")
    endif()
  endforeach()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env CALLIPACK_PLUGIN_PATH= LD_LIBRARY_PATH=
                          XDG_DATA_HOME=${WORK_DIR}/no-user-data
                          "${root}/usr/bin/callipack-cli" plugins --json
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the packaged callipack-cli plugins failed (${rc}): ${err}")
  endif()
  foreach(file IN LISTS plugins)
    string(FIND "${out}" "\"path\": \"${root}/usr/${file}\"" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the packaged callipack-cli did not find /usr/${file}:\n${out}")
    endif()
  endforeach()
  if(out MATCHES "\"status\": \"error\"")
    message(FATAL_ERROR "a packaged plugin did not load:\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env CALLIPACK_PLUGIN_PATH= LD_LIBRARY_PATH=
                          "${root}/usr/bin/callipack-cli" render
                          "${root}/usr/share/callipack/samples/sample.callipack"
                          --out "${WORK_DIR}/sample.svg"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/sample.svg")
    message(FATAL_ERROR "the packaged callipack-cli render failed (${rc}): ${err}")
  endif()
  foreach(size IN LISTS ICON_SIZES)
    png_size("${root}/usr/share/icons/hicolor/${size}x${size}/apps/${APP_ID}.png" got)
    if(NOT got STREQUAL "${size}x${size}")
      message(FATAL_ERROR "the ${size}x${size} icon is ${got}")
    endif()
  endforeach()
  file(REMOVE_RECURSE "${WORK_DIR}")

else()
  message(FATAL_ERROR "check_packaging.cmake: unknown CHECK '${CHECK}'")
endif()
