/* Brazilian disc scene: to be written */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Disc(Rift rift)
{
  PetscFunctionBegin;
  SETERRQ(PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "Scene disc is not written yet");
}
