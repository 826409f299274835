# Builds LAMMPS from LAMMPS_SOURCE_DIR with the WETGRAN package added, the way LAMMPS adds
# its own packages: the package folder's styles are registered, its sources join the
# `lammps` target and the style headers are generated again. No source is copied.
# The result: build/lmp and build/liblammps.so.

# the OpenMP options came to LammpsOptions.cmake after build folders had been configured
# with them off: those take the file's value, not the one cached before
unset(BUILD_OMP CACHE)
unset(PKG_OPENMP CACHE)
include(${CMAKE_CURRENT_LIST_DIR}/LammpsOptions.cmake)
# the unit tests run rigid bodies against grains (fix rigid: the effective mass of the
# damping); the plugin uses no RIGID code, and the stock LAMMPS it loads into needs none
set(PKG_RIGID ON CACHE BOOL "" FORCE)

get_filename_component(_lammps_cmake_dir ${LAMMPS_SOURCE_DIR}/../cmake ABSOLUTE)
# EXCLUDE_FROM_ALL leaves out LAMMPS' own install rules (its lmp, liblammps, headers and
# potentials would clash with a stock LAMMPS; cmake/WetgranInstall.cmake installs lmp_wetgran
# and its liblammps instead); the default prefix stays CMake's /usr/local, not LAMMPS' ~/.local
set(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT FALSE)
add_subdirectory(${_lammps_cmake_dir} ${CMAKE_BINARY_DIR}/lammps EXCLUDE_FROM_ALL)
# build/lmp is built by default as before (the tests run it)
add_custom_target(wetgran_lmp ALL)
add_dependencies(wetgran_lmp lmp)

RegisterStyles(${WETGRAN_PACKAGE_DIR})
RegisterPackages(${WETGRAN_PACKAGE_DIR})
target_sources(lammps PRIVATE ${WETGRAN_SOURCES})
# pair wetgran/omp where this LAMMPS has the OPENMP package (LammpsOptions.cmake)
if(PKG_OPENMP)
  RegisterStyles(${WETGRAN_OPENMP_DIR})
  target_sources(lammps PRIVATE ${WETGRAN_OPENMP_SOURCES})
  target_include_directories(lammps PRIVATE ${WETGRAN_OPENMP_DIR})
  list(APPEND WETGRAN_SOURCES ${WETGRAN_OPENMP_SOURCES})
endif()
target_compile_definitions(lammps PRIVATE ${WETGRAN_DEFINITIONS})
target_link_libraries(lammps PRIVATE Eigen3::Eigen)
# the package headers name the style headers as <package folder>/<file>
target_include_directories(lammps PRIVATE ${WETGRAN_PACKAGE_DIR} ${WETGRAN_PACKAGE_DIR}/..)
GenerateStyleHeaders(${CMAKE_BINARY_DIR}/lammps/styles)
GeneratePackagesHeaders(${CMAKE_BINARY_DIR}/lammps/styles)

if(WETGRAN_SANITIZE)
  # only the WETGRAN sources of the `lammps` target (source properties live in the directory
  # that made the target); liblammps and everything linking it (lmp, the unit tests) link
  # the sanitizer runtimes
  set_source_files_properties(${WETGRAN_SOURCES} TARGET_DIRECTORY lammps PROPERTIES
    COMPILE_OPTIONS "${WETGRAN_SANITIZE_OPTIONS};-g")
  target_link_options(lammps PUBLIC ${WETGRAN_SANITIZE_OPTIONS})
endif()

set_target_properties(lmp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set_target_properties(lammps PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
