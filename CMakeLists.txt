cmake_minimum_required(VERSION 3.25)
project(ancat VERSION 0.1.0 DESCRIPTION "Pantograph-catenary dynamic interaction simulator" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static modules also go into the Python extension
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ANCAT_WERROR "Treat compiler warnings as errors" OFF)
option(ANCAT_SANITIZE "Instrument with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANCAT_BUILD_BENCH "Build the benchmarks" ON)
option(ANCAT_BUILD_APPS "Build the ancat command-line program" ON)
option(ANCAT_FUZZ "Build the libFuzzer harnesses (clang; the fuzz preset) instead of the tests" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(LAPACK REQUIRED)
find_package(spectra REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

# Warning and sanitizer flags shared by every ancat target.
add_library(ancat_build_flags INTERFACE)
target_compile_options(ancat_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                   -Wno-sign-conversion
                                                   # GCC 12 false positives in std::string (GCC bug 105329)
                                                   $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(ANCAT_WERROR)
  target_compile_options(ancat_build_flags INTERFACE -Werror)
endif()
if(ANCAT_SANITIZE)
  target_compile_options(ancat_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(ancat_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(ANCAT_FUZZ)
  # Coverage for libFuzzer on every ancat target, with the sanitizers that turn bugs into findings.
  target_compile_options(ancat_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                     -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ancat_build_flags INTERFACE -fsanitize=address,undefined)
endif()

enable_testing()
include(GoogleTest)
include(cmake/AncatModule.cmake)

configure_file(src/ancat/core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/ancat/core/version.hpp @ONLY)

add_subdirectory(src/ancat)
if(ANCAT_BUILD_APPS)
  add_subdirectory(apps/ancat)
  add_subdirectory(python)  # the Python package (pybind11, /usr/bin/python3)
endif()
if(ANCAT_FUZZ)
  add_subdirectory(tests/fuzz)  # the harnesses only (make fuzz)
else()
  add_subdirectory(tests)
endif()
if(ANCAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
