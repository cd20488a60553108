/* block on an incline scene: to be written */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Incline(Rift rift)
{
  PetscFunctionBegin;
  SETERRQ(PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "Scene incline is not written yet");
}
