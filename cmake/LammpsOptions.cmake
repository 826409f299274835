# LAMMPS build options shared by the stock LAMMPS (tools/build-lammps.sh, `cmake -C`) and
# the build with WETGRAN compiled in (cmake/WetgranCompiledIn.cmake): the plugin must be
# loaded into a LAMMPS built like the one it was tested against.
set(CMAKE_BUILD_TYPE Release CACHE STRING "")
set(BUILD_SHARED_LIBS ON CACHE BOOL "")
set(BUILD_MPI ON CACHE BOOL "")
set(BUILD_OMP ON CACHE BOOL "")
set(PKG_OPENMP ON CACHE BOOL "")
set(PKG_GRANULAR ON CACHE BOOL "")
set(PKG_PLUGIN ON CACHE BOOL "")
set(PKG_EXTRA-FIX ON CACHE BOOL "")
set(WITH_JPEG OFF CACHE BOOL "")
set(WITH_PNG OFF CACHE BOOL "")
set(WITH_FFMPEG OFF CACHE BOOL "")
set(LAMMPS_MACHINE "" CACHE STRING "")
