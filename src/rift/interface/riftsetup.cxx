/* RiftSetUp(): the scene, the modules in their declared order, the particles, the lists and the TS. */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

/**
 * @brief RiftSetUp - builds the scene: runs the scene function, sets up only the physics modules it asked for (and
 * only their fields), creates the particles, the decomposition, the neighbour lists and the TS.
 *
 * RiftSolve() calls it; call it yourself to look at the particles before the run (RiftGetState(), RiftView()) or to
 * change the TS (RiftGetTS()).  A second call does nothing.  In order: the scene runs (it reads its `-rift_<scene>_*`
 * options), then the -rift_relax_* options are read (they override what the scene set with RiftSetRelaxation()) and
 * the pre-stage hook is called with RIFT_PRESTAGE_SETUP; the coupling module is added when the scene has water and
 * rock; the modules read their options and are set up in their declared order (RiftPhysicsSetRunAfter); the particles get their
 * initial values (or those of -rift_restart, or of an existing relaxed-state file); the TS is created as TSRIFTKDK with
 * TSADAPTRIFT, the scene's final time (RiftSetDefaultFinalTime()) and then TSSetFromOptions(); with -rift_view the
 * Rift is viewed.  Errors name what is wrong: no spacing, no particles, an empty domain, particles outside it, a
 * periodic length below twice the support plus skin, or a TSAdapt that cannot follow migrations on several ranks.
 *
 * @par Collective
 * on the Rift's communicator.
 *
 * @param[in] rift the Rift
 *
 * @par Options Database Keys
 * - `-rift_<scene>_*` - the scene's options (see its type, e.g. RIFTSCENETANK)
 * - `-rift_relax_*` - the relaxation pre-stage (RiftSetRelaxation())
 * - `-rift_water_*`, `-rift_wall_*`, `-rift_gravity`, `-rift_rock_*`, `-rift_contact_*`, `-rift_coupling_*` - the
 *   physics modules (RIFTPHYSICSWATER, ...)
 * - `-rift_monitor_energy|front|probe|cracks|reaction <file>`, `-rift_monitor_every <1>` - the CSV monitors
 * - `-ts_max_time <the scene's>`, `-ts_type <riftkdk>`, `-ts_adapt_type <rift>`, `-ts_dt <dt>` - the TS
 * - `-rift_view` - view the Rift after the set-up
 *
 * @par Level
 * beginner
 *
 * @see RiftSolve(), RiftSetFromOptions(), RiftSceneRegister(), RiftSetRelaxation(), RiftView()
 */
PetscErrorCode RiftSetUp(Rift rift)
{
  MPI_Comm  comm;
  PetscReal tmax;
  TSAdapt   adapt;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  if (rift->setupcalled) PetscFunctionReturn(0);
  PetscCall(PetscObjectGetComm((PetscObject)rift, &comm));
  PetscCall(PetscLogEventBegin(RIFT_SetUp, rift, 0, 0, 0));
  if (!rift->scene.setup) PetscCall(RiftSetSceneType(rift, rift->scenetype));
  rift->inscene = PETSC_TRUE; /* the scene's module settings are defaults a program's earlier calls beat */
  PetscCall((*rift->scene.setup)(rift));
  rift->inscene = PETSC_FALSE;
  rift->curbody = rift->curgroup = 0; /* RiftSetBody() is the scene's business */
  { /* the relaxation pre-stage: after the scene, whose settings (RiftSetRelaxation() &c.) are defaults the options override */
    /* a block of its own title: -help prints a (prefix, title) pair once, and the Rift's own block came before */
    PetscOptionsBegin(PetscObjectComm((PetscObject)rift), ((PetscObject)rift)->prefix, "Rift relaxation pre-stage options (docs/starts.md)", "RiftSetRelaxation");
    PetscCall(RiftRelaxSetFromOptions_Private(rift, PetscOptionsObject));
    PetscOptionsEnd();
    if (rift->relax.hook) {
      PetscBool wait = PETSC_FALSE;
      PetscCall((*rift->relax.hook)(rift, RIFT_PRESTAGE_SETUP, &wait, rift->relax.hookctx));
    }
  }
  PetscCall(RiftOpenFacesSetUp_Private(rift)); /* after the scene: -rift_open_faces overrides its open faces */
  PetscCheck(rift->dp > 0, comm, PETSC_ERR_ARG_WRONGSTATE, "Scene '%s' set no particle spacing: call RiftSetSpacing() with a positive dp", rift->scenetype);
  PetscCheck(rift->nstaged_global > 0, comm, PETSC_ERR_ARG_WRONGSTATE, "Scene '%s' added no particles: check its geometry options", rift->scenetype);
  for (PetscInt d = 0; d < rift->dim; d++)
    PetscCheck(rift->hi[d] > rift->lo[d], comm, PETSC_ERR_ARG_WRONG, "Domain of scene '%s' is empty in direction %" PetscInt_FMT " ([%g, %g]): set RiftSetDomain() with lo < hi", rift->scenetype, d, (double)rift->lo[d], (double)rift->hi[d]);

  /* physics modules: options, order, set-up (declares state components, fields and aux arrays) */
  for (PetscInt k = 0; k < rift->nphys; k++) {
    RiftPhysics p = rift->phys[k];
    if (p->ops->setfromoptions) { /* a title per module: -help prints a (prefix, title) pair only once */
      char title[128];
      PetscCall(PetscSNPrintf(title, sizeof(title), "Rift %s module options", ((PetscObject)p)->type_name));
      PetscOptionsBegin(PetscObjectComm((PetscObject)p), ((PetscObject)p)->prefix, title, "RiftPhysics");
      PetscCall((*p->ops->setfromoptions)(p, PetscOptionsObject));
      PetscOptionsEnd();
    }
  }
  PetscCall(RiftPhysicsSort_Private(rift)); /* the declared order (RiftPhysicsSetRunAfter) */
  {
    PetscInt id;
    PetscCall(RiftFieldRegister(rift, "position", rift->dim, RIFT_FIELD_INTEGRATED, &id)); /* written as the coordinates */
    rift->xoff = rift->field[id].off;
  }
  PetscCall(RiftStateAddComponent(rift, "velocity", rift->dim, &rift->voff));
  {
    PetscInt id;
    PetscCall(RiftFieldFind(rift, "velocity", &id));
    PetscCall(RiftFieldSetComponents(rift, id, rift->dim == 2 ? "velocity_x,velocity_y" : "velocity_x,velocity_y,velocity_z"));
  }
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->setup) PetscCall((*rift->phys[k]->ops->setup)(rift->phys[k]));

  PetscCall(RiftParticlesSetUp(rift));
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->initialize) PetscCall((*rift->phys[k]->ops->initialize)(rift->phys[k]));
  std::vector<RiftStagedParticle>().swap(rift->st->staged); /* initial values are in the state now */
  PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)rift->bs, MPIU_REAL, &rift->rowtype));
  PetscCallMPI(MPI_Type_commit(&rift->rowtype));
  if (rift->gfbs) {
    PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)rift->gfbs, MPIU_REAL, &rift->fieldtype));
    PetscCallMPI(MPI_Type_commit(&rift->fieldtype));
  }
  PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)rift->dim, MPIU_REAL, &rift->ptype));
  PetscCallMPI(MPI_Type_commit(&rift->ptype));
  for (PetscInt d = 0; d < rift->dim; d++)
    if (rift->periodic[d]) {
      const PetscReal L = rift->hi[d] - rift->lo[d], cs = rift->rc + RiftMaxSkin(rift) * rift->dp;
      PetscCheck(L >= 2 * cs, comm, PETSC_ERR_ARG_OUTOFRANGE, "Periodic length %g in direction %" PetscInt_FMT " is below twice the support + skin (%g): a particle would meet its own image; enlarge the domain or lower -rift_skin", (double)L, d, (double)(2 * cs));
    }
  PetscCall(RiftRelaxSetUp_Private(rift, PETSC_TRUE)); /* an existing relaxed state becomes the restart */
  if (rift->restart_file[0]) PetscCall(RiftCheckpointLoad(rift)); /* particles, positions at build, rates */
  else {
    const PetscReal *x;
    rift->st->nb.xref.resize((size_t)rift->nlocal * rift->dim);
    PetscCall(VecGetArrayRead(rift->X, &x));
    for (PetscInt i = 0; i < rift->nlocal; i++)
      for (PetscInt d = 0; d < rift->dim; d++) rift->st->nb.xref[i * rift->dim + d] = x[i * rift->bs + rift->xoff + d];
    PetscCall(VecRestoreArrayRead(rift->X, &x));
  }
  PetscCall(RiftRedistribute(rift, PETSC_TRUE)); /* owners, ghosts, lists */

  /* time stepping */
  PetscCall(TSCreate(comm, &rift->ts));
  PetscCall(PetscObjectIncrementTabLevel((PetscObject)rift->ts, (PetscObject)rift, 1));
  PetscCall(TSSetOptionsPrefix(rift->ts, ((PetscObject)rift)->prefix)); /* -<prefix>ts_max_time: two Rifts in one program apart */
  PetscCall(TSSetApplicationContext(rift->ts, rift));
  PetscCall(TSSetProblemType(rift->ts, TS_NONLINEAR));
  PetscCall(TSSetType(rift->ts, TSRIFTKDK));
  PetscCall(TSSetRHSFunction(rift->ts, NULL, RiftRHSFunction, rift));
  PetscCall(TSGetAdapt(rift->ts, &adapt));
  PetscCall(TSAdaptSetType(adapt, TSADAPTRIFT));
  PetscCall(TSSetMaxTime(rift->ts, rift->default_tmax)); /* the scene's; -ts_max_time overrides below */
  PetscCall(TSSetMaxSteps(rift->ts, PETSC_MAX_INT));
  PetscCall(TSSetExactFinalTime(rift->ts, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetSolution(rift->ts, rift->X));
  PetscCall(TSRiftKDKSetBlockLayout(rift->ts, rift->bs, rift->dim, rift->xoff, rift->voff));
  PetscCall(RiftRelaxSetUp_Private(rift, PETSC_FALSE)); /* the pre-stage, if due: failure off, damping on, before the first failure check */
  if (!rift->restarted) { /* initial rates give the first stable step */
    Vec F;
    PetscCall(VecDuplicate(rift->X, &F));
    PetscCall(RiftRHSFunction(rift->ts, 0.0, rift->X, F, rift));
    PetscCall(VecDestroy(&F));
    /* what the modules do after a step, also for the initial state: failure of an overstressed
       start, slots of the contacts present at t = 0, per-particle fields of the first step */
    for (PetscInt k = 0; k < rift->nphys; k++)
      if (rift->phys[k]->ops->poststep) PetscCall((*rift->phys[k]->ops->poststep)(rift->phys[k]));
    PetscCall(RiftComputeStableTimeStep(rift, &rift->dtstable));
    PetscCall(TSSetTimeStep(rift->ts, rift->dtstable));
  }
  PetscCall(TSSetPreStep(rift->ts, RiftTSPreStep_Private));
  PetscCall(TSSetPostStep(rift->ts, RiftTSPostStep_Private));
  PetscCall(TSMonitorSet(rift->ts, RiftTSMonitor_Private, rift, NULL));
  PetscCall(TSSetFromOptions(rift->ts));
  if (rift->restarted) PetscCall(RiftCheckpointRestoreTS(rift)); /* time, step, dt and the KDK rates of the checkpoint */
  if (rift->relax.loaded) rift->last_monitor_step = -1, rift->nextout = 0; /* the relaxed state: its event has not reported t0 yet */
  {
    PetscMPIInt size;
    PetscBool   ok1, ok2;
    PetscCallMPI(MPI_Comm_size(comm, &size));
    PetscCall(TSGetAdapt(rift->ts, &adapt));
    PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTRIFT, &ok1));
    PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &ok2));
    /* PETSc 3.18's TSAdaptReset keeps the other adaptors' work vectors at the old local size; the local size changes
       in a migration (more than one rank) and when particles leave through an open face (docs/boundaries.md) */
    const PetscBool anyopen = RiftAnyFaceOpen(rift);
    PetscCheck((size == 1 && !anyopen) || ok1 || ok2, comm, PETSC_ERR_SUP, "-ts_adapt_type %s cannot follow a change of the local particle count in PETSc 3.18 (its work vectors keep the old size), which a migration between ranks or a removal through an open face makes: use -ts_adapt_type rift (the default) or none%s", ((PetscObject)adapt)->type_name, anyopen ? ", or close the faces (-rift_open_faces none)" : " on more than one rank");
  }
  PetscCall(TSGetMaxTime(rift->ts, &tmax));
  PetscCheck(tmax > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-ts_max_time %g must be positive", (double)tmax);
  {
    PetscReal dt;
    PetscCall(TSGetTimeStep(rift->ts, &dt));
    PetscCheck(dt > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-ts_dt %g must be positive", (double)dt);
  }
  PetscCall(RiftOutputSetUp(rift));
  PetscCall(RiftMonitorSetFromOptions(rift));
  rift->setupcalled = PETSC_TRUE;
  PetscCall(PetscLogEventEnd(RIFT_SetUp, rift, 0, 0, 0));
  if (rift->viewer) { /* -rift_view */
    PetscCall(PetscViewerPushFormat(rift->viewer, rift->viewfmt));
    PetscCall(RiftView(rift, rift->viewer));
    PetscCall(PetscViewerPopFormat(rift->viewer));
  }
  PetscFunctionReturn(0);
}
