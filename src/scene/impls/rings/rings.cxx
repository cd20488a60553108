/* colliding rubber rings scene: to be written */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Rings(Rift rift)
{
  PetscFunctionBegin;
  SETERRQ(PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "Scene rings is not written yet");
}
