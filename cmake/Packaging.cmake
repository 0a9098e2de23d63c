# Packaging: what `cmake --install` puts where, and the Debian package CPack builds from it.
#
#   bin/softcpm, bin/softcpm-cli, bin/softcpm-hil      RUNPATH $ORIGIN/../lib/<triplet>/softcpm
#   lib/<triplet>/softcpm/libqwt.so.6.3*               Qwt, bundled: Debian 12 has no Qwt for Qt 6
#   share/applications/softcpm.desktop
#   share/metainfo/org.softcpm.softcpm.metainfo.xml    AppStream: what software centres show
#   share/icons/hicolor/scalable/apps/softcpm.svg
#   share/man/man1/softcpm*.1.gz                       generated from --help by help2man
#   share/doc/softcpm/                                 README, copyright (DEP-5), changelog.gz
#   share/doc/softcpm/docs/                            docs/*.md with their screenshots and plots
#
# `cpack -G DEB` in the build directory writes softcpm_<version>_<arch>.deb; its Depends line
# is computed by dpkg-shlibdeps from the installed binaries, with the bundled Qwt found as a
# private library. scripts/check-package.sh builds it and runs lintian, desktop-file-validate
# and appstreamcli on it. docs/packaging.md has the steps.

# Private to SoftCPM: a folder of its own under the multiarch library folder (Debian's place
# for private libraries; no ldconfig, which only looks at lib/ and lib/<triplet>/ themselves).
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(SOFTCPM_PRIVATE_LIBDIR "lib/${CMAKE_LIBRARY_ARCHITECTURE}/softcpm")
else()
  set(SOFTCPM_PRIVATE_LIBDIR "lib/softcpm")
endif()
set(SOFTCPM_PACKAGE_MAINTAINER "SoftCPM maintainers <maintainers@softcpm.example.org>"
    CACHE STRING "Maintainer of the Debian package: a name and an e-mail address")

# --- the executables find the bundled Qwt next to them, wherever the tree is installed -------
foreach(_softcpm_exe IN ITEMS softcpm softcpm-cli softcpm-hil)
  if(TARGET ${_softcpm_exe})
    set_target_properties(${_softcpm_exe} PROPERTIES INSTALL_RPATH "$ORIGIN/../${SOFTCPM_PRIVATE_LIBDIR}")
  endif()
endforeach()

# --- bundled Qwt: the real file and its SONAME link, unless Qwt comes from the system --------
if(Qwt_LIBRARY AND NOT Qwt_LIBRARY MATCHES "^/usr/")
  get_filename_component(_softcpm_qwt_real "${Qwt_LIBRARY}" REALPATH)
  get_filename_component(_softcpm_qwt_dir "${_softcpm_qwt_real}" DIRECTORY)
  file(GLOB _softcpm_qwt_files "${_softcpm_qwt_dir}/libqwt*.so.*")
  # Symlinks are installed as symlinks, so the real file is copied once.
  install(FILES ${_softcpm_qwt_files} DESTINATION "${SOFTCPM_PRIVATE_LIBDIR}")
  set(SOFTCPM_BUNDLED_QWT_DIR "${_softcpm_qwt_dir}")
endif()

# --- stripped like Debian's dh_strip: also without the compiler's .comment section -----------
# Runs after the executables and Qwt are installed (CMP0082: in the order of the CMake files),
# and only when stripping (cpack, `cmake --install --strip`).
string(CONFIGURE [[
  if(CMAKE_INSTALL_DO_STRIP)
    file(GLOB _softcpm_elf_files
      "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/bin/softcpm*"
      "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/@SOFTCPM_PRIVATE_LIBDIR@/libqwt*.so.*.*")
    foreach(_softcpm_elf IN LISTS _softcpm_elf_files)
      if(NOT IS_SYMLINK "${_softcpm_elf}")
        execute_process(COMMAND "@CMAKE_OBJCOPY@" --remove-section=.comment "${_softcpm_elf}"
                        COMMAND_ERROR_IS_FATAL ANY)
      endif()
    endforeach()
  endif()
]] _softcpm_remove_comment @ONLY)
install(CODE "${_softcpm_remove_comment}")

# --- documentation: the docs with their images, copyright, changelog --------------------------
# No separate LICENSE: Debian wants the licences in copyright only (lintian extra-license-file).
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/cmake/debian/copyright"
        DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/softcpm")
# The documents with the screenshots and plots they show, laid out as in the repository, so
# that every link of README.md and docs/*.md resolves.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/softcpm/docs"
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
# Debian's changelog of a native package: changelog.gz, compressed without a time stamp.
set(_softcpm_changelog "${CMAKE_BINARY_DIR}/package/changelog")
configure_file("${PROJECT_SOURCE_DIR}/cmake/debian/changelog" "${_softcpm_changelog}" COPYONLY)
add_custom_command(OUTPUT "${_softcpm_changelog}.gz"
  COMMAND gzip -9nf "${_softcpm_changelog}" -c > "${_softcpm_changelog}.gz"
  DEPENDS "${_softcpm_changelog}" VERBATIM)
add_custom_target(softcpm_changelog ALL DEPENDS "${_softcpm_changelog}.gz")
install(FILES "${_softcpm_changelog}.gz" DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/softcpm")

# --- man pages from --help and --version (help2man, Debian package help2man) ------------------
find_program(SOFTCPM_HELP2MAN help2man)
if(SOFTCPM_HELP2MAN AND SOFTCPM_WITH_QT)
  # help2man reads stdout only (the GUI warns on stderr about XDG_RUNTIME_DIR). The GUI's
  # --help needs a QApplication (offscreen) and names its default files under the home folder:
  # HOME=~ makes the page say ~/.local/share/... instead of the builder's home.
  set(_softcpm_man_dir "${CMAKE_BINARY_DIR}/package/man")
  file(MAKE_DIRECTORY "${_softcpm_man_dir}")
  set(_softcpm_man_pages "")
  foreach(_softcpm_prog_name IN ITEMS
      "softcpm|CPM rehabilitation control station (GUI)"
      "softcpm-cli|run, record and export CPM sessions from the command line"
      "softcpm-hil|the simulated PAM joint as a Modbus TCP device")
    string(REPLACE "|" ";" _softcpm_pair "${_softcpm_prog_name}")
    list(GET _softcpm_pair 0 _softcpm_prog)
    list(GET _softcpm_pair 1 _softcpm_name)
    set(_softcpm_page "${_softcpm_man_dir}/${_softcpm_prog}.1")
    set(_softcpm_include_step "")
    set(_softcpm_include_option "")
    if(_softcpm_prog STREQUAL "softcpm-cli")
      # Its usage is laid out in columns: kept as printed (cmake/HelpAsManSection.cmake).
      set(_softcpm_include "${_softcpm_man_dir}/${_softcpm_prog}.h2m")
      set(_softcpm_include_step COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:${_softcpm_prog}>"
          "-DOUTPUT=${_softcpm_include}" -P "${PROJECT_SOURCE_DIR}/cmake/HelpAsManSection.cmake")
      set(_softcpm_include_option "--include=${_softcpm_include}")
    endif()
    add_custom_command(OUTPUT "${_softcpm_page}.gz"
      ${_softcpm_include_step}
      COMMAND "${CMAKE_COMMAND}" -E env QT_QPA_PLATFORM=offscreen HOME=~ --unset=XDG_DATA_HOME
              --unset=XDG_CONFIG_HOME
              "${SOFTCPM_HELP2MAN}" --no-info ${_softcpm_include_option}
              "--name=${_softcpm_name}" "--output=${_softcpm_page}" "$<TARGET_FILE:${_softcpm_prog}>"
      COMMAND gzip -9nf "${_softcpm_page}"
      DEPENDS ${_softcpm_prog} "${PROJECT_SOURCE_DIR}/cmake/HelpAsManSection.cmake"
      WORKING_DIRECTORY "${_softcpm_man_dir}" VERBATIM)
    list(APPEND _softcpm_man_pages "${_softcpm_page}.gz")
  endforeach()
  add_custom_target(softcpm_man_pages ALL DEPENDS ${_softcpm_man_pages})
  install(FILES ${_softcpm_man_pages} DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
else()
  message(STATUS "help2man not found: no man pages (Debian: apt-get install help2man)")
endif()

# --- CPack: Debian package --------------------------------------------------------------------
set(CPACK_PACKAGE_NAME "softcpm")
set(CPACK_PACKAGE_VENDOR "SoftCPM team")
set(CPACK_PACKAGE_CONTACT "${SOFTCPM_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Lines of at most 80 columns (CPack indents each by one space); "." is an empty line.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "SoftCPM runs continuous passive motion (CPM) therapy on a one-joint\n"
  "rehabilitation machine driven by two antagonistic pneumatic artificial\n"
  "muscles. An adaptive self-tuning fuzzy controller runs at 1 kHz against a\n"
  "Comedi DAQ card, a Modbus TCP device or a simulated joint, under a safety\n"
  "supervisor that ends every fault in a safe state.\n"
  ".\n"
  "The station plots angle, tracking error and muscle pressures live, keeps\n"
  "patients, prescriptions, sessions and their 1 kHz logs in SQLite or\n"
  "PostgreSQL with users, roles and an audit trail, and exports CSV, JSON and\n"
  "PDF reports. It includes softcpm-cli for scripted sessions, evaluation and\n"
  "commissioning, and softcpm-hil, the simulated joint as a Modbus TCP device.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries: the debug info stays in the build tree
set(CPACK_DEBIAN_PACKAGE_NAME "softcpm")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${SOFTCPM_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps must find the bundled Qwt to read its own dependencies; it belongs to this
# package, so it adds no Depends entry of its own. (One directory: CMake 3.25 joins several
# wrongly.)
if(SOFTCPM_BUNDLED_QWT_DIR)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${SOFTCPM_BUNDLED_QWT_DIR}")
endif()
# Loaded at run time as plugins, so dpkg-shlibdeps cannot see them: the X11/Wayland platform
# plugins and the SQLite driver of the records.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libqt6sql6-sqlite")
# Qt's own German and Chinese texts (standard dialog buttons); the program works without them.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, libqt6sql6-psql")
include(CPack)
