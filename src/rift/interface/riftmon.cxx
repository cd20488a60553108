/* The Rift's monitors: RiftMonitorSet() and their call after every accepted step (the built-in CSV monitors are in src/monitor/). */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

/**
 * @brief RiftMonitorSet - adds a function called after every accepted step of the event and at its initial state.
 *
 * Monitors are not called in the relaxation pre-stage.  They run after the output of the step, in the order they were
 * added, at most 16 of them.  fn receives the Rift, the step number, the time and ctx.
 *
 * @par Logically collective
 * every rank adds the same monitors; fn is called on every rank.
 *
 * @param[in] rift    the Rift
 * @param[in] fn      the monitor
 * @param[in] ctx     its context
 * @param[in] destroy frees ctx in RiftDestroy() (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_monitor_energy|front|probe|cracks|reaction <file>` - the built-in CSV monitors (RiftCSVOpen())
 *
 * @par Level
 * beginner
 *
 * @see RiftStop(), RiftCSVOpen(), RiftSetPreStageHook()
 */
PetscErrorCode RiftMonitorSet(Rift rift, PetscErrorCode (*fn)(Rift, PetscInt, PetscReal, void *), void *ctx, PetscErrorCode (*destroy)(void **))
{
  PetscFunctionBegin;
  PetscCheck(rift->nmon < RIFT_MAX_MONITORS, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "At most %d Rift monitors", RIFT_MAX_MONITORS);
  rift->mon[rift->nmon].fn      = fn;
  rift->mon[rift->nmon].ctx     = ctx;
  rift->mon[rift->nmon].destroy = destroy;
  rift->nmon++;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftRunMonitors(Rift rift, PetscInt step, PetscReal t)
{
  PetscFunctionBegin;
  if (!rift->nmon) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(RIFT_Monitor, rift, 0, 0, 0));
  for (PetscInt k = 0; k < rift->nmon; k++) PetscCall((*rift->mon[k].fn)(rift, step, t, rift->mon[k].ctx));
  PetscCall(PetscLogEventEnd(RIFT_Monitor, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}
