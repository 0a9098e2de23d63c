cmake_minimum_required(VERSION 3.25)
project(SoftCPM VERSION 0.1.0 DESCRIPTION "Control station for PAM-driven CPM rehabilitation machines"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(SOFTCPM_BUILD_TESTS "Build unit, closed-loop and GUI tests" ON)
option(SOFTCPM_BUILD_BENCHMARKS "Build the Google Benchmark executable" ON)
option(SOFTCPM_WITH_QT "Build the Qt parts (ui, app, translations); OFF builds core, sim, devices and their tests only" ON)
option(SOFTCPM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
include(cmake/Hardening.cmake)

# The fuzz build (its own build folder, scripts/fuzz.sh): everything instrumented for
# libFuzzer's coverage, AddressSanitizer and UBSan (which stops at the first report).
if(SOFTCPM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOFTCPM_FUZZ needs clang (CXX=clang++ cmake -DSOFTCPM_FUZZ=ON ...)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(SOFTCPM_WITH_QT)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg Sql Network LinguistTools Test)
  find_package(Qwt 6.2 REQUIRED)
  qt_standard_project_setup()
endif()

include(GNUInstallDirs)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(devices)
if(SOFTCPM_WITH_QT)
  add_subdirectory(ui)
  add_subdirectory(translations)
  add_subdirectory(app)
endif()

if(SOFTCPM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/Packaging.cmake)
