/* The relaxation pre-stage (docs/starts.md): before the event, the scene is brought to static equilibrium
   with failure off and mass-proportional damping on every module that integrates motion (dynamic
   relaxation), then failure comes on and the damping off, the clock is set to t0 = 0, and the event runs.
   The relaxed state can be written to a checkpoint and read back by every later run of the same
   geometry and material, so that a study pays the relaxation once. */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <unistd.h>

/**
 * @brief RiftSetRelaxation - asks for a relaxation pre-stage before the event (docs/starts.md): the scene brought to
 * static equilibrium, then the event from that state.
 *
 * In the pre-stage failure is off (unless RiftSetRelaxationFailure()) and every module that integrates motion is damped,
 * a -= c v (dynamic relaxation), until no solid particle moves faster than speed and no water particle faster than the
 * water's bound (RiftSetRelaxationWater()), at most tmax of simulated time (if the speeds are still above the bounds
 * then, RiftSolve() stops with an error); then failure comes on, the damping off, the clock is set to t0 = 0, and the
 * event starts from the relaxed state.  No output and no monitors run in the pre-stage.  A scene may call it in its
 * set-up to give its own defaults: the -rift_relax_* options are read after the scene (in RiftSetUp()) and override
 * them.  The relaxed state can be written to a file and read back by every later run of the same scene, dp and
 * material, so that a study pays the relaxation once.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift    the Rift, before RiftSetUp()
 * @param[in] tmax    longest pre-stage (s); 0 switches it off (the default)
 * @param[in] damping the damping c (1/s) of the pre-stage, positive; about twice the lowest angular frequency of the
 *                    structure damps it critically (docs/starts.md gives the tunnel's)
 * @param[in] speed   the pre-stage ends once no solid particle is faster (m/s), positive
 * @param[in] file    the relaxed state: read instead of relaxing if the file exists, else written after the pre-stage
 *                    ("": neither; NULL: keep the one set before).  It holds the particles, so it fits the same scene,
 *                    dp and material only (the strengths do not matter while failure is off in the pre-stage)
 *
 * @par Options Database Keys
 * - `-rift_relax_time <0>` - longest pre-stage (s; 0: none)
 * - `-rift_relax_damping <40>` - its damping (1/s)
 * - `-rift_relax_speed <1e-3>` - its end: the largest speed of the solids (m/s)
 * - `-rift_relax_speed_water <1e-2>` - and of the water (m/s; RiftSetRelaxationWater())
 * - `-rift_relax_water <coupled>` - coupled or held water (RiftSetRelaxationWater())
 * - `-rift_relax_failure <false>` - failure on in the pre-stage (RiftSetRelaxationFailure())
 * - `-rift_relax_file <file>` - the relaxed state to read, or to write
 * - `-rift_relax_monitor <0>` - print the time and the largest speeds of the pre-stage every n steps (0: never)
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetRelaxation(), RiftSetRelaxationWater(), RiftSetRelaxationFailure(), RiftSetPreStageHook(),
 * RiftRockSetDamping(), RiftSolve()
 */
PetscErrorCode RiftSetRelaxation(Rift rift, PetscReal tmax, PetscReal damping, PetscReal speed, const char file[])
{
  MPI_Comm comm;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectGetComm((PetscObject)rift, &comm));
  PetscCheck(!rift->setupcalled, comm, PETSC_ERR_ORDER, "Set the relaxation before RiftSetUp()");
  PetscCheck(tmax >= 0 && std::isfinite(tmax), comm, PETSC_ERR_ARG_OUTOFRANGE, "Relaxation time %g must be finite and non-negative (-rift_relax_time, s; 0: no pre-stage)", (double)tmax);
  PetscCheck(damping > 0 && std::isfinite(damping), comm, PETSC_ERR_ARG_OUTOFRANGE, "Relaxation damping %g must be finite and positive (-rift_relax_damping, 1/s)", (double)damping);
  PetscCheck(speed > 0 && std::isfinite(speed), comm, PETSC_ERR_ARG_OUTOFRANGE, "Relaxation end speed %g must be finite and positive (-rift_relax_speed, m/s)", (double)speed);
  rift->relax.time    = tmax;
  rift->relax.damping = damping;
  rift->relax.speed   = speed;
  if (file && file != rift->relax.file) PetscCall(PetscStrncpy(rift->relax.file, file, sizeof(rift->relax.file))); /* NULL (or the current one passed back): kept */
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetRelaxationWater - the water in the relaxation pre-stage: coupled or held, and its end speed.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift  the Rift, before RiftSetUp() (e.g. in the scene)
 * @param[in] held  PETSC_TRUE: the water does not move and loads nothing in the pre-stage (its load comes on at t0:
 *                  sudden FSI activation); PETSC_FALSE (the default): coupled, it loads the rock and settles with it
 * @param[in] speed the pre-stage ends only once no water particle is faster (m/s, positive; a free surface keeps a
 *                  few mm/s)
 *
 * @par Options Database Keys
 * - `-rift_relax_water <coupled>` - coupled or held, overrides held
 * - `-rift_relax_speed_water <1e-2>` - overrides speed
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRelaxation(), RiftGetRelaxationSettings()
 */
PetscErrorCode RiftSetRelaxationWater(Rift rift, PetscBool held, PetscReal speed)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Set the relaxation before RiftSetUp()");
  PetscCheck(speed > 0 && std::isfinite(speed), PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_relax_speed_water %g must be positive and finite (m/s: the water's end speed of the relaxation pre-stage, RiftSetRelaxationWater())", (double)speed);
  rift->relax.hold_water = held, rift->relax.speed_water = speed;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSetRelaxationFailure - whether failure stays on in the relaxation pre-stage.
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift    the Rift, before RiftSetUp() (e.g. in the scene)
 * @param[in] failure PETSC_TRUE: what the pre-stage's load alone breaks is broken when the event starts (a load that
 *                    keeps breaking the structure cannot come to rest); PETSC_FALSE (the default): elastic, what is
 *                    overstressed breaks when the event starts
 *
 * @par Options Database Keys
 * - `-rift_relax_failure <false>` - overrides it
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRelaxation(), RiftGetRelaxationSettings()
 */
PetscErrorCode RiftSetRelaxationFailure(Rift rift, PetscBool failure)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Set the relaxation before RiftSetUp()");
  rift->relax.failure = failure;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetRelaxationSettings - how the relaxation pre-stage is set.
 *
 * After the options are read, that is in the RIFT_PRESTAGE_SETUP call of the pre-stage hook or after RiftSetUp(),
 * these are the values in effect.
 *
 * @par Not collective
 *
 * @param[in]  rift        the Rift
 * @param[out] tmax        the longest pre-stage (s; 0: none) (or NULL)
 * @param[out] damping     its damping (1/s) (or NULL)
 * @param[out] speed       the solids' end speed (m/s) (or NULL)
 * @param[out] speed_water the water's end speed (m/s) (or NULL)
 * @param[out] failure     whether failure stays on in it (or NULL)
 * @param[out] held        whether the water is held in it (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_relax_*` - see RiftSetRelaxation()
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRelaxation(), RiftSetRelaxationWater(), RiftSetRelaxationFailure(), RiftGetRelaxation()
 */
PetscErrorCode RiftGetRelaxationSettings(Rift rift, PetscReal *tmax, PetscReal *damping, PetscReal *speed, PetscReal *speed_water, PetscBool *failure, PetscBool *held)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  if (tmax) *tmax = rift->relax.time;
  if (damping) *damping = rift->relax.damping;
  if (speed) *speed = rift->relax.speed;
  if (speed_water) *speed_water = rift->relax.speed_water;
  if (failure) *failure = rift->relax.failure;
  if (held) *held = rift->relax.hold_water;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetRelaxation - what the relaxation pre-stage did.
 *
 * @par Not collective
 *
 * @param[in]  rift   the Rift, after RiftSolve() (or after RiftSetUp() for loaded)
 * @param[out] done   whether a pre-stage ran in this run (or NULL)
 * @param[out] loaded whether the relaxed state was read from the file instead (or NULL)
 * @param[out] t      the pre-stage's length of simulated time (s) (or NULL)
 * @param[out] steps  its steps (or NULL)
 * @param[out] vmax   the largest speed of the solids at its end (m/s) (or NULL)
 * @param[out] held   whether the water was held in it (-rift_relax_water held) (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRelaxation(), RiftGetRelaxationSettings()
 */
PetscErrorCode RiftGetRelaxation(Rift rift, PetscBool *done, PetscBool *loaded, PetscReal *t, PetscInt *steps, PetscReal *vmax, PetscBool *held)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  if (done) *done = rift->relax.done;
  if (loaded) *loaded = rift->relax.loaded;
  if (t) *t = rift->relax.t;
  if (steps) *steps = rift->relax.steps;
  if (vmax) *vmax = rift->relax.vmax;
  if (held) *held = rift->relax.hold_water;
  PetscFunctionReturn(0);
}

/* the values of RiftPreStagePoint (include/rift.h) */
/** @var RIFT_PRESTAGE_BEGIN
 *  the pre-stage begins (in RiftSetUp(), before the first rates) */
/** @var RIFT_PRESTAGE_STEP
 *  after each step of the pre-stage; setting *wait keeps it going (e.g. while a load ramps up) */
/** @var RIFT_PRESTAGE_END
 *  the event begins (before its first rates) */
/** @var RIFT_PRESTAGE_SETUP
 *  once in RiftSetUp(), after the -rift_relax_* options were read, whether or not a pre-stage will run: the scene
 *  checks the settings it needs (RiftGetRelaxationSettings()) */

/**
 * @brief RiftSetPreStageHook - the scene's part of the relaxation pre-stage: what it means for the scene's boundary
 * conditions (e.g. platens held still, then set moving when the event begins; a pump that holds a pressure).
 *
 * The hook is called with RIFT_PRESTAGE_SETUP once in RiftSetUp() after the -rift_relax_* options were read (to check
 * the settings the scene needs; also without a pre-stage); with RIFT_PRESTAGE_BEGIN when the pre-stage begins (in
 * RiftSetUp(), after the modules' prestage operation and before the first rates); with RIFT_PRESTAGE_STEP after each
 * of its steps (setting *wait to PETSC_TRUE keeps the pre-stage going whatever the speeds, e.g. while a load ramps up;
 * the hook must say the same on every rank); with RIFT_PRESTAGE_END when the event begins (after the modules' prestage
 * operation, before the event's first rates).  It may change the state (TSGetSolution() of RiftGetTS()).  It is not
 * called, but for RIFT_PRESTAGE_SETUP, when the relaxed state is read from -rift_relax_file (that file is written
 * after the END call) nor without a pre-stage.  A previous context is destroyed.
 *
 * @par Logically collective
 * every rank passes the same hook, and the hook runs on every rank.
 *
 * @param[in] rift    the Rift, before RiftSetUp() finishes (in the scene)
 * @param[in] hook    the hook: (rift, point, wait, ctx)
 * @param[in] ctx     its context
 * @param[in] destroy frees ctx in RiftDestroy() or at the next call (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftSetRelaxation(), RiftGetRelaxationSettings(), RiftMonitorSet()
 */
PetscErrorCode RiftSetPreStageHook(Rift rift, PetscErrorCode (*hook)(Rift, RiftPreStagePoint, PetscBool *, void *), void *ctx, PetscErrorCode (*destroy)(void **))
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Set the pre-stage hook before RiftSetUp() finishes (in the scene)");
  if (rift->relax.hookdestroy) PetscCall((*rift->relax.hookdestroy)(&rift->relax.hookctx));
  rift->relax.hook = hook, rift->relax.hookctx = ctx, rift->relax.hookdestroy = destroy;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftRelaxSetFromOptions_Private(Rift rift, PetscOptionItems *PetscOptionsObject)
{
  PetscReal tmax = rift->relax.time, c = rift->relax.damping, v = rift->relax.speed;
  char      file[PETSC_MAX_PATH_LEN];

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(file, rift->relax.file, sizeof(file)));
  PetscCall(PetscOptionsReal("-rift_relax_time", "Longest relaxation pre-stage before the event (s; 0: none): failure off, damping on, until the largest speed is below -rift_relax_speed", "RiftSetRelaxation", tmax, &tmax, NULL));
  PetscCall(PetscOptionsReal("-rift_relax_damping", "Damping c of the relaxation pre-stage, a -= c v (1/s)", "RiftSetRelaxation", c, &c, NULL));
  PetscCall(PetscOptionsReal("-rift_relax_speed", "The relaxation pre-stage ends once no solid particle is faster (m/s)", "RiftSetRelaxation", v, &v, NULL));
  {
    const char *const modes[] = {"coupled", "held"};
    PetscInt          mode    = rift->relax.hold_water ? 1 : 0;
    PetscReal         vw      = rift->relax.speed_water;
    PetscBool         fail    = rift->relax.failure;
    PetscCall(PetscOptionsReal("-rift_relax_speed_water", "... and no water particle faster than this (m/s; a free surface keeps a few mm/s)", "RiftSetRelaxationWater", vw, &vw, NULL));
    PetscCall(PetscOptionsEList("-rift_relax_water", "The water in the pre-stage: coupled (it loads the rock and settles with it) or held (fixed and without load; the load comes on at t0: sudden FSI activation)", "RiftSetRelaxationWater", modes, 2, modes[mode], &mode, NULL));
    PetscCall(RiftSetRelaxationWater(rift, (PetscBool)(mode == 1), vw));
    PetscCall(PetscOptionsBool("-rift_relax_failure", "Keep failure on in the relaxation pre-stage (what the load of the pre-stage alone breaks is broken when the event starts)", "RiftSetRelaxationFailure", fail, &fail, NULL));
    PetscCall(RiftSetRelaxationFailure(rift, fail));
  }
  PetscCall(PetscOptionsInt("-rift_relax_monitor", "Print the time and the largest speeds of the relaxation pre-stage every n steps (0: never)", "RiftSetRelaxation", rift->relax.monitor, &rift->relax.monitor, NULL));
  PetscCheck(rift->relax.monitor >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_relax_monitor %" PetscInt_FMT " must be non-negative (steps; 0: never)", rift->relax.monitor);
  PetscCall(PetscOptionsString("-rift_relax_file", "Relaxed state: read instead of relaxing if it exists, else written after the pre-stage", "RiftSetRelaxation", file, file, sizeof(file), NULL));
  PetscCall(RiftSetRelaxation(rift, tmax, c, v, file));
  PetscFunctionReturn(0);
}

/* at set-up, before a checkpoint is read: an existing relaxed state replaces the pre-stage (and is read as
   the restart); after it, if the pre-stage is due: failure off and damping on in every module */
PetscErrorCode RiftRelaxSetUp_Private(Rift rift, PetscBool beforeload)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  if (rift->relax.time <= 0) PetscFunctionReturn(0);
  if (beforeload) {
    if (!rift->relax.file[0]) PetscFunctionReturn(0);
    PetscMPIInt rank;
    PetscBool   exists = PETSC_FALSE;
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    if (!rank) exists = (PetscBool)(access(rift->relax.file, R_OK) == 0);
    PetscCallMPI(MPI_Bcast(&exists, 1, MPIU_BOOL, 0, comm));
    if (exists && !rift->restart_file[0]) { /* with -rift_restart the run continues an event: no pre-stage, no relaxed state */
      PetscCall(PetscStrncpy(rift->restart_file, rift->relax.file, sizeof(rift->restart_file)));
      rift->relax.loaded = PETSC_TRUE;
    }
    PetscFunctionReturn(0);
  }
  if (rift->restarted) PetscFunctionReturn(0); /* relaxed already (the file), or a restart of the event */
  rift->relax.on = PETSC_TRUE;
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->prestage) PetscCall((*rift->phys[k]->ops->prestage)(rift->phys[k], PETSC_TRUE, rift->relax.damping));
  if (rift->relax.hook) {
    PetscBool wait = PETSC_FALSE;
    PetscCall((*rift->relax.hook)(rift, RIFT_PRESTAGE_BEGIN, &wait, rift->relax.hookctx));
  }
  PetscFunctionReturn(0);
}

/* the largest speeds, over all ranks: v[0] of the water, v[1] of every other particle (the solids).  The
   pre-stage ends on both: a free surface keeps a few mm/s of spurious motion that damping does not remove
   (its particles see a truncated kernel), so the water has its own, looser bound */
static PetscErrorCode MaxSpeeds(Rift rift, PetscReal v[2], PetscReal at[3])
{
  const PetscReal *x;
  PetscReal        m[2] = {0, 0};
  PetscInt         best = -1; /* the fastest solid particle here */

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    PetscReal v2 = 0;
    for (PetscInt d = 0; d < rift->dim; d++) v2 += x[i * rift->bs + rift->voff + d] * x[i * rift->bs + rift->voff + d];
    const int w = rift->st->phase[i] == RIFT_PHASE_WATER ? 0 : 1;
    if (w && v2 > m[1]) best = i;
    m[w] = PetscMax(m[w], v2);
  }
  if (at) { /* -rift_relax_monitor: where the fastest solid is (the lowest rank holding it tells) */
    MPI_Comm comm = PetscObjectComm((PetscObject)rift);
    struct {
      double v;
      int    rank;
    } loc = {best >= 0 ? (double)m[1] : -1.0, 0}, glob; /* MPI_DOUBLE_INT */
    PetscCallMPI(MPI_Comm_rank(comm, &loc.rank));
    for (PetscInt d = 0; d < 3; d++) at[d] = best >= 0 && d < rift->dim ? x[best * rift->bs + rift->xoff + d] : 0;
    PetscCallMPI(MPI_Allreduce(&loc, &glob, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm));
    PetscCallMPI(MPI_Bcast(at, 3, MPIU_REAL, glob.rank, comm));
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCallMPI(MPI_Allreduce(m, v, 2, MPIU_REAL, MPI_MAX, PetscObjectComm((PetscObject)rift)));
  v[0] = std::sqrt(v[0]), v[1] = std::sqrt(v[1]);
  PetscFunctionReturn(0);
}

/* after every step of the pre-stage: it ends once nothing moves faster than the end speed (tested every
   10 steps: a global reduction) */
PetscErrorCode RiftRelaxPostStep_Private(Rift rift)
{
  PetscInt step;

  PetscFunctionBegin;
  if (!rift->relax.on) PetscFunctionReturn(0);
  PetscBool wait = PETSC_FALSE;
  if (rift->relax.hook) PetscCall((*rift->relax.hook)(rift, RIFT_PRESTAGE_STEP, &wait, rift->relax.hookctx));
  PetscCall(TSGetStepNumber(rift->ts, &step));
  const PetscBool show = (PetscBool)(rift->relax.monitor > 0 && step % rift->relax.monitor == 0), test = (PetscBool)(step % 10 == 0 && !wait);
  if (!test && !show) PetscFunctionReturn(0);
  PetscReal v[2], at[3];
  PetscCall(MaxSpeeds(rift, v, show ? at : NULL));
  rift->relax.vmax = v[1], rift->relax.vwater = v[0];
  if (show) {
    PetscReal t;
    PetscCall(TSGetTime(rift->ts, &t));
    PetscCall(PetscPrintf(PetscObjectComm((PetscObject)rift), "pre-stage step %" PetscInt_FMT " t %.6e s: largest speed %.4e m/s (solids, at %g %g %g m), %.4e m/s (water)%s\n", step, (double)t, (double)v[1], (double)at[0], (double)at[1], (double)at[2], (double)v[0], wait ? " (the scene waits)" : ""));
  }
  if (test && v[1] < rift->relax.speed && v[0] < rift->relax.speed_water) PetscCall(TSSetConvergedReason(rift->ts, TS_CONVERGED_USER));
  PetscFunctionReturn(0);
}

/* RiftSolve's first part: the pre-stage, then the switch to the event at t0 = 0 */
PetscErrorCode RiftRelaxSolve_Private(Rift rift)
{
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);
  PetscReal tmax, t, dt0;
  PetscInt  steps;

  PetscFunctionBegin;
  if (!rift->relax.on) PetscFunctionReturn(0);
  PetscCall(TSGetMaxTime(rift->ts, &tmax));
  PetscCall(TSGetTimeStep(rift->ts, &dt0)); /* the event starts with it: the pre-stage's last step may be cut short to land on its end */
  PetscCall(TSSetMaxTime(rift->ts, rift->relax.time));
  PetscCall(TSSolve(rift->ts, NULL));
  PetscCall(TSGetTime(rift->ts, &t));
  PetscCall(TSGetStepNumber(rift->ts, &steps));
  {
    PetscReal v[2];
    PetscCall(MaxSpeeds(rift, v, NULL));
    rift->relax.vmax = v[1], rift->relax.vwater = v[0];
  }
  rift->relax.t = t, rift->relax.steps = steps;
  PetscCheck(rift->relax.vmax < rift->relax.speed && rift->relax.vwater < rift->relax.speed_water, comm, PETSC_ERR_NOT_CONVERGED, "The relaxation pre-stage did not bring the largest speed below %g m/s (solids) and %g m/s (water) within %g s (%" PetscInt_FMT " steps; they are %g and %g m/s): raise -rift_relax_time, or set -rift_relax_damping near twice the lowest angular frequency of the structure (docs/starts.md)%s", (double)rift->relax.speed, (double)rift->relax.speed_water, (double)rift->relax.time, steps, (double)rift->relax.vmax, (double)rift->relax.vwater,
             rift->relax.failure ? ".  Failure was on in the pre-stage (-rift_relax_failure): if its load alone keeps breaking the structure (a crack that runs, loose fragments), it cannot come to rest; -rift_relax_monitor <n> shows where the fastest particle is, -rift_relax_failure 0 relaxes without failure (what is overstressed then breaks when the event starts), or lower the load" : "");
  /* the event: failure on, damping off, the clock at t0 = 0, the rates of the relaxed state without damping */
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->prestage) PetscCall((*rift->phys[k]->ops->prestage)(rift->phys[k], PETSC_FALSE, 0.0));
  rift->relax.on = PETSC_FALSE;
  if (rift->relax.hook) {
    PetscBool wait = PETSC_FALSE;
    PetscCall((*rift->relax.hook)(rift, RIFT_PRESTAGE_END, &wait, rift->relax.hookctx));
  }
  rift->relax.done = PETSC_TRUE;
  PetscCall(TSSetTime(rift->ts, 0.0));
  PetscCall(TSSetStepNumber(rift->ts, 0));
  PetscCall(TSSetMaxTime(rift->ts, tmax));
  PetscCall(TSSetTimeStep(rift->ts, dt0));
  PetscCall(TSSetConvergedReason(rift->ts, TS_CONVERGED_ITERATING));
  rift->last_monitor_step = -1;
  rift->nextout           = 0;
  {
    Vec       F0, Y, F;
    PetscBool fsal;
    PetscCall(TSRiftKDKGetRates_Private(rift->ts, &F0, &Y, &fsal));
    if (fsal) {
      const PetscReal *f, *x;
      PetscCall(VecDuplicate(rift->X, &F));
      PetscCall(RiftRHSFunction(rift->ts, 0.0, rift->X, F, rift));
      PetscCall(VecGetArrayRead(F, &f));
      PetscCall(VecGetArrayRead(rift->X, &x));
      PetscCall(TSRiftKDKSetRates_Private(rift->ts, f, x));
      PetscCall(VecRestoreArrayRead(rift->X, &x));
      PetscCall(VecRestoreArrayRead(F, &f));
      PetscCall(VecDestroy(&F));
    }
  }
  if (rift->relax.file[0]) PetscCall(RiftCheckpointWrite(rift, rift->relax.file)); /* for the next run of this geometry */
  PetscFunctionReturn(0);
}

PetscErrorCode RiftRelaxView_Private(Rift rift, PetscViewer viewer)
{
  PetscFunctionBegin;
  if (rift->relax.time <= 0) PetscFunctionReturn(0);
  if (rift->relax.loaded) PetscCall(PetscViewerASCIIPrintf(viewer, "relaxation pre-stage: the relaxed state read from %s\n", rift->relax.file));
  else if (rift->relax.done) PetscCall(PetscViewerASCIIPrintf(viewer, "relaxation pre-stage: %g s in %" PetscInt_FMT " steps (damping %g 1/s, failure %s, water %s), largest speed at its end %g m/s (bound %g), of the water %g m/s (bound %g)%s%s\n", (double)rift->relax.t, rift->relax.steps, (double)rift->relax.damping, rift->relax.failure ? "on" : "off", rift->relax.hold_water ? "held" : "coupled", (double)rift->relax.vmax, (double)rift->relax.speed, (double)rift->relax.vwater, (double)rift->relax.speed_water, rift->relax.file[0] ? "; written to " : "", rift->relax.file));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "relaxation pre-stage: at most %g s, damping %g 1/s, failure %s, water %s, until no solid particle is faster than %g m/s and no water particle than %g m/s%s%s\n", (double)rift->relax.time, (double)rift->relax.damping, rift->relax.failure ? "on" : "off", rift->relax.hold_water ? "held" : "coupled", (double)rift->relax.speed, (double)rift->relax.speed_water, rift->relax.file[0] ? "; relaxed state to " : "", rift->relax.file));
  PetscFunctionReturn(0);
}
