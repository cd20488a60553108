# Reference documentation: the build-time check of the doc blocks and the `docs` target.
# Include from the top-level CMakeLists.txt after add_library(rift ...) and before add_subdirectory(tests):
#   include(cmake/RiftDocs.cmake)
#
# rift_check_docblocks (part of `all`, and the library depends on it): tests/check_docblocks.py fails the build
#   when a PETSC_EXTERN function of an installed header (include/*.h) has no doc block at its definition in src/,
#   or when a scene, physics or TS type has none.  It re-runs when a header, a source or the checker changes
#   (the stamp <build>/docblocks.stamp is written only when the check passes).  -DRIFT_CHECK_DOCBLOCKS=OFF skips
#   it (the ctest test docs_check_blocks still runs it).
# docs: Doxygen writes HTML to <build>/docs/html (index.html; warnings in <build>/docs/doxygen-warnings.log).
#   Without doxygen the target fails and says how to install it.

option(RIFT_CHECK_DOCBLOCKS "Fail the build on a public function without a doc block (tests/check_docblocks.py)" ON)
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND AND RIFT_CHECK_DOCBLOCKS)
  message(FATAL_ERROR "Rift: the doc-block check needs python3 (apt-get install python3, or share/rift/deps.sh); "
                      "-DRIFT_CHECK_DOCBLOCKS=OFF builds without it")
endif()

set(RIFT_DOCBLOCKS_CHECKER ${PROJECT_SOURCE_DIR}/tests/check_docblocks.py)
file(GLOB RIFT_INSTALLED_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/*.h)
file(GLOB_RECURSE RIFT_PRIVATE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.h)
if(RIFT_CHECK_DOCBLOCKS)
  set(RIFT_DOCBLOCKS_STAMP ${PROJECT_BINARY_DIR}/docblocks.stamp)
  add_custom_command(OUTPUT ${RIFT_DOCBLOCKS_STAMP}
    COMMAND ${Python3_EXECUTABLE} ${RIFT_DOCBLOCKS_CHECKER} --root ${PROJECT_SOURCE_DIR} --types --stamp ${RIFT_DOCBLOCKS_STAMP}
    DEPENDS ${RIFT_DOCBLOCKS_CHECKER} ${RIFT_INSTALLED_HEADERS} ${RIFT_SOURCES} ${RIFT_PRIVATE_HEADERS}
    COMMENT "Checking the doc blocks of the public functions and types (tests/check_docblocks.py)"
    VERBATIM)
  add_custom_target(rift_check_docblocks ALL DEPENDS ${RIFT_DOCBLOCKS_STAMP})
  add_dependencies(rift rift_check_docblocks)
endif()

# ---- docs (Doxygen, the Debian package doxygen; share/rift/deps.sh --docs installs it)
find_program(DOXYGEN_EXECUTABLE doxygen DOC "Doxygen, for the docs target")
set(RIFT_DOCS_DIR ${PROJECT_BINARY_DIR}/docs)
if(DOXYGEN_EXECUTABLE)
  file(GLOB _rift_docs_md CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
  set(RIFT_DOCS_MAINPAGE ${PROJECT_SOURCE_DIR}/README.md)
  string(JOIN " \\\n                         " RIFT_DOCS_PAGES ${RIFT_DOCS_MAINPAGE} ${PROJECT_SOURCE_DIR}/CONTRIBUTING.md ${_rift_docs_md})
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${RIFT_DOCS_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RIFT_DOCS_DIR}
    COMMAND ${DOXYGEN_EXECUTABLE} ${RIFT_DOCS_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -DLOG=${RIFT_DOCS_DIR}/doxygen-warnings.log -DHTML=${RIFT_DOCS_DIR}/html/index.html
            -P ${PROJECT_SOURCE_DIR}/cmake/RiftDocsReport.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Doxygen: the reference documentation in ${RIFT_DOCS_DIR}/html"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo "docs: no doxygen found: install doxygen (apt-get install doxygen, or share/rift/deps.sh --docs), then re-run cmake"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
if(TARGET rift_check_docblocks)
  add_dependencies(docs rift_check_docblocks)
endif()
