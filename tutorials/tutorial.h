/* What every tutorial does at its end: warn about options it was given but never read (a typo on the command line
   or in an -options_file, or an option of a module or scene the run does not have), as PETSc's -options_left does,
   without PETSc's listing of every option when all were used. */
#pragma once
#include <petscsys.h>

static inline PetscErrorCode TutorialWarnUnused(void)
{
  PetscInt  n;
  char    **names, **values;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-options_left", &set)); /* given: PETSc's own report */
  if (!set) {
    PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
    if (n) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "WARNING! %" PetscInt_FMT " option%s given but never used (a typo, or an option of a module or scene this run does not have):", n, n > 1 ? "s" : ""));
      for (PetscInt i = 0; i < n; i++) PetscCall(PetscPrintf(PETSC_COMM_WORLD, " -%s%s%s", names[i], values[i] ? " " : "", values[i] ? values[i] : ""));
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "\n"));
    }
    PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  }
  PetscFunctionReturn(0);
}

/* instead of PetscFinalize() at the end of main */
static inline PetscErrorCode TutorialFinalize(void)
{
  PetscCall(TutorialWarnUnused());
  return PetscFinalize();
}
