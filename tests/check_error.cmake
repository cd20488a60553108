# Runs CMD (a ;-list) expecting a non-zero exit and stderr/stdout matching REGEX (bad input must
# stop with a clear PETSc error, never crash or succeed).
separate_arguments(cmd UNIX_COMMAND "${CMD}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(rc EQUAL 0)
  message(FATAL_ERROR "expected an error, but the run succeeded:\n${out}")
endif()
if(NOT "${out}${err}" MATCHES "PETSC ERROR")
  message(FATAL_ERROR "exit ${rc} without a PETSc error message (crash?):\n${out}\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "the error message does not say '${REGEX}':\n${err}")
endif()
message("PASS: exit ${rc}, message matches '${REGEX}'")
