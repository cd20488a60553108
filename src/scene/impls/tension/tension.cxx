/* plate pulled in tension scene: to be written */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Tension(Rift rift)
{
  PetscFunctionBegin;
  SETERRQ(PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "Scene tension is not written yet");
}
