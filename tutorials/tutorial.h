/* What every tutorial does at its end: warn about options it was given but never read (a typo on the command line
   or in an -options_file, or an option of a module or scene the run does not have), as PETSc's -options_left does,
   without PETSc's listing of every option when all were used. */
#pragma once
#include <petscsys.h>

static inline PetscErrorCode TutorialWarnUnused(void)
{
  PetscInt  n;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-options_left", &set)); /* given: PETSc's own report */
  if (!set) {
    PetscCall(PetscOptionsAllUsed(NULL, &n));
    if (n) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "WARNING! %" PetscInt_FMT " option%s given but never used (a typo, or an option of a module or scene this run does not have):\n", n, n > 1 ? "s" : ""));
      PetscCall(PetscOptionsLeft(NULL)); /* one "Option left: name:-x value: v" line each */
    }
  }
  PetscFunctionReturn(0);
}

/* instead of PetscFinalize() at the end of main */
static inline PetscErrorCode TutorialFinalize(void)
{
  PetscCall(TutorialWarnUnused());
  return PetscFinalize();
}
