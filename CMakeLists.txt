cmake_minimum_required(VERSION 3.25)
# Parallel work: read CONTRIBUTING.md (own build dir, commit only your own paths with `git commit -- <paths>`).
project(NorthSeek VERSION 0.1.0 DESCRIPTION "North finding with a MEMS gyroscope on a turntable" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(NORTHSEEK_WERROR "Treat compiler warnings as errors" ON)
option(NORTHSEEK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(NORTHSEEK_BUILD_TESTS "Build the test suites" ON)
option(NORTHSEEK_BUILD_BENCH "Build northseek-bench" ON)
option(NORTHSEEK_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets PrintSupport SerialPort Svg Test LinguistTools)
# QCustomPlot after Qt (its config looks Qt up); no version argument, it ships no version file.
find_package(QCustomPlotQt6 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
qt_standard_project_setup()

include(NorthSeekWarnings)
include(NorthSeekVersion)
include(NorthSeekTesting)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(resources)
add_subdirectory(app)

if(NORTHSEEK_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
