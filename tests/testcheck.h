/* The check line of the unit tests: "PASS: what" or "FAIL: what" (ctest matches them), and a count of the failures. */
#ifndef RIFT_TESTCHECK_H
#define RIFT_TESTCHECK_H
#include <petscsys.h>

static inline PetscErrorCode Expect(PetscBool ok, const char what[], PetscInt *fails)
{
  PetscFunctionBegin;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", ok ? "PASS" : "FAIL", what));
  if (!ok) (*fails)++;
  PetscFunctionReturn(0);
}
#endif
