/* Scene registry: built-in scenes register here; users add theirs with RiftSceneRegister(). */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftSceneCreate_Tank(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_DamBreak(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Channel(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Plate(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_WaterPlate(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Tension(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Blocks(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Rings(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Incline(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Compression(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Disc(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Hydrofrac(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Gate(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Slit(Rift);
PETSC_INTERN PetscErrorCode RiftSceneCreate_Tunnel(Rift);

PetscErrorCode RiftSceneRegisterAll(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENETANK, RiftSceneCreate_Tank));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEDAMBREAK, RiftSceneCreate_DamBreak));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENECHANNEL, RiftSceneCreate_Channel));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEPLATE, RiftSceneCreate_Plate));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEWATERPLATE, RiftSceneCreate_WaterPlate));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENETENSION, RiftSceneCreate_Tension));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEBLOCKS, RiftSceneCreate_Blocks));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENERINGS, RiftSceneCreate_Rings));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEINCLINE, RiftSceneCreate_Incline));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENECOMPRESSION, RiftSceneCreate_Compression));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEDISC, RiftSceneCreate_Disc));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEHYDROFRAC, RiftSceneCreate_Hydrofrac));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENEGATE, RiftSceneCreate_Gate));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENESLIT, RiftSceneCreate_Slit));
  PetscCall(PetscFunctionListAdd(&RiftSceneList, RIFTSCENETUNNEL, RiftSceneCreate_Tunnel));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetDefaultFinalTime - the scene's final time (s), used unless -ts_max_time is given.
 *
 * Without a call the final time is 1 s.  Every built-in scene sets one, with an option of its own
 * (`-rift_<scene>_tmax`).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene (before RiftSetUp() creates the TS)
 * @param[in] t    the final time, positive
 *
 * @par Options Database Keys
 * - `-ts_max_time <t>` - overrides it
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetUp(), RiftSolve()
 */
PetscErrorCode RiftSetDefaultFinalTime(Rift rift, PetscReal t)
{
  PetscFunctionBegin;
  PetscCheck(t > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Final time %g must be positive", (double)t);
  rift->default_tmax = t;
  PetscFunctionReturn(0);
}
