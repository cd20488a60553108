/* TSADAPTRIFT: the next step is the stable SPH step of the current state (docs/physics.md §6):
   min(CFL, force, viscous and module limits), capped by -ts_adapt_dt_max; clipping to the final
   time is done by TSAdaptChoose(). */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>

static PetscErrorCode TSAdaptChoose_Rift(TSAdapt adapt, TS ts, PetscReal h, PetscInt *next_sc, PetscReal *next_h, PetscBool *accept, PetscReal *wlte, PetscReal *wltea, PetscReal *wlter)
{
  Rift rift;

  PetscFunctionBegin;
  PetscCall(TSGetApplicationContext(ts, &rift));
  PetscCheck(rift && ((PetscObject)rift)->classid == RIFT_CLASSID, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_WRONG, "TSADAPTRIFT needs a TS created by RiftSetUp()");
  PetscCall(RiftComputeStableTimeStep(rift, &rift->dtstable));
  *next_sc = 0;
  *next_h  = PetscClipInterval(rift->dtstable, adapt->dt_min, adapt->dt_max);
  *accept  = PETSC_TRUE;
  *wlte = *wltea = *wlter = -1;
  PetscFunctionReturn(0);
}

/**
 * @def TSADAPTRIFT
 * @brief TSADAPTRIFT - "rift": the TSAdapt that takes as next step the stable SPH step of the current state
 * (RiftComputeStableTimeStep(): CFL, force, viscous and module limits), clipped to [dt_min, dt_max].
 *
 * Every step is accepted; clipping to the final time is TSAdaptChoose()'s.  It needs a TS created by RiftSetUp().  On
 * more than one rank only this adaptor and none can follow the particle migrations in PETSc 3.18.
 *
 * @par Options Database Keys
 * - `-ts_adapt_type <rift>` - select it (the default of TSRIFTKDK)
 * - `-ts_adapt_dt_max <dt>`, `-ts_adapt_dt_min <dt>` - bounds of the step
 *
 * @par Level
 * advanced
 *
 * @see RiftComputeStableTimeStep(), TSRIFTKDK
 */
PETSC_INTERN PetscErrorCode TSAdaptCreate_Rift(TSAdapt adapt)
{
  PetscFunctionBegin;
  adapt->ops->choose = TSAdaptChoose_Rift;
  PetscFunctionReturn(0);
}

PETSC_INTERN PetscErrorCode TSCreate_RiftKDK(TS);

PetscErrorCode RiftTSRegisterAll(void)
{
  PetscFunctionBegin;
  PetscCall(TSRegister(TSRIFTKDK, TSCreate_RiftKDK));
  PetscCall(TSAdaptRegister(TSADAPTRIFT, TSAdaptCreate_Rift));
  PetscFunctionReturn(0);
}
