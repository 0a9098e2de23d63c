find_package(GTest REQUIRED)

# softcpm_add_test(NAME [SERIAL] SOURCES... LIBS ...): one GoogleTest executable, registered
# with CTest. SERIAL: its tests run alone (real-time loops that a parallel build of the other
# tests would starve on a 2-core machine).
function(softcpm_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" RUN_SERIAL ${serial})
endfunction()
include(GoogleTest)

# --- core -------------------------------------------------------------------------------
softcpm_add_test(test_trajectory SOURCES test_trajectory.cpp LIBS softcpm_core)
softcpm_add_test(test_metrics SOURCES test_metrics.cpp LIBS softcpm_core)

# --- sim --------------------------------------------------------------------------------
softcpm_add_test(test_plant SOURCES test_plant.cpp LIBS softcpm_sim)

# --- fuzzy inference against fuzzylite (GPL-3: test-only) ---------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
add_library(softcpm_test_fuzzylite STATIC FuzzyliteReference.h FuzzyliteReference.cpp)
target_link_libraries(softcpm_test_fuzzylite PUBLIC softcpm_core PkgConfig::FUZZYLITE)
target_include_directories(softcpm_test_fuzzylite PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
softcpm_add_test(test_fuzzy SOURCES test_fuzzy.cpp LIBS softcpm_test_fuzzylite)

# --- controllers --------------------------------------------------------------------------
softcpm_add_test(test_controllers SOURCES test_controllers.cpp AllocationCounter.cpp
  LIBS softcpm_core)

# --- closed loop: core against sim ------------------------------------------------------
if(SOFTCPM_WITH_QT)
  softcpm_add_test(test_closed_loop SOURCES test_closed_loop.cpp LIBS softcpm_app)
  softcpm_add_test(test_evaluation SOURCES test_evaluation.cpp LIBS softcpm_app)
  target_compile_definitions(test_evaluation PRIVATE SOFTCPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_evaluation softcpm-cli)
  softcpm_add_test(test_family_identification SOURCES test_family_identification.cpp
    LIBS softcpm_app)
  target_compile_definitions(test_family_identification PRIVATE
    SOFTCPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # --- softcpm-cli end to end ------------------------------------------------------------
  softcpm_add_test(test_cli SERIAL SOURCES test_cli.cpp LIBS)
  target_compile_definitions(test_cli PRIVATE SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>"
    SOFTCPM_EXPECTED_VERSION="${PROJECT_VERSION}")
  add_dependencies(test_cli softcpm-cli)
endif()

# --- session engine (issue 3) --------------------------------------------------------------
softcpm_add_test(test_supervisor SOURCES test_supervisor.cpp AllocationCounter.cpp LIBS softcpm_core)
softcpm_add_test(test_session SOURCES test_session.cpp AllocationCounter.cpp LIBS softcpm_core)
softcpm_add_test(test_comedi SOURCES test_comedi.cpp LIBS softcpm_devices)
softcpm_add_test(test_calibration SOURCES test_calibration.cpp LIBS softcpm_devices)
# The engine against the simulated joint needs no Qt: it is built without SOFTCPM_WITH_QT too.
softcpm_add_test(test_engine SERIAL SOURCES test_engine.cpp AllocationCounter.cpp
  LIBS softcpm_devices)
if(SOFTCPM_WITH_QT)
  softcpm_add_test(test_device_config SOURCES test_device_config.cpp LIBS softcpm_app)
  softcpm_add_test(test_json_input SOURCES test_json_input.cpp LIBS softcpm_app)
  target_compile_definitions(test_json_input PRIVATE SOFTCPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_json_input softcpm-cli)
  softcpm_add_test(test_not_following SOURCES test_not_following.cpp LIBS softcpm_app)
  target_compile_definitions(test_not_following PRIVATE SOFTCPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  softcpm_add_test(test_modbus SERIAL SOURCES test_modbus.cpp AllocationCounter.cpp LIBS softcpm_app)
  target_compile_definitions(test_modbus PRIVATE SOFTCPM_HIL_PATH="$<TARGET_FILE:softcpm-hil>")
  add_dependencies(test_modbus softcpm-hil)
  target_compile_definitions(test_cli PRIVATE SOFTCPM_HIL_PATH="$<TARGET_FILE:softcpm-hil>"
    SOFTCPM_GUI_PATH="$<TARGET_FILE:softcpm>")
  add_dependencies(test_cli softcpm-hil softcpm)
  # softcpm-hil's dynamic section names QtCore but no GUI, SQL or Qwt library (issue 10).
  add_test(NAME HilLinksNoGuiOrRecordsLibrary
    COMMAND sh -c "readelf -d \"$1\" | grep -q 'Qt6Core' && ! readelf -d \"$1\" | grep -E 'Qt6(Gui|Widgets|Sql|Svg|Network)|qwt'"
      sh $<TARGET_FILE:softcpm-hil>)
endif()

# --- Modbus against an independent implementation: Debian's python3-pymodbus ----------------
# Python scripts run by ctest; exit 77 (skipped) where pymodbus is missing on a developer
# machine, a failure in CI (.ci/run sets SOFTCPM_REQUIRE_PYMODBUS=1). Debian's pymodbus is
# installed for /usr/bin/python3, so that interpreter comes first.
find_program(SOFTCPM_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SOFTCPM_SYSTEM_PYTHON3 NAMES python3)
if(SOFTCPM_WITH_QT AND SOFTCPM_SYSTEM_PYTHON3)
  # softcpm_add_python_test(NAME SCRIPT ARGS...): serial, since the scripts time replies.
  function(softcpm_add_python_test name script)
    add_test(NAME ${name}
      COMMAND ${SOFTCPM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 120
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endfunction()
  softcpm_add_python_test(Pymodbus.HilConformance hil_modbus_conformance.py
    $<TARGET_FILE:softcpm-hil>)
endif()

# --- benchmarks (run by scripts/run-benchmarks.sh, never as timed tests) ------------------
if(SOFTCPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(softcpm_bench bench/softcpm_bench.cpp)
  target_link_libraries(softcpm_bench PRIVATE softcpm_devices softcpm_test_fuzzylite benchmark::benchmark)
endif()

# --- lock-free sample ring ------------------------------------------------------------------
find_package(Threads REQUIRED)
softcpm_add_test(test_spsc_ring SOURCES test_spsc_ring.cpp LIBS softcpm_core)
target_link_libraries(test_spsc_ring PRIVATE Threads::Threads)

# --- GUI (offscreen) --------------------------------------------------------------------------
if(SOFTCPM_WITH_QT)
  add_executable(test_gui test_gui.cpp)
  target_link_libraries(test_gui PRIVATE softcpm_app softcpm_ui softcpm_devices Qt6::Test)
  add_test(NAME test_gui COMMAND test_gui)
  # RUN_SERIAL: a real-time session (the engine's own 1 kHz thread) and the inactivity timers.
  set_tests_properties(test_gui PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120
    RUN_SERIAL TRUE)
endif()

# --- records (issue 5) ------------------------------------------------------------------------
# PostgreSQL tests run against SOFTCPM_TEST_POSTGRES_URL (postgresql://USER@HOST:PORT/DB, the
# password in PGPASSWORD or PGPASSFILE), which .ci/run sets after it has started a local
# server; without it they are skipped.
if(SOFTCPM_WITH_QT)
  softcpm_add_test(test_records SOURCES test_records.cpp LIBS softcpm_records)
  # SERIAL: paced lock-step against the wall clock and the writer thread's lag (< 100 ms to
  # hand over an audit).
  softcpm_add_test(test_recorder SERIAL SOURCES test_recorder.cpp LIBS softcpm_app)
  # The one session runner of the GUI and the CLI, and the one device-spec parser (issue 10).
  softcpm_add_test(test_session_runner SOURCES test_session_runner.cpp LIBS softcpm_app)
  # Therapy plans (issue 11, item 5): the proposal rule and softcpm-cli plan.
  softcpm_add_test(test_plans SOURCES test_plans.cpp LIBS softcpm_records)
  target_compile_definitions(test_plans PRIVATE SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_plans softcpm-cli)
  softcpm_add_test(test_sample_schema SOURCES test_sample_schema.cpp LIBS softcpm_records)
  softcpm_add_test(test_sample_blocks SOURCES test_sample_blocks.cpp LIBS softcpm_records)
  softcpm_add_test(test_archive SOURCES test_archive.cpp LIBS softcpm_records)
  softcpm_add_test(test_export SOURCES test_export.cpp LIBS softcpm_app)
  target_compile_definitions(test_export PRIVATE SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_export softcpm-cli)
  # Private files, credentials, nothing created by a failing command (issue 13).
  softcpm_add_test(test_privacy SOURCES test_privacy.cpp LIBS softcpm_records)
  target_compile_definitions(test_privacy PRIVATE SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_privacy softcpm-cli)
  softcpm_add_test(test_loadtest SERIAL SOURCES test_loadtest.cpp LIBS softcpm_records)
  target_compile_definitions(test_loadtest PRIVATE SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_loadtest softcpm-cli)
  softcpm_add_test(test_crash SERIAL SOURCES test_crash.cpp LIBS softcpm_app)
  target_compile_definitions(test_crash PRIVATE SOFTCPM_CLI_PATH="$<TARGET_FILE:softcpm-cli>")
  add_dependencies(test_crash softcpm-cli)
endif()

# --- GUI (issue 4): Qt Test on the offscreen platform -------------------------------------------
# softcpm_add_qt_test(NAME [SERIAL] SOURCES... LIBS ...); SERIAL as for softcpm_add_test.
function(softcpm_add_qt_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
  add_test(NAME ${name} COMMAND ${name})
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300
    RUN_SERIAL ${serial})
endfunction()
if(SOFTCPM_WITH_QT)
  # SERIAL: real-time sessions of the session host and the calibration wizard's captures.
  softcpm_add_qt_test(test_gui_setup SERIAL SOURCES test_gui_setup.cpp LIBS softcpm_app)
  softcpm_add_qt_test(test_gui_engineer SERIAL SOURCES test_gui_engineer.cpp LIBS softcpm_app)
  softcpm_add_qt_test(test_gui_records SOURCES test_gui_records.cpp LIBS softcpm_app)
  # SERIAL: lock-step identifications and a recorded session on worker threads.
  softcpm_add_qt_test(test_gui_commissioning SERIAL SOURCES test_gui_commissioning.cpp
    LIBS softcpm_app)
  softcpm_add_qt_test(test_plots SOURCES test_plots.cpp LIBS softcpm_ui)
  softcpm_add_qt_test(test_report SOURCES test_report.cpp LIBS softcpm_ui)
  # Therapy plans in the GUI (issue 11, item 5): the setup page's proposal, a lock-step
  # session recording its step, the progress view and the PDF report.
  softcpm_add_qt_test(test_gui_plans SOURCES test_gui_plans.cpp LIBS softcpm_app)
endif()

if(SOFTCPM_BUILD_BENCHMARKS AND SOFTCPM_WITH_QT)
  add_executable(softcpm_records_bench bench/records_bench.cpp)
  target_link_libraries(softcpm_records_bench PRIVATE softcpm_app benchmark::benchmark)
  add_executable(softcpm_password_bench bench/password_bench.cpp)
  target_link_libraries(softcpm_password_bench PRIVATE softcpm_records benchmark::benchmark)
  add_executable(softcpm_plot_bench bench/plot_bench.cpp)
  target_link_libraries(softcpm_plot_bench PRIVATE softcpm_ui benchmark::benchmark)
endif()

# --- packaging (issue 4, part 6): the installed tree is complete and runs on its own ------------
if(SOFTCPM_WITH_QT)
  add_test(NAME test_install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckInstall.cmake)
  set_tests_properties(test_install PROPERTIES TIMEOUT 120)
endif()

# --- translations: every tr() string of ui/ and app/ translated in en, de and zh_TW ------------
if(SOFTCPM_WITH_QT)
  add_test(NAME test_translations_complete
    COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations_check
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTranslations.cmake)
endif()

# --- commissioning: identification (issue 9) ----------------------------------------------
softcpm_add_test(test_identification SOURCES test_identification.cpp LIBS softcpm_devices)
softcpm_add_test(test_tuning SOURCES test_tuning.cpp LIBS softcpm_devices)

# --- fuzz harnesses (issue 12, item 7): libFuzzer with SOFTCPM_FUZZ, else corpus replay ------
if(SOFTCPM_WITH_QT)
  add_subdirectory(fuzz)
endif()
