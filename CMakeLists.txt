cmake_minimum_required(VERSION 3.18)
project(Rift VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG" CACHE STRING "" FORCE)
# The instruction set of the library and its hot loops (docs/performance.md): native (the build machine's, the
# default), avx512 (x86-64-v4), avx2 (x86-64-v3) or baseline (plain x86-64: SSE2; the portable build).  The pair
# loops pick their vector width from what the compiler is given; every choice gives correct results.
set(RIFT_ISA "native" CACHE STRING "Instruction set: native, avx512, avx2 or baseline")
set_property(CACHE RIFT_ISA PROPERTY STRINGS native avx512 avx2 baseline)
if(RIFT_ISA STREQUAL "native")
  set(RIFT_ISA_FLAGS -march=native)
elseif(RIFT_ISA STREQUAL "avx512")
  set(RIFT_ISA_FLAGS -march=x86-64-v4)
elseif(RIFT_ISA STREQUAL "avx2")
  set(RIFT_ISA_FLAGS -march=x86-64-v3)
elseif(RIFT_ISA STREQUAL "baseline")
  set(RIFT_ISA_FLAGS "")
else()
  message(FATAL_ERROR "RIFT_ISA='${RIFT_ISA}' is none of native, avx512, avx2, baseline")
endif()
# whether the hand-written AVX2/FMA pair loops are compiled in (riftsimd.h): the tests that compare them with the
# portable loops need them
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "${RIFT_ISA_FLAGS}")
check_cxx_source_compiles("#if !defined(__AVX2__) || !defined(__FMA__)\n#error no AVX2\n#endif\nint main() { return 0; }" RIFT_HAVE_AVX2_LOOPS)
unset(CMAKE_REQUIRED_FLAGS)
option(RIFT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_search_module(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Rift needs a parallel (MPI) HDF5; on Debian install libhdf5-openmpi-dev")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_get_variable(PETSC_DIR PETSc prefix)

file(GLOB_RECURSE RIFT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cxx)
add_library(rift SHARED ${RIFT_SOURCES})
add_library(Rift::rift ALIAS rift)
set_target_properties(rift PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(rift PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rift PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rift PUBLIC PkgConfig::PETSC $<BUILD_INTERFACE:MPI::MPI_C> MPI::MPI_CXX PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} Eigen3::Eigen)
target_compile_options(rift PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_compile_options(rift PRIVATE ${RIFT_ISA_FLAGS} -fopenmp-simd -fno-math-errno) # omp simd pragmas only (no OpenMP runtime); sqrt without errno vectorises
if(RIFT_SANITIZE)
  target_compile_options(rift PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rift PUBLIC -fsanitize=address,undefined)
endif()

# ---- install: headers, library, rift.pc, CMake package, makefiles/rift.mk, share/rift
# Everything installed is relocatable (cmake --install build --prefix DIR): RiftConfig.cmake and
# rift.pc find their prefix from where they are, rift.mk from RIFT_DIR.  Consumers get PETSc
# (pkg-config) and MPI (MPI::MPI_CXX: the exported interface does not ask for MPI's C component,
# so a LANGUAGES CXX project can use Rift::rift); HDF5 and Eigen stay private to librift.so.
# The install RPATH keeps the non-system folders librift.so was linked against (PETSc, MPI, HDF5).
set_target_properties(rift PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS rift EXPORT RiftTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(DIRECTORY share/rift/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rift USE_SOURCE_PERMISSIONS)
install(FILES makefiles/rift.mk DESTINATION ${CMAKE_INSTALL_DATADIR}/rift/makefiles)
# rift.pc: prefix relative to ${pcfiledir}; MPI through its own .pc when there is one, else the
# flags CMake's FindMPI found.
pkg_get_variable(PETSC_PCFILEDIR PETSc pcfiledir)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  message(FATAL_ERROR "Rift: CMAKE_INSTALL_LIBDIR must be relative to the prefix (rift.pc, RiftConfig.cmake are relocatable)")
endif()
file(RELATIVE_PATH RIFT_PC_RELPREFIX "/_p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/_p")
string(REGEX REPLACE "/$" "" RIFT_PC_RELPREFIX "${RIFT_PC_RELPREFIX}")
pkg_search_module(RIFT_MPI_PC QUIET mpi-cxx ompi-cxx mpich)
set(RIFT_PC_MPI_REQUIRES "")
set(RIFT_PC_MPI_CFLAGS "")
set(RIFT_PC_MPI_LIBS "")
if(RIFT_MPI_PC_FOUND)
  set(RIFT_PC_MPI_REQUIRES ", ${RIFT_MPI_PC_MODULE_NAME}")
else()
  foreach(dir IN LISTS MPI_CXX_INCLUDE_DIRS)
    string(APPEND RIFT_PC_MPI_CFLAGS " -I${dir}")
  endforeach()
  foreach(lib IN LISTS MPI_CXX_LIBRARIES)
    string(APPEND RIFT_PC_MPI_LIBS " ${lib}")
  endforeach()
endif()
configure_file(cmake/rift.pc.in ${PROJECT_BINARY_DIR}/rift.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rift.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/RiftConfig.cmake.in ${PROJECT_BINARY_DIR}/RiftConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Rift)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/RiftConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(EXPORT RiftTargets NAMESPACE Rift:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Rift)
install(FILES ${PROJECT_BINARY_DIR}/RiftConfig.cmake ${PROJECT_BINARY_DIR}/RiftConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Rift)

# ---- reference documentation: the doc-block check of every build, the docs target (cmake/RiftDocs.cmake)
include(cmake/RiftDocs.cmake)

# ---- tutorials, tests, studies
enable_testing()
add_subdirectory(tutorials)
add_subdirectory(tests)
include(cmake/RiftStudies.cmake)
include(cmake/RiftMainJob.cmake)
