/* The Rift object: create, destroy, scene and kernel type, and the simple getters. */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

/**
 * @brief RiftCreate - creates a Rift, a particle simulation, with the defaults: scene dambreak, cubic kernel, 2D.
 *
 * Then choose the scene (RiftSetSceneType() or -rift_scene), read the options (RiftSetFromOptions()) and run
 * (RiftSolve(), which calls RiftSetUp()).  The first call registers the Rift package (RiftInitializePackage()).
 *
 * @par Collective
 * on comm: it creates a PETSc object.
 *
 * @param[in]  comm the communicator of the simulation
 * @param[out] out  the new Rift
 *
 * @par Options Database Keys
 * none (RiftSetFromOptions() reads them)
 *
 * @par Level
 * beginner
 *
 * @see RiftSetSceneType(), RiftSetFromOptions(), RiftSetUp(), RiftSolve(), RiftDestroy()
 */
PetscErrorCode RiftCreate(MPI_Comm comm, Rift *out)
{
  Rift rift;

  PetscFunctionBegin;
  PetscValidPointer(out, 2);
  PetscCall(RiftInitializePackage());
  PetscCall(PetscHeaderCreate(rift, RIFT_CLASSID, "Rift", "Rift particle simulation", "Rift", comm, RiftDestroy, RiftView));
  rift->st             = new RiftStore();
  rift->dim            = 2;
  rift->dp             = 0;
  rift->hfac           = 1.5;
  rift->cfl            = 0.25;
  rift->cfl_rock       = 0.35; /* measured (docs/performance.md): every rock check holds to 0.5 but the slit, with the
                                  viscosity alpha = beta = 0.1, scrambles at 0.45; a scene may set more (RiftSetRockCFL) */
  rift->user_cfl_rock  = -1;
  rift->cforce         = 0.25;
  rift->cvisc          = 0.125;
  rift->outinterval    = 0;
  rift->aux_pressure   = -1;
  rift->fid_asleep     = -1;
  rift->rhooff         = -1;
  rift->last_monitor_step = -1;
  rift->default_tmax   = 1.0;
  rift->st->nb.skin    = RIFT_SKIN_DEFAULT;
  rift->relax.damping  = 40.0; /* docs/starts.md: the fastest of 5-80 1/s on the tunnel section */
  rift->relax.speed    = 1e-3;
  rift->relax.speed_water = 1e-2;
  for (PetscInt ph = 0; ph < RIFT_NUM_PHASES; ph++) rift->st->nb.skinph[ph] = ph == RIFT_PHASE_WATER ? RIFT_SKIN_WATER_DEFAULT : RIFT_SKIN_DEFAULT, rift->st->nb.triggered[ph] = 0;
  rift->parttype       = RIFT_PARTITION_RCB;
  rift->droptest       = -1;
  rift->ckpt_last      = -1;
  rift->balance_threshold = 1.2;
  rift->rowtype        = MPI_DATATYPE_NULL;
  rift->fieldtype      = MPI_DATATYPE_NULL;
  rift->ptype          = MPI_DATATYPE_NULL;
  for (PetscInt k = 0; k < RIFT_MAX_GHOST_UNIT; k++) rift->unittype[k] = MPI_DATATYPE_NULL;
  for (PetscInt d = 0; d < RIFT_MAX_DIM; d++) rift->lo[d] = rift->hi[d] = 0;
  PetscCall(PetscStrcpy(rift->scenetype, RIFTSCENEDAMBREAK));
  PetscCall(RiftKernelSetType_Private(rift, RIFTKERNELCUBIC));
  PetscCall(PetscStrcpy(rift->outdir, ""));
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)rift, NULL));
  *out = rift;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetSceneType - chooses the scene (geometry, phases, materials) that RiftSetUp() builds.
 *
 * Call it before RiftSetUp().  The type is a registered name: the RIFTSCENE* scenes of Rift (RIFTSCENETANK, ...,
 * RIFTSCENETUNNEL) or one added with RiftSceneRegister(); an unknown name is an error that says so.
 *
 * @par Logically collective
 * every rank passes the same type.
 *
 * @param[in] rift the Rift
 * @param[in] type the scene
 *
 * @par Options Database Keys
 * - `-rift_scene <dambreak>` - overrides it in RiftSetFromOptions()
 *
 * @par Level
 * beginner
 *
 * @see RiftGetSceneType(), RiftSceneRegister(), RiftSetFromOptions()
 */
PetscErrorCode RiftSetSceneType(Rift rift, RiftSceneType type)
{
  PetscErrorCode (*fn)(Rift);

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Set the scene before RiftSetUp()");
  PetscCall(PetscFunctionListFind(RiftSceneList, type, &fn));
  if (!fn) {
    SETERRQ(PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown Rift scene '%s': choose a registered one (-help lists them with -rift_scene) or register yours with RiftSceneRegister()", type);
  }
  PetscCall(PetscStrncpy(rift->scenetype, type, sizeof(rift->scenetype)));
  PetscCall(PetscObjectChangeTypeName((PetscObject)rift, type));
  rift->scene.setup = fn;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetSceneType - the name of the Rift's scene.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] type the scene's name (owned by the Rift)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftSetSceneType()
 */
PetscErrorCode RiftGetSceneType(Rift rift, RiftSceneType *type)
{
  PetscFunctionBegin;
  *type = rift->scenetype;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetRockCFL - the CFL number of the rock, dt <= cfl h_rock / (c_rock + |v|) (docs/physics.md §6), apart
 * from the water's (-rift_cfl).
 *
 * The elastic rock and the weakly compressible water are different systems with different stable steps.  A scene
 * sets it for its material (the karst tunnel 0.45); -rift_cfl_rock, when given, wins over it.  Without a call the
 * rock's CFL number is 0.35 (docs/performance.md: every rock check holds to 0.5 but the slit scrambles at 0.45).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift
 * @param[in] cfl  the CFL number, in (0, 1]; non-positive: the water's
 *
 * @par Options Database Keys
 * - `-rift_cfl_rock <0.35>` - overrides the scene's value
 * - `-rift_cfl <0.25>` - the CFL number of the water and the walls
 *
 * @par Level
 * intermediate
 *
 * @see RiftComputeStableTimeStep(), RiftSetFromOptions()
 */
PetscErrorCode RiftSetRockCFL(Rift rift, PetscReal cfl)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(cfl <= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "RiftSetRockCFL: %g must lie in (0, 1] (or be non-positive: the water's)", (double)cfl);
  if (rift->user_cfl_rock <= 0) rift->cfl_rock = cfl;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetKernelType - chooses the smoothing kernel (docs/physics.md §1).
 *
 * The built-in kernels are RIFTKERNELCUBIC (the default), RIFTKERNELWENDLAND and RIFTKERNELQUINTIC; others can be
 * added with RiftKernelRegister().  Choose it before the scene adds particles (before RiftSetUp(), or in the scene
 * before RiftAddParticles()); when the spacing is already set the support radius and the number of wall layers are
 * recomputed.
 *
 * @par Logically collective
 * every rank passes the same type.
 *
 * @param[in] rift the Rift
 * @param[in] type the kernel
 *
 * @par Options Database Keys
 * - `-rift_kernel <cubic>` - overrides it in RiftSetFromOptions()
 *
 * @par Level
 * intermediate
 *
 * @see RiftKernelRegister(), RiftKernelEvaluate(), RiftSetSpacing()
 */
PetscErrorCode RiftSetKernelType(Rift rift, RiftKernelType type)
{
  PetscFunctionBegin;
  PetscCall(RiftKernelSetType_Private(rift, type));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftDestroy - destroys a Rift: its TS, swarm, physics modules, and the contexts of its monitors, pre-stage
 * hook and gravity function (their destroy functions are called).
 *
 * @par Collective
 * on the Rift's communicator.
 *
 * @param[in,out] rift the Rift; NULL on return
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftCreate()
 */
PetscErrorCode RiftDestroy(Rift *rift)
{
  PetscFunctionBegin;
  if (!*rift) PetscFunctionReturn(0);
  PetscValidHeaderSpecific(*rift, RIFT_CLASSID, 1);
  if (--((PetscObject)(*rift))->refct > 0) {
    *rift = NULL;
    PetscFunctionReturn(0);
  }
  for (PetscInt k = 0; k < (*rift)->nmon; k++)
    if ((*rift)->mon[k].destroy) PetscCall((*(*rift)->mon[k].destroy)(&(*rift)->mon[k].ctx));
  if ((*rift)->relax.hookdestroy) PetscCall((*(*rift)->relax.hookdestroy)(&(*rift)->relax.hookctx));
  for (PetscInt k = 0; k < (*rift)->nphys; k++) PetscCall(RiftPhysicsDestroy_Private(&(*rift)->phys[k]));
  if ((*rift)->gdestroy) PetscCall((*(*rift)->gdestroy)(&(*rift)->gctx));
  if ((*rift)->scene.destroy) PetscCall((*(*rift)->scene.destroy)(&(*rift)->scene.data));
  PetscCall(TSDestroy(&(*rift)->ts));
  PetscCall(PetscViewerDestroy(&(*rift)->viewer));
  PetscCall(RiftParallelDestroy(*rift));
  PetscCall(VecDestroy(&(*rift)->X));
  PetscCall(DMDestroy(&(*rift)->swarm));
  PetscCall(DMDestroy(&(*rift)->celldm));
  PetscCall(RiftIOSeriesDestroy(&(*rift)->series));
  delete (*rift)->st;
  PetscCall(PetscHeaderDestroy(rift));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetTS - the TS that integrates the particles (TSRIFTKDK unless -ts_type changes it).
 *
 * It exists after RiftSetUp().  The Rift owns it: do not destroy it.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] ts   the TS
 *
 * @par Options Database Keys
 * - `-ts_type <riftkdk>`, `-ts_adapt_type <rift>` - read by TSSetFromOptions() in RiftSetUp()
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetUp(), TSRiftKDKSetBlockLayout(), RiftGetState()
 */
PetscErrorCode RiftGetTS(Rift rift, TS *ts)
{
  PetscFunctionBegin;
  PetscCheck(rift->ts, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "The TS exists after RiftSetUp()");
  *ts = rift->ts;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetSwarm - the DMSwarm of the particles, brought up to date with the state first.
 *
 * The state lives in the Rift's vector (RiftGetState()); this copies the positions (DMSwarmPIC_coor), the integrated
 * and the migrated fields, the global ids (DMSwarmField_pid), the phases ("phase") and the masses ("mass") into the
 * swarm, so the swarm is a snapshot valid until the next step.  It exists after RiftSetUp(); the Rift owns it.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] sw   the DMSwarm
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetState(), RiftGetNumFields(), RiftGetGlobalIds()
 */
PetscErrorCode RiftGetSwarm(Rift rift, DM *sw)
{
  PetscFunctionBegin;
  PetscCheck(rift->swarm, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "The DMSwarm exists after RiftSetUp()");
  PetscCall(RiftSyncStateToSwarm(rift));
  *sw = rift->swarm;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetDimension - the spatial dimension, 2 or 3 (the scene's, RiftSetDimension(); 2 before).
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] dim  the dimension
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftSetDimension()
 */
PetscErrorCode RiftGetDimension(Rift rift, PetscInt *dim)
{
  PetscFunctionBegin;
  *dim = rift->dim;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetTime - the simulated time of the current state (s); 0 before RiftSetUp().
 *
 * In the relaxation pre-stage it is the pre-stage's time; the event starts again at t = 0.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] t    the time
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftGetStepNumber(), RiftSolve()
 */
PetscErrorCode RiftGetTime(Rift rift, PetscReal *t)
{
  PetscFunctionBegin;
  *t = 0;
  if (rift->ts) PetscCall(TSGetTime(rift->ts, t));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetStepNumber - the number of the current step; 0 before RiftSetUp().
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] s    the step number
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftGetTime()
 */
PetscErrorCode RiftGetStepNumber(Rift rift, PetscInt *s)
{
  PetscFunctionBegin;
  *s = 0;
  if (rift->ts) PetscCall(TSGetStepNumber(rift->ts, s));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftStop - ends RiftSolve() after the next completed step (a monitor's "the test is over").
 *
 * The flag is reduced over the ranks after each step, so a call on one rank stops every rank; a monitor runs
 * before the next step, which is then the last.  RiftSolve() clears the flag when it starts.
 *
 * @par Not collective
 *
 * @param[in] rift the Rift
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftMonitorSet(), RiftSolve()
 */
PetscErrorCode RiftStop(Rift rift)
{
  PetscFunctionBegin;
  rift->stop = PETSC_TRUE;
  PetscFunctionReturn(0);
}
