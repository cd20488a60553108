/* Fixture of tests/check_docblocks.py --selftest (never compiled). */
#include <fixture.h>

/**
 * @brief FixGood - a function with a complete doc block.
 *
 * @par Not collective
 *
 * @param[in]  fix the object
 * @param[in]  n   a count (see include/*.h, which holds a comment opener in a string of the text)
 * @param[out] x   a value
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see FixNoBlock()
 */
PetscErrorCode FixGood(Fix fix, PetscInt n, PetscReal *x)
{
  PetscFunctionBegin;
  if (FixNoBlock(fix)) { /* a call followed by a brace is not a definition */
    *x = n;
  }
  PetscFunctionReturn(0);
}

/* a plain comment is not a doc block; and this one is not directly above the definition either */
static int unrelated = 0;

PetscErrorCode FixNoBlock(Fix fix)
{
  return 0;
}

/*@
  FixPetscComment - a PETSc-style manual page, which Doxygen does not read.
@*/
PetscErrorCode FixPetscComment(Fix fix)
{
  return 0;
}

/**
 * @brief FixMissingParam - the block documents fix only, and has no level and no see-also.
 *
 * @par Logically collective
 *
 * @param[in] fix the object
 *
 * @par Options Database Keys
 * - `-fix_n <1>` - the count
 */
PetscErrorCode FixMissingParam(Fix fix, PetscInt n)
{
  return 0;
}

/**
 * @brief FixWrongName - documents a parameter under the wrong name and says nothing of collectivity.
 *
 * @param[in]  fix the object
 * @param[out] xs  not the name of the parameter
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see FixGood()
 */
PetscErrorCode FixWrongName(Fix fix, PetscReal *x)
{
  return 0;
}

/**
 * @brief FixUnnamed - complete, but the header does not name its second parameter.
 *
 * @par Collective
 *
 * @param[in] fix the object
 * @param[in] n   a count
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see FixGood()
 */
PetscErrorCode
FixUnnamed(Fix fix, PetscInt n)
{
  return 0;
}

/**
 * @brief FixHookText - complete, but the header names the hook's argument and the definition does not.
 *
 * @par Not collective
 *
 * @param[in] fix  the object
 * @param[in] hook a callback
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see FixGood()
 */
PetscErrorCode FixHookText(Fix fix, PetscErrorCode (*hook)(Fix, PetscInt *))
{
  return 0;
}
