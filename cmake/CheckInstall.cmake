# Run by the test_install ctest: installs the build tree into a fresh prefix and checks that
# the installed tree is complete and runs on its own (bundled Qwt found through RUNPATH).
#   cmake -DBUILD_DIR=<build> -DPREFIX=<empty dir> -P CheckInstall.cmake

if(NOT BUILD_DIR OR NOT PREFIX)
  message(FATAL_ERROR "usage: cmake -DBUILD_DIR=<build> -DPREFIX=<dir> -P CheckInstall.cmake")
endif()
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()

set(missing "")
foreach(path IN ITEMS
    bin/softcpm bin/softcpm-cli bin/softcpm-hil
    share/applications/softcpm.desktop share/metainfo/org.softcpm.softcpm.metainfo.xml
    share/icons/hicolor/scalable/apps/softcpm.svg
    share/doc/softcpm/README.md share/doc/softcpm/copyright
    share/doc/softcpm/changelog.gz share/doc/softcpm/docs/packaging.md
    share/doc/softcpm/docs/screenshots/session-running.png
    share/man/man1/softcpm.1.gz share/man/man1/softcpm-cli.1.gz share/man/man1/softcpm-hil.1.gz)
  if(NOT EXISTS "${PREFIX}/${path}")
    list(APPEND missing "${path}")
  endif()
endforeach()
file(GLOB qwt "${PREFIX}/lib/*/softcpm/libqwt*.so.*" "${PREFIX}/lib/softcpm/libqwt*.so.*")
if(NOT qwt)
  list(APPEND missing "lib/<triplet>/softcpm/libqwt*.so.*")
endif()
if(missing)
  message(FATAL_ERROR "missing from the installed tree: ${missing}")
endif()

file(READ "${PREFIX}/share/applications/softcpm.desktop" desktop)
foreach(line IN ITEMS "Exec=softcpm" "Icon=softcpm" "Categories=MedicalSoftware;Science;Qt;")
  string(FIND "${desktop}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "softcpm.desktop lacks '${line}'")
  endif()
endforeach()

# The installed CLI runs without the build tree's paths and without LD_LIBRARY_PATH, and its
# Qwt is the bundled one.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
                        "${PREFIX}/bin/softcpm-cli" --help
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed softcpm-cli --help failed (${rc}):\n${out}\n${err}")
endif()
string(FIND "${out}${err}" "softcpm-cli" at)
if(at EQUAL -1)
  message(FATAL_ERROR "softcpm-cli --help printed no usage:\n${out}\n${err}")
endif()
execute_process(COMMAND ldd "${PREFIX}/bin/softcpm-cli" OUTPUT_VARIABLE ldd_out)
string(REGEX MATCH "libqwt[^\n]*=> ([^ \n]*)" qwt_line "${ldd_out}")
if(NOT CMAKE_MATCH_1 MATCHES "^${PREFIX}/bin/../lib/([^/]+/)?softcpm/|^${PREFIX}/lib/([^/]+/)?softcpm/")
  message(FATAL_ERROR "installed softcpm-cli does not load the bundled Qwt:\n${ldd_out}")
endif()
message(STATUS "installed tree in ${PREFIX} is complete; softcpm-cli runs with ${CMAKE_MATCH_1}")
