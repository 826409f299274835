# WETGRAN: wet granular materials for LAMMPS.
#
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=<lammps>/src [-DLAMMPS_BINARY_DIR=<stock build>]
#
# builds build/wetgranplugin.so (for `plugin load` into a LAMMPS of the same version) and,
# with WETGRAN_BUILD_LMP=ON (default), build/lmp: that LAMMPS with every WETGRAN style
# compiled in, from the same sources. tools/setup.sh does all of it on a fresh machine.
cmake_minimum_required(VERSION 3.20)
project(wetgran VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "The src/ folder of a LAMMPS source tree")
set(LAMMPS_BINARY_DIR "" CACHE PATH "A LAMMPS build without WETGRAN (lmp, liblammps) the tests load the plugin into")
option(WETGRAN_BUILD_LMP "Also build build/lmp: LAMMPS with WETGRAN compiled in" ON)
option(WETGRAN_TESTS "Build the test suite" ON)
# tools/sanitize.sh, doc/sanitizers.md: the WETGRAN sources (plugin and compiled in) and the
# unit tests get these flags; the LAMMPS sources stay as they are, but every binary holding
# WETGRAN code links the sanitizer runtimes
option(WETGRAN_SANITIZE "Build WETGRAN and its tests with AddressSanitizer + UBSan" OFF)
set(WETGRAN_SANITIZE_FLAGS
  "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  CACHE STRING "Compile and link flags of WETGRAN_SANITIZE=ON")
set(WETGRAN_SANITIZE_OPTIONS "")
if(WETGRAN_SANITIZE)
  separate_arguments(WETGRAN_SANITIZE_OPTIONS UNIX_COMMAND "${WETGRAN_SANITIZE_FLAGS}")
  message(STATUS "WETGRAN sanitizers: ${WETGRAN_SANITIZE_FLAGS} (WETGRAN sources and tests)")
endif()

if(NOT LAMMPS_SOURCE_DIR OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/version.h")
  message(FATAL_ERROR "Set LAMMPS_SOURCE_DIR to the src/ folder of a LAMMPS tree "
    "(tools/setup.sh fetches the pinned one), got '${LAMMPS_SOURCE_DIR}'")
endif()
get_filename_component(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _lammps_version REGEX "LAMMPS_VERSION")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" LAMMPS_VERSION_STRING "${_lammps_version}")
message(STATUS "WETGRAN against LAMMPS ${LAMMPS_VERSION_STRING} in ${LAMMPS_SOURCE_DIR}")

# Pair::atom2cut()/radii2cut() (neighbor multi with collection/interval) were removed after
# 22Jul2025; pair wetgran overrides them where they exist
file(STRINGS "${LAMMPS_SOURCE_DIR}/pair.h" _lammps_radii2cut REGEX "radii2cut")
set(WETGRAN_DEFINITIONS "")
if(_lammps_radii2cut)
  list(APPEND WETGRAN_DEFINITIONS WETGRAN_PAIR_HAS_RADII2CUT)
endif()

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS C CXX)

set(WETGRAN_PACKAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/PKG-WETGRAN)
file(GLOB WETGRAN_SOURCES CONFIGURE_DEPENDS ${WETGRAN_PACKAGE_DIR}/[^.]*.cpp)
file(GLOB WETGRAN_STYLE_HEADERS CONFIGURE_DEPENDS ${WETGRAN_PACKAGE_DIR}/pair_*.h
  ${WETGRAN_PACKAGE_DIR}/fix_*.h ${WETGRAN_PACKAGE_DIR}/compute_*.h)

set(WETGRAN_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)

# --- the plugin -------------------------------------------------------------
add_library(wetgranplugin MODULE ${WETGRAN_SOURCES} ${WETGRAN_PACKAGE_DIR}/plugin/wetgranplugin.cpp)
target_include_directories(wetgranplugin PRIVATE ${WETGRAN_PACKAGE_DIR} ${WETGRAN_GENERATED_DIR}
  ${LAMMPS_SOURCE_DIR})
target_compile_definitions(wetgranplugin PRIVATE LAMMPS_SMALLBIG ${WETGRAN_DEFINITIONS})
target_link_libraries(wetgranplugin PRIVATE MPI::MPI_CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(wetgranplugin PRIVATE Eigen3::Eigen)
set_target_properties(wetgranplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(WETGRAN_SANITIZE)
  target_compile_options(wetgranplugin PRIVATE ${WETGRAN_SANITIZE_OPTIONS} -g)
  target_link_options(wetgranplugin PRIVATE ${WETGRAN_SANITIZE_OPTIONS})
endif()

# --- pair wetgran/omp in the plugin ---------------------------------------------
# src/PKG-WETGRAN/OPENMP needs the OPENMP package of the LAMMPS the plugin is loaded into
# (its ThrOMP and FixOMP): on where the stock build (LAMMPS_BINARY_DIR) has it
set(_stock_openmp OFF)
if(LAMMPS_BINARY_DIR AND EXISTS "${LAMMPS_BINARY_DIR}/CMakeCache.txt")
  file(STRINGS "${LAMMPS_BINARY_DIR}/CMakeCache.txt" _stock_openmp_line REGEX "^PKG_OPENMP:BOOL=")
  if(_stock_openmp_line MATCHES "=(ON|on|TRUE|true|1)$")
    set(_stock_openmp ON)
  endif()
endif()
option(WETGRAN_PLUGIN_OPENMP
  "Put pair wetgran/omp into the plugin (the LAMMPS it is loaded into needs the OPENMP package)"
  ${_stock_openmp})
set(WETGRAN_OPENMP_DIR ${WETGRAN_PACKAGE_DIR}/OPENMP)
file(GLOB WETGRAN_OPENMP_SOURCES CONFIGURE_DEPENDS ${WETGRAN_OPENMP_DIR}/[^.]*.cpp)
file(GLOB WETGRAN_OPENMP_STYLE_HEADERS CONFIGURE_DEPENDS ${WETGRAN_OPENMP_DIR}/pair_*.h)
if(WETGRAN_PLUGIN_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_sources(wetgranplugin PRIVATE ${WETGRAN_OPENMP_SOURCES})
  target_include_directories(wetgranplugin PRIVATE ${WETGRAN_OPENMP_DIR} ${LAMMPS_SOURCE_DIR}/OPENMP)
  target_compile_definitions(wetgranplugin PRIVATE WETGRAN_PLUGIN_OPENMP)
  target_link_libraries(wetgranplugin PRIVATE OpenMP::OpenMP_CXX)
endif()
message(STATUS "WETGRAN plugin: pair wetgran/omp ${WETGRAN_PLUGIN_OPENMP}")

# the style list of the plugin: the styles of the package, and pair wetgran/omp where built
set(_plugin_style_headers ${WETGRAN_STYLE_HEADERS})
if(WETGRAN_PLUGIN_OPENMP)
  list(APPEND _plugin_style_headers ${WETGRAN_OPENMP_STYLE_HEADERS})
endif()
set(_style_includes "")
foreach(_header ${_plugin_style_headers})
  get_filename_component(_name ${_header} NAME)
  string(APPEND _style_includes "#include \"${_name}\"\n")
endforeach()
file(WRITE ${WETGRAN_GENERATED_DIR}/wetgran_style_headers.h.tmp "${_style_includes}")
file(COPY_FILE ${WETGRAN_GENERATED_DIR}/wetgran_style_headers.h.tmp
  ${WETGRAN_GENERATED_DIR}/wetgran_style_headers.h ONLY_IF_DIFFERENT)

# --- LAMMPS with WETGRAN compiled in ------------------------------------------
if(WETGRAN_BUILD_LMP)
  include(cmake/WetgranCompiledIn.cmake)
endif()

# cmake --install, cpack -G DEB (README.md, Install)
include(cmake/WetgranInstall.cmake)

if(WETGRAN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
