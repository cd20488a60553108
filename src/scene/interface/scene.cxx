/* Scene registry: built-in scenes register here; users add theirs with RiftSceneRegister(). */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Tank(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_DamBreak(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Channel(Rift);

PetscErrorCode RiftSceneRegisterAll(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENETANK, RiftSceneCreate_Tank));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEDAMBREAK, RiftSceneCreate_DamBreak));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENECHANNEL, RiftSceneCreate_Channel));
  PetscFunctionReturn(0);
}

/*@
  RiftSetDefaultFinalTime - the scene's final time, used unless -ts_max_time is given.
@*/
PetscErrorCode RiftSetDefaultFinalTime(Rift rift, PetscReal t)
{
  PetscFunctionBegin;
  PetscCheck(t > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Final time %g must be positive", (double)t);
  rift->default_tmax = t;
  PetscFunctionReturn(0);
}
