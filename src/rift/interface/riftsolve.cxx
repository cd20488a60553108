/* RiftSolve() and the TS hooks it runs with: the pre-step (Verlet test, stable step), the post-step (checks, failure, checkpoints) and the monitor (output, Rift monitors). */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

PetscErrorCode RiftTSMonitor_Private(TS ts, PetscInt step, PetscReal t, Vec X, void *ctx)
{
  Rift rift = (Rift)ctx;

  PetscFunctionBegin;
  if (step == rift->last_monitor_step || rift->relax.on) PetscFunctionReturn(0); /* no output nor monitors in the pre-stage */
  rift->last_monitor_step = step;
  if (rift->output && (t >= rift->nextout - 1e-12 * PetscMax(1.0, PetscAbsReal(t)) || ts->reason || (ts->max_time - t) <= 1e-12 * PetscMax(1.0, t))) {
    PetscCall(RiftWriteOutput(rift));
    if (rift->outinterval > 0) while (rift->nextout <= t + 1e-12 * PetscMax(1.0, PetscAbsReal(t))) rift->nextout += rift->outinterval;
    else rift->nextout = ts->max_time;
  }
  PetscCall(RiftRunMonitors(rift, step, t));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftTSPreStep_Private(TS ts)
{
  Rift               rift;
  const PetscReal   *x;
  PetscBool          rebuild;
  TSAdapt            adapt;
  PetscBool          isrift, isnone;
  PetscReal          dt;

  PetscFunctionBegin;
  PetscCall(TSGetApplicationContext(ts, &rift));
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(VecGetArrayRead(ts->vec_sol, &x));
  PetscCall(RiftNeighborsCheck(rift, x, dt, &rebuild));
  PetscCall(VecRestoreArrayRead(ts->vec_sol, &x));
  if (rebuild) PetscCall(RiftRedistribute(rift, PETSC_FALSE));
  /* a fixed time step must respect the stable limit of the current state (docs/physics.md §6) */
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTRIFT, &isrift));
  if (!isrift) { /* TSADAPTRIFT already chose the stable step */
    PetscCall(RiftComputeStableTimeStep(rift, &rift->dtstable));
    PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &isnone));
    if (dt > rift->dtstable * (1.0 + 1e-10)) {
      PetscCheck(!isnone, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE,
                 "Fixed time step %g exceeds the stable limit %g at step %" PetscInt_FMT " (t = %g; CFL %g, force %g, viscous limits of docs/physics.md §6): lower -ts_dt or drop -ts_adapt_type none to let Rift choose dt", (double)dt,
                 (double)rift->dtstable, ts->steps, (double)ts->ptime, (double)rift->cfl, (double)rift->cforce);
      if (!rift->warned_clip) PetscCall(PetscPrintf(PetscObjectComm((PetscObject)rift), "Rift warning: time step %g above the stable limit %g; clipping (further clips are silent)\n", (double)dt, (double)rift->dtstable));
      rift->warned_clip = PETSC_TRUE;
      PetscCall(TSSetTimeStep(ts, rift->dtstable));
    }
  }
  rift->stepping = PETSC_TRUE;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftTSPostStep_Private(TS ts)
{
  Rift rift;

  PetscFunctionBegin;
  PetscCall(TSGetApplicationContext(ts, &rift));
  PetscCall(RiftCheckState(rift, ts->steps));
  {
    PetscBool stop = rift->stop, any;
    PetscCallMPI(MPI_Allreduce(&stop, &any, 1, MPIU_BOOL, MPI_LOR, PetscObjectComm((PetscObject)rift)));
    if (any) PetscCall(TSSetConvergedReason(ts, TS_CONVERGED_USER));
  }
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->poststep) { /* logged with the module's event: failure checks, contact bookkeeping */
      PetscCall(PetscLogEventBegin(rift->phys[k]->event, rift, 0, 0, 0));
      PetscCall((*rift->phys[k]->ops->poststep)(rift->phys[k]));
      PetscCall(PetscLogEventEnd(rift->phys[k]->event, rift, 0, 0, 0));
    }
  rift->stepping = PETSC_FALSE;
  PetscCall(RiftRelaxPostStep_Private(rift));
  if (rift->ckpt_interval > 0 && ts->steps % rift->ckpt_interval == 0 && !rift->relax.on) {
    PetscCall(RiftCheckpointWrite(rift, NULL));
    rift->ckpt_last = ts->steps;
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSolve - runs the simulation to the final time: the set-up if not done, the relaxation pre-stage if one
 * is asked for, then the event.
 *
 * The TS steps with the stable time step of each state (TSADAPTRIFT); after every step the state is checked (a
 * non-finite value or a particle outside the domain stops the run with its global id), the modules' post-step work
 * runs (failure, contact bookkeeping), monitors and output follow.  The run also ends after the step in which a
 * monitor called RiftStop().  With -rift_checkpoint_interval > 0 the final state is checkpointed too.
 *
 * @par Collective
 * on the Rift's communicator.
 *
 * @param[in] rift the Rift
 *
 * @par Options Database Keys
 * - `-ts_max_time <the scene's>` - the final time (RiftSetDefaultFinalTime())
 * - `-rift_checkpoint_interval <0>` - checkpoints every so many steps and at the end
 * - `-rift_view` - print the decomposition, balance and list rebuilds at the end
 *
 * @par Level
 * beginner
 *
 * @see RiftSetUp(), RiftSetRelaxation(), RiftMonitorSet(), RiftStop(), RiftCheckpointWrite()
 */
PetscErrorCode RiftSolve(Rift rift)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(RiftSetUp(rift));
  PetscCall(PetscLogEventBegin(RIFT_Solve, rift, 0, 0, 0));
  rift->stop = PETSC_FALSE;
  PetscCall(RiftRelaxSolve_Private(rift)); /* the relaxation pre-stage, if asked for (docs/starts.md) */
  PetscCall(TSSolve(rift->ts, NULL)); /* the TS owns the solution: a migration replaces it (and rift->X) */
  PetscCall(PetscLogEventEnd(RIFT_Solve, rift, 0, 0, 0));
  if (rift->ckpt_interval > 0 && rift->ckpt_last != rift->ts->steps) { /* the final state too, to continue later */
    PetscCall(RiftCheckpointWrite(rift, NULL));
    rift->ckpt_last = rift->ts->steps;
  }
  if (rift->viewer) { /* -rift_view: how the run went: decomposition, balance and list rebuilds at the end */
    PetscViewer v = rift->viewer;
    PetscInt    steps;
    PetscCall(PetscViewerPushFormat(v, rift->viewfmt));
    PetscCall(TSGetStepNumber(rift->ts, &steps));
    PetscCall(PetscViewerASCIIPrintf(v, "Rift at the end: %" PetscInt_FMT " steps\n", steps));
    PetscCall(PetscViewerASCIIPushTab(v));
    PetscCall(RiftOpenFacesView_Private(rift, v));
    PetscCall(RiftDecompView(rift, v));
    PetscCall(PetscViewerASCIIPopTab(v));
    PetscCall(PetscViewerPopFormat(v));
  }
  PetscFunctionReturn(0);
}
