/* Fixture of tests/check_docblocks.py --selftest (never compiled): a public header with one documented
   function and seven that the checker must report. */
#ifndef FIXTURE_H
#define FIXTURE_H
#include <petscsys.h>

typedef struct _p_Fix *Fix;
PETSC_EXTERN PetscClassId FIX_CLASSID;                      /* a variable: not a function */
PETSC_EXTERN PetscErrorCode (*FixHook)(Fix, PetscInt *);    /* a function pointer variable: not a function */

PETSC_EXTERN PetscErrorCode FixGood(Fix fix, PetscInt n, PetscReal *x);
PETSC_EXTERN PetscErrorCode FixNoBlock(Fix fix);
PETSC_EXTERN PetscErrorCode FixPetscComment(Fix fix);
PETSC_EXTERN PetscErrorCode FixMissingParam(Fix fix, PetscInt n);
PETSC_EXTERN PetscErrorCode FixWrongName(Fix fix, PetscReal *x);
PETSC_EXTERN PetscErrorCode FixUnnamed(Fix fix, PetscInt);
PETSC_EXTERN PetscErrorCode FixNoDefinition(Fix fix);
PETSC_EXTERN PetscErrorCode FixHookText(Fix fix, PetscErrorCode (*hook)(Fix, PetscInt *count));
#endif
