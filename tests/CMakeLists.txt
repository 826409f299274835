# WETGRAN test suite (ctest). C++ unit tests drive LAMMPS through its library interface
# (the build with WETGRAN compiled in); example regression tests run examples/*/in.* with
# build/lmp and, through `plugin load`, with the stock LAMMPS.
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)

# Open MPI refuses to run as root unless told; only the tests get this permission
set(WETGRAN_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_btl_vader_single_copy_mechanism=none)

if(NOT WETGRAN_BUILD_LMP)
  message(FATAL_ERROR "The test suite needs WETGRAN_BUILD_LMP=ON (the unit tests link the "
    "LAMMPS library with WETGRAN compiled in)")
endif()

file(GLOB WETGRAN_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(wetgran_unit_tests unit/main.cpp unit/wetgran_fixture.cpp ${WETGRAN_UNIT_TESTS})
target_include_directories(wetgran_unit_tests PRIVATE ${LAMMPS_SOURCE_DIR} ${WETGRAN_PACKAGE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/unit)
# test_omp.cpp: pair wetgran/omp exists exactly where the compiled-in LAMMPS has OPENMP
if(PKG_OPENMP)
  set(_wetgran_test_openmp 1)
else()
  set(_wetgran_test_openmp 0)
endif()
target_compile_definitions(wetgran_unit_tests PRIVATE LAMMPS_SMALLBIG ${WETGRAN_DEFINITIONS}
  WETGRAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" WETGRAN_LAMMPS_OPENMP=${_wetgran_test_openmp})
target_link_libraries(wetgran_unit_tests PRIVATE lammps GTest::gtest MPI::MPI_CXX)
if(WETGRAN_SANITIZE)
  target_compile_options(wetgran_unit_tests PRIVATE ${WETGRAN_SANITIZE_OPTIONS} -g)
  target_link_options(wetgran_unit_tests PRIVATE ${WETGRAN_SANITIZE_OPTIONS})
endif()

include(GoogleTest)
gtest_discover_tests(wetgran_unit_tests
  TEST_FILTER "-Mpi*"
  PROPERTIES ENVIRONMENT "${WETGRAN_TEST_ENV}" LABELS unit
  DISCOVERY_TIMEOUT 60)

# the MPI invariance tests compare 2 ranks with 1 rank inside one mpirun -np 2
add_test(NAME mpi.two_ranks
  COMMAND ${MPIEXEC_EXECUTABLE} -np 2 $<TARGET_FILE:wetgran_unit_tests> --gtest_filter=Mpi*)
set_tests_properties(mpi.two_ranks PROPERTIES ENVIRONMENT "${WETGRAN_TEST_ENV}" LABELS mpi
  TIMEOUT 600)

# example regression tests and the plugin == compiled-in check
set(WETGRAN_STOCK_LMP "")
if(LAMMPS_BINARY_DIR AND EXISTS ${LAMMPS_BINARY_DIR}/lmp)
  set(WETGRAN_STOCK_LMP ${LAMMPS_BINARY_DIR}/lmp)
endif()
# WETGRAN_SANITIZE: the sanitized plugin needs the ASan runtime loaded first, which the
# unsanitized stock lmp does not do; the plugin tests run it through a wrapper that preloads
# the runtimes (doc/sanitizers.md)
if(WETGRAN_SANITIZE AND WETGRAN_STOCK_LMP)
  set(_preload "")
  foreach(_runtime libasan.so libubsan.so)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${_runtime}
      OUTPUT_VARIABLE _path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${_path}" OR NOT EXISTS "${_path}")
      message(FATAL_ERROR "WETGRAN_SANITIZE: ${CMAKE_CXX_COMPILER} does not know ${_runtime}")
    endif()
    string(APPEND _preload " ${_path}")
  endforeach()
  string(STRIP "${_preload}" _preload)
  file(WRITE ${CMAKE_BINARY_DIR}/stock-lmp-sanitize
    "#!/bin/sh\n# the stock LAMMPS with the sanitizer runtimes preloaded (WETGRAN_SANITIZE)\n"
    "LD_PRELOAD=\"${_preload}\${LD_PRELOAD:+ \$LD_PRELOAD}\" exec ${WETGRAN_STOCK_LMP} \"\$@\"\n")
  file(CHMOD ${CMAKE_BINARY_DIR}/stock-lmp-sanitize PERMISSIONS OWNER_READ OWNER_WRITE
    OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(WETGRAN_STOCK_LMP ${CMAKE_BINARY_DIR}/stock-lmp-sanitize)
endif()
# where LAMMPS has OPENMP, each example also runs with -sf omp on 2 threads
set(_example_omp "")
if(PKG_OPENMP)
  set(_example_omp --omp 2)
endif()
file(GLOB WETGRAN_EXAMPLE_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/examples/*)
foreach(_dir ${WETGRAN_EXAMPLE_DIRS})
  if(EXISTS ${_dir}/regression.json)
    get_filename_component(_name ${_dir} NAME)
    add_test(NAME example.${_name}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_examples.py
        --lmp $<TARGET_FILE:lmp> --stock-lmp "${WETGRAN_STOCK_LMP}"
        --plugin $<TARGET_FILE:wetgranplugin> --mpirun ${MPIEXEC_EXECUTABLE} ${_example_omp}
        --workdir ${CMAKE_BINARY_DIR}/test-runs/${_name} ${_dir})
    set_tests_properties(example.${_name} PROPERTIES ENVIRONMENT "${WETGRAN_TEST_ENV}"
      LABELS example TIMEOUT 900)
  endif()
endforeach()

# tests of the Python tools (tools/*.py): tests/tools/test_*.py, one ctest entry each; their
# LAMMPS runs take 4-5 times longer with the sanitizers (tools/sanitize.sh)
if(WETGRAN_SANITIZE)
  set(WETGRAN_TOOLS_TIMEOUT 2400)
else()
  set(WETGRAN_TOOLS_TIMEOUT 900)
endif()
file(GLOB WETGRAN_TOOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_*.py)
foreach(_test ${WETGRAN_TOOL_TESTS})
  get_filename_component(_name ${_test} NAME_WE)
  add_test(NAME tools.${_name} COMMAND ${Python3_EXECUTABLE} ${_test}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(tools.${_name} PROPERTIES LABELS tools TIMEOUT ${WETGRAN_TOOLS_TIMEOUT}
    ENVIRONMENT "WETGRAN_SOURCE_DIR=${CMAKE_SOURCE_DIR};WETGRAN_LMP=$<TARGET_FILE:lmp>")
endforeach()
# the campaign tests run whole (small) campaigns through Snakemake, locally and on Slurm
set_tests_properties(tools.test_wetgran_campaign tools.test_wetgran_campaign_slurm
  PROPERTIES TIMEOUT 1800)

# the slot names of the analysis computes: examples/slots.lmp and python/wetgran/slot_table.py
# are what src/PKG-WETGRAN/wetgran_slots.h gives (wetgran slots --write regenerates them)
add_test(NAME tools.slots COMMAND ${Python3_EXECUTABLE} -m wetgran slots --check
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/python)
set_tests_properties(tools.slots PROPERTIES LABELS tools TIMEOUT 60
  ENVIRONMENT "WETGRAN_DATA=${CMAKE_SOURCE_DIR}")

# both ways in expose the same styles
if(WETGRAN_STOCK_LMP)
  add_test(NAME plugin.same_styles
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plugin/check_styles.py
      ${WETGRAN_PACKAGE_DIR} $<TARGET_FILE:lmp> ${WETGRAN_STOCK_LMP} $<TARGET_FILE:wetgranplugin>)
  set_tests_properties(plugin.same_styles PROPERTIES LABELS plugin TIMEOUT 120)
endif()

# cmake --install into a prefix of the build tree, then everything run from the prefix
# alone; and cpack -G DEB, inspected with dpkg-deb and dpkg -x (tests/install/check_install.py)
set(_install_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.py
  --build ${CMAKE_BINARY_DIR} --source ${CMAKE_SOURCE_DIR} --layout ${WETGRAN_INSTALL_LAYOUT_FILE}
  --python ${WETGRAN_INSTALL_PYTHON})
add_test(NAME install.prefix COMMAND ${_install_check} prefix --cmake ${CMAKE_COMMAND}
  --work ${CMAKE_BINARY_DIR}/test-install/prefix-check --stock-lmp "${WETGRAN_STOCK_LMP}"
  --mpirun ${MPIEXEC_EXECUTABLE})
add_test(NAME install.deb COMMAND ${_install_check} deb --cpack ${CMAKE_CPACK_COMMAND}
  --version ${PROJECT_VERSION} --work ${CMAKE_BINARY_DIR}/test-install/deb-check)
set_tests_properties(install.prefix install.deb PROPERTIES ENVIRONMENT "${WETGRAN_TEST_ENV}"
  LABELS install TIMEOUT 900)
