/* falling broken blocks scene: to be written */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Blocks(Rift rift)
{
  PetscFunctionBegin;
  SETERRQ(PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "Scene blocks is not written yet");
}
