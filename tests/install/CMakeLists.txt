# ---- install test (packaging): install this build tree into ${CMAKE_BINARY_DIR}/test-install,
# then build tests/install/embed.cxx against the install three ways -- make + rift.mk,
# CMake + find_package(Rift) / Rift::rift, pkg-config rift -- plus make + rift.mk against the
# uninstalled build tree, and run each program.  Driver: run_install_test.sh.
find_program(RIFT_MAKE_EXECUTABLE NAMES make gmake)
find_program(RIFT_PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
find_program(RIFT_BASH_EXECUTABLE NAMES bash REQUIRED)
add_test(NAME install_embed
  COMMAND ${RIFT_BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-install $<CONFIG>)
set_tests_properties(install_embed PROPERTIES
  LABELS install
  TIMEOUT 900
  RUN_SERIAL TRUE
  ENVIRONMENT "CMAKE_COMMAND=${CMAKE_COMMAND};MAKE_COMMAND=${RIFT_MAKE_EXECUTABLE};PKG_CONFIG=${RIFT_PKG_CONFIG_EXECUTABLE};MPIEXEC=${MPIEXEC_EXECUTABLE};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
