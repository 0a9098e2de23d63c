# Packaging: what `cmake --install` puts where, and the Debian package CPack builds from it.
#
#   bin/softcpm, bin/softcpm-cli, bin/softcpm-hil      RUNPATH $ORIGIN/../lib/softcpm
#   lib/softcpm/libqwt.so.6.3*                         Qwt, bundled: Debian 12 has no Qwt for Qt 6
#   share/applications/softcpm.desktop
#   share/icons/hicolor/scalable/apps/softcpm.svg
#   share/doc/softcpm/                                 README, licence, docs/*.md
#
# `cpack -G DEB` in the build directory writes softcpm_<version>_<arch>.deb; its Depends line
# is computed by dpkg-shlibdeps from the installed binaries, with the bundled Qwt found as a
# private library. docs/packaging.md has the steps.

# Private to SoftCPM, so not the multiarch lib/<triplet> of GNUInstallDirs.
set(SOFTCPM_PRIVATE_LIBDIR "lib/softcpm")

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

# --- documentation ----------------------------------------------------------------------------
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/LICENSE"
        DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/softcpm")
file(GLOB _softcpm_docs "${PROJECT_SOURCE_DIR}/docs/*.md")
install(FILES ${_softcpm_docs} DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/softcpm")

# --- CPack: Debian package --------------------------------------------------------------------
set(CPACK_PACKAGE_NAME "softcpm")
set(CPACK_PACKAGE_VENDOR "SoftCPM team")
set(CPACK_PACKAGE_CONTACT "SoftCPM team")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "SoftCPM runs continuous passive motion therapy on a one-joint rehabilitation machine driven "
  "by two antagonistic pneumatic artificial muscles: the adaptive self-tuning fuzzy controller "
  "at 1 kHz against a DAQ card, a Modbus TCP device or a simulated joint, live plots, patient "
  "records and session logs.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries: the debug info stays in the build tree
set(CPACK_DEBIAN_PACKAGE_NAME "softcpm")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "SoftCPM team")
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
