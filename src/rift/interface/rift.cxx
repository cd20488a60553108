/* The Rift object: package registration, Create / SetFromOptions / SetUp / Solve / View / Destroy. */
#include <riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

PetscClassId  RIFT_CLASSID, RIFTPHYSICS_CLASSID;
PetscLogEvent RIFT_SetUp, RIFT_Solve, RIFT_RHS, RIFT_Neighbors, RIFT_Ghosts, RIFT_GhostUpdate, RIFT_Migrate, RIFT_Balance, RIFT_Output, RIFT_Monitor, RIFT_Checks, RIFT_Checkpoint;
const char *const RiftPartitionTypes[] = {"rcb", "dmda", "RiftPartitionType", "RIFT_PARTITION_", NULL};
PetscFunctionList RiftSceneList = NULL, RiftKernelList = NULL, RiftPhysicsList = NULL;
const char *const RiftPhases[] = {"water", "wall", "rock", "RiftPhase", "RIFT_PHASE_", NULL};
/** @cond PRIVATE  (Doxygen skips it: a static member of a class of riftimpl.h, which it does not read) */
thread_local const RiftKernelFunctions *RiftUserKernelRef::f = NULL;
/** @endcond */

static PetscBool RiftPackageInitialized = PETSC_FALSE;

/**
 * @brief RiftFinalizePackage - frees the registries of scenes, kernels and physics modules and marks the Rift package
 * as not initialized.
 *
 * RiftInitializePackage() registers it with PetscRegisterFinalize(), so PetscFinalize() calls it; a user program
 * does not need to.
 *
 * @par Not collective
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftInitializePackage()
 */
PetscErrorCode RiftFinalizePackage(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListDestroy(&RiftSceneList));
  PetscCall(PetscFunctionListDestroy(&RiftKernelList));
  PetscCall(PetscFunctionListDestroy(&RiftPhysicsList));
  RiftPackageInitialized = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftInitializePackage - registers the Rift classes, log events, scenes, kernels, physics modules and the
 * TS and TSAdapt types (TSRIFTKDK, TSADAPTRIFT).
 *
 * RiftCreate() and the Register functions call it, and calling it again does nothing, so a user program only needs
 * it to use TSRIFTKDK or TSADAPTRIFT without a Rift.  Call it after PetscInitialize().
 *
 * @par Not collective
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftFinalizePackage(), RiftCreate(), RiftSceneRegister()
 */
PetscErrorCode RiftInitializePackage(void)
{
  PetscFunctionBegin;
  if (RiftPackageInitialized) PetscFunctionReturn(0);
  RiftPackageInitialized = PETSC_TRUE;
  PetscCall(TSInitializePackage());
  PetscCall(DMInitializePackage());
  PetscCall(PetscClassIdRegister("Rift", &RIFT_CLASSID));
  PetscCall(PetscClassIdRegister("RiftPhysics", &RIFTPHYSICS_CLASSID));
  PetscCall(PetscLogEventRegister("RiftSetUp", RIFT_CLASSID, &RIFT_SetUp));
  PetscCall(PetscLogEventRegister("RiftSolve", RIFT_CLASSID, &RIFT_Solve));
  PetscCall(PetscLogEventRegister("RiftRHS", RIFT_CLASSID, &RIFT_RHS));
  PetscCall(PetscLogEventRegister("RiftNeighbors", RIFT_CLASSID, &RIFT_Neighbors));
  PetscCall(PetscLogEventRegister("RiftGhosts", RIFT_CLASSID, &RIFT_Ghosts));
  PetscCall(PetscLogEventRegister("RiftGhostUpdate", RIFT_CLASSID, &RIFT_GhostUpdate));
  PetscCall(PetscLogEventRegister("RiftMigrate", RIFT_CLASSID, &RIFT_Migrate));
  PetscCall(PetscLogEventRegister("RiftBalance", RIFT_CLASSID, &RIFT_Balance));
  PetscCall(PetscLogEventRegister("RiftCheckpoint", RIFT_CLASSID, &RIFT_Checkpoint));
  PetscCall(PetscLogEventRegister("RiftOutput", RIFT_CLASSID, &RIFT_Output));
  PetscCall(PetscLogEventRegister("RiftMonitor", RIFT_CLASSID, &RIFT_Monitor));
  PetscCall(PetscLogEventRegister("RiftChecks", RIFT_CLASSID, &RIFT_Checks));
  PetscCall(RiftKernelRegisterAll());
  PetscCall(RiftPhysicsRegisterAll());
  PetscCall(RiftSceneRegisterAll());
  PetscCall(RiftTSRegisterAll());
  PetscCall(PetscRegisterFinalize(RiftFinalizePackage));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSceneRegister - adds a scene that -rift_scene and RiftSetSceneType() can select.
 *
 * The function runs in RiftSetUp() and builds the scene: it declares dimension, spacing, domain, physics modules and
 * materials (RiftSetDimension(), RiftSetSpacing(), RiftSetDomain(), RiftAddPhysics(), ...) and adds the particles
 * (RiftAddParticles(), RiftAddLatticeBox(), RiftAddWallLayers()); it may read options of its own.  A name already
 * registered is replaced.  tutorials/ex3_embed.cxx registers one.
 *
 * @par Not collective
 *
 * @param[in] name  the name of the scene
 * @param[in] setup the function that builds it
 *
 * @par Options Database Keys
 * - `-rift_scene <name>` - selects it
 *
 * @par Level
 * advanced
 *
 * @see RiftSetSceneType(), RiftSetUp(), RiftKernelRegister(), RiftPhysicsRegister()
 */
PetscErrorCode RiftSceneRegister(const char name[], PetscErrorCode (*setup)(Rift))
{
  PetscFunctionBegin;
  PetscCall(RiftInitializePackage());
  PetscCall(PetscFunctionListAdd(&RiftSceneList, name, setup));
  PetscFunctionReturn(0);
}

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
 * @brief RiftSetFromOptions - reads the Rift's own options from the options database.
 *
 * Call it after RiftCreate() (and RiftSetSceneType()) and before RiftSetUp().  The options of the scene
 * (`-rift_<scene>_*`), of the relaxation pre-stage (-rift_relax_*), of the physics modules (-rift_water_*, -rift_wall_*,
 * -rift_gravity, -rift_rock_*, -rift_contact_*, -rift_coupling_*), of the monitors (-rift_monitor_*) and of the TS
 * (-ts_*) are read in RiftSetUp(), after the scene, whether or not this is called.  Values out of range stop with an
 * error that names the option.
 *
 * @par Collective
 * on the Rift's communicator.
 *
 * @param[in] rift the Rift
 *
 * @par Options Database Keys
 * - `-rift_scene <dambreak>` - the scene (RiftSetSceneType())
 * - `-rift_kernel <cubic>` - the smoothing kernel: cubic, wendland, quintic or a registered one (RiftSetKernelType())
 * - `-rift_dp <dp>` - particle spacing (m), overrides the scene's (RiftSetSpacing())
 * - `-rift_h_over_dp <h/dp>` - smoothing length over spacing of every phase, overrides the scene's (RiftSetSpacing())
 * - `-rift_h_over_dp_water <h/dp>`, `-rift_h_over_dp_rock <h/dp>` - the same for one phase (RiftSetPhaseSmoothing())
 * - `-rift_cfl <0.25>` - CFL number of the water and the walls, dt <= cfl h/(c + |v|), in (0, 1]
 * - `-rift_cfl_rock <0.35>` - CFL number of the rock, in (0, 1] (RiftSetRockCFL())
 * - `-rift_cforce <0.25>` - force number, dt <= cforce sqrt(h/|a|), in (0, 1]
 * - `-rift_cvisc <0.125>` - viscous number, dt <= cvisc h^2/nu, in (0, 1]
 * - `-rift_skin <0.3>` - Verlet skin of the neighbour lists in units of dp, of every phase without its own option
 * - `-rift_skin_water <0.8>`, `-rift_skin_wall <0.3>`, `-rift_skin_rock <0.3>` - the skin of one phase
 * - `-rift_output_dir <dir>` - folder of the HDF5 output and its XDMF index (default none: no output; RiftWriteOutput())
 * - `-rift_output_interval <0>` - physical time between outputs (0: the initial and the final state only)
 * - `-rift_view` - print what the run does after the set-up, and how it went at the end (RiftView())
 * - `-rift_partition <rcb>` - decomposition over the ranks: rcb (recursive coordinate bisection) or dmda (slabs of the cell DMDA)
 * - `-rift_balance_threshold <1.2>` - recompute the bisection at a list rebuild when the work imbalance exceeds this (>= 1)
 * - `-rift_checkpoint_interval <0>` - write a checkpoint every this many steps (0: never; RiftCheckpointWrite())
 * - `-rift_checkpoint_file <file>` - the checkpoint's name (default `<output dir or .>/<scene>_checkpoint.h5`)
 * - `-rift_restart <file>` - restart from this checkpoint (same scene and options, any number of ranks)
 * - `-rift_test_lose_particle <gid>` - testing only: drop this global id at the first migration
 *
 * @par Level
 * beginner
 *
 * @see RiftCreate(), RiftSetUp(), RiftSolve(), RiftView()
 */
PetscErrorCode RiftSetFromOptions(Rift rift)
{
  char      buf[256];
  PetscBool flg;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscObjectOptionsBegin((PetscObject)rift);
  PetscCall(PetscOptionsFList("-rift_scene", "Scene (geometry, phases, materials)", "RiftSetSceneType", RiftSceneList, rift->scenetype, buf, sizeof(buf), &flg));
  if (flg || !rift->scene.setup) PetscCall(RiftSetSceneType(rift, flg ? buf : rift->scenetype));
  PetscCall(PetscOptionsFList("-rift_kernel", "Smoothing kernel", "RiftSetKernelType", RiftKernelList, rift->kernel.name, buf, sizeof(buf), &flg));
  if (flg) PetscCall(RiftSetKernelType(rift, buf));
  PetscCall(PetscOptionsReal("-rift_dp", "Particle spacing (default 0: the scene's)", "RiftSetSpacing", rift->user_dp, &rift->user_dp, &flg));
  if (flg) PetscCheck(rift->user_dp > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_dp %g must be positive: it is the particle spacing", (double)rift->user_dp);
  PetscCall(PetscOptionsReal("-rift_h_over_dp", "Smoothing length over spacing (default 0: the scene's)", "RiftSetSpacing", rift->user_hfac, &rift->user_hfac, &flg));
  if (flg) PetscCheck(rift->user_hfac > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_h_over_dp %g must be positive: h = h_over_dp * dp", (double)rift->user_hfac);
  PetscCall(PetscOptionsReal("-rift_h_over_dp_water", "Smoothing length over spacing of the water (and walls); a pair uses the larger h", "RiftSetPhaseSmoothing", rift->user_hphfac[RIFT_PHASE_WATER], &rift->user_hphfac[RIFT_PHASE_WATER], &flg));
  if (flg) PetscCheck(rift->user_hphfac[RIFT_PHASE_WATER] > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_h_over_dp_water %g must be positive", (double)rift->user_hphfac[RIFT_PHASE_WATER]);
  PetscCall(PetscOptionsReal("-rift_h_over_dp_rock", "Smoothing length over spacing of the rock; a pair uses the larger h", "RiftSetPhaseSmoothing", rift->user_hphfac[RIFT_PHASE_ROCK], &rift->user_hphfac[RIFT_PHASE_ROCK], &flg));
  if (flg) PetscCheck(rift->user_hphfac[RIFT_PHASE_ROCK] > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_h_over_dp_rock %g must be positive", (double)rift->user_hphfac[RIFT_PHASE_ROCK]);
  PetscCall(PetscOptionsReal("-rift_cfl", "CFL number of the water and walls: dt <= cfl h/(c + |v|)", "RiftComputeStableTimeStep", rift->cfl, &rift->cfl, NULL));
  PetscCheck(rift->cfl > 0 && rift->cfl <= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_cfl %g must lie in (0, 1]", (double)rift->cfl);
  rift->user_cfl_rock = rift->cfl_rock;
  PetscCall(PetscOptionsReal("-rift_cfl_rock", "CFL number of the rock, dt <= cfl h_rock/(c_rock + |v|) (a scene may set its own: the karst tunnel 0.45)", "RiftSetRockCFL", rift->user_cfl_rock, &rift->user_cfl_rock, &flg));
  if (!flg) rift->user_cfl_rock = -1;
  else {
    PetscCheck(rift->user_cfl_rock > 0 && rift->user_cfl_rock <= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_cfl_rock %g must lie in (0, 1]: it is c_rock dt / h_rock (docs/performance.md has the measured stability)", (double)rift->user_cfl_rock);
    rift->cfl_rock = rift->user_cfl_rock;
  }
  PetscCall(PetscOptionsReal("-rift_cforce", "Force number: dt <= cforce sqrt(h/|a|)", "RiftComputeStableTimeStep", rift->cforce, &rift->cforce, NULL));
  PetscCheck(rift->cforce > 0 && rift->cforce <= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_cforce %g must lie in (0, 1]", (double)rift->cforce);
  PetscCall(PetscOptionsReal("-rift_cvisc", "Viscous number: dt <= cvisc h^2/nu, nu the artificial viscosity's equivalent kinematic viscosity", "RiftComputeStableTimeStep", rift->cvisc, &rift->cvisc, NULL));
  PetscCheck(rift->cvisc > 0 && rift->cvisc <= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_cvisc %g must lie in (0, 1]", (double)rift->cvisc);
  { /* Verlet skins per phase (docs/performance.md, "Work only where the physics acts") */
    RiftNeighbors &nb = rift->st->nb;
    PetscBool      fall;
    PetscCall(PetscOptionsReal("-rift_skin", "Verlet skin of the neighbour lists, in units of dp: of every phase without its own -rift_skin_<phase>", "RiftNeighborsBuild", nb.skin, &nb.skin, &fall));
    PetscCheck(nb.skin >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_skin %g must be non-negative", (double)nb.skin);
    if (fall)
      for (PetscInt ph = 0; ph < RIFT_NUM_PHASES; ph++) nb.skinph[ph] = nb.skin;
    const char *const names[RIFT_NUM_PHASES] = {"-rift_skin_water", "-rift_skin_wall", "-rift_skin_rock"};
    const char *const helps[RIFT_NUM_PHASES] = {"Verlet skin of the water, in units of dp (fast water: a wider skin rebuilds the lists less often)", "Verlet skin of the walls, in units of dp", "Verlet skin of the rock, in units of dp"};
    for (PetscInt ph = 0; ph < RIFT_NUM_PHASES; ph++) {
      PetscCall(PetscOptionsReal(names[ph], helps[ph], "RiftNeighborsBuild", nb.skinph[ph], &nb.skinph[ph], NULL));
      PetscCheck(nb.skinph[ph] >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "%s %g must be non-negative", names[ph], (double)nb.skinph[ph]);
    }
  }
  PetscCall(PetscOptionsString("-rift_output_dir", "Folder for HDF5 output and the XDMF index (empty: no output)", "RiftWriteOutput", rift->outdir, rift->outdir, sizeof(rift->outdir), NULL));
  PetscCall(PetscOptionsReal("-rift_output_interval", "Physical time between outputs (0: initial and final only)", "RiftWriteOutput", rift->outinterval, &rift->outinterval, NULL));
  PetscCheck(rift->outinterval >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_output_interval %g must be non-negative", (double)rift->outinterval);
  PetscCall(PetscViewerDestroy(&rift->viewer)); /* a second RiftSetFromOptions() reopens it */
  PetscCall(PetscOptionsViewer("-rift_view", "View the Rift after set-up and at the end of the run (a viewer: stdout, ascii:run.txt)", "RiftView", &rift->viewer, &rift->viewfmt, &rift->view));
  PetscCall(PetscOptionsEnum("-rift_partition", "Domain decomposition over MPI ranks: recursive coordinate bisection of the particles, or the slabs of the cell DMDA", "RiftRedistribute", RiftPartitionTypes, (PetscEnum)rift->parttype, (PetscEnum *)&rift->parttype, NULL));
  PetscCall(PetscOptionsReal("-rift_balance_threshold", "Recompute the bisection at a list rebuild when the work imbalance (max/mean phase-weighted particles per rank) exceeds this", "RiftRedistribute", rift->balance_threshold, &rift->balance_threshold, NULL));
  PetscCheck(rift->balance_threshold >= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_balance_threshold %g must be >= 1 (it bounds max/mean work per rank)", (double)rift->balance_threshold);
  {
    PetscInt drop = -1;
    PetscCall(PetscOptionsInt("-rift_test_lose_particle", "Testing only: drop this global id at the first migration, to see the census stop the run", "RiftRedistribute", drop, &drop, NULL));
    rift->droptest = drop;
  }
  PetscCall(PetscOptionsInt("-rift_checkpoint_interval", "Write a checkpoint every this many steps (0: never)", "RiftCheckpointWrite", rift->ckpt_interval, &rift->ckpt_interval, NULL));
  PetscCheck(rift->ckpt_interval >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_checkpoint_interval %" PetscInt_FMT " must be >= 0 (steps between checkpoints)", rift->ckpt_interval);
  PetscCall(PetscOptionsString("-rift_checkpoint_file", "Checkpoint file (HDF5; written to a temporary name, then renamed)", "RiftCheckpointWrite", rift->ckpt_file, rift->ckpt_file, sizeof(rift->ckpt_file), NULL));
  PetscCall(PetscOptionsString("-rift_restart", "Restart from this checkpoint file (same scene and options; any number of ranks)", "RiftSetUp", rift->restart_file, rift->restart_file, sizeof(rift->restart_file), NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

/**
  @brief RiftSetOptionsPrefix - sets the prefix of all options of this Rift: its own, its scene's, its physics
  modules' and its TS's (`-PREFIXrift_dp`, `-PREFIXts_max_time`, ...), so that two Rift objects in one program can be
  configured apart.

  Call it before RiftSetFromOptions() and RiftSetUp(); the prefix must not start with a hyphen.  Options a tutorial
  program reads for itself (-tunnel_*, -hf_*) are the program's and do not take the prefix.

  @par Logically collective
  on the Rift's communicator.

  @param[in] rift   the Rift
  @param[in] prefix the prefix (NULL or "" removes it)

  @par Options Database Keys
  none

  @par Level
  intermediate

  @see RiftAppendOptionsPrefix(), RiftGetOptionsPrefix(), RiftSetFromOptions(), TSSetOptionsPrefix()
*/
PetscErrorCode RiftSetOptionsPrefix(Rift rift, const char prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)rift, prefix));
  PetscCall(RiftPassOptionsPrefix_Private(rift));
  PetscFunctionReturn(0);
}

/**
  @brief RiftAppendOptionsPrefix - appends to the prefix of all options of this Rift (see RiftSetOptionsPrefix()).

  @par Logically collective
  on the Rift's communicator.

  @param[in] rift   the Rift
  @param[in] prefix the text to append

  @par Options Database Keys
  none

  @par Level
  intermediate

  @see RiftSetOptionsPrefix(), RiftGetOptionsPrefix()
*/
PetscErrorCode RiftAppendOptionsPrefix(Rift rift, const char prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectAppendOptionsPrefix((PetscObject)rift, prefix));
  PetscCall(RiftPassOptionsPrefix_Private(rift));
  PetscFunctionReturn(0);
}

/**
  @brief RiftGetOptionsPrefix - the prefix of all options of this Rift (see RiftSetOptionsPrefix()).

  @par Not collective

  @param[in]  rift   the Rift
  @param[out] prefix the prefix (NULL if none; owned by the Rift)

  @par Options Database Keys
  none

  @par Level
  intermediate

  @see RiftSetOptionsPrefix(), RiftAppendOptionsPrefix()
*/
PetscErrorCode RiftGetOptionsPrefix(Rift rift, const char *prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscValidPointer(prefix, 2);
  PetscCall(PetscObjectGetOptionsPrefix((PetscObject)rift, prefix));
  PetscFunctionReturn(0);
}

/* the Rift's prefix on its children: the physics modules made so far (later ones take it at creation) and the TS */
PetscErrorCode RiftPassOptionsPrefix_Private(Rift rift)
{
  const char *prefix = ((PetscObject)rift)->prefix;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < rift->nphys; k++) PetscCall(PetscObjectSetOptionsPrefix((PetscObject)rift->phys[k], prefix));
  if (rift->ts) PetscCall(TSSetOptionsPrefix(rift->ts, prefix));
  PetscFunctionReturn(0);
}

/**
  @brief RiftViewFromOptions - views the Rift with the viewer an option names, as PETSc's XxxViewFromOptions().

  With `-rift_view` (or the given option, after the Rift's prefix) the Rift is viewed on stdout; with a viewer
  spec, e.g. `-rift_view ascii:run.txt`, on that viewer.  RiftSetUp() and RiftSolve() view with `-rift_view` by
  themselves; this is for a program that wants a view at another moment or under another option name.

  @par Collective
  on the Rift's communicator.

  @param[in] rift the Rift
  @param[in] obj  an object whose prefix to use instead of the Rift's (or NULL)
  @param[in] name the option name, e.g. "-rift_view"

  @par Options Database Keys
  the option `name`: `<viewer>[:file[:format]]`

  @par Level
  intermediate

  @see RiftView(), PetscObjectViewFromOptions()
*/
PetscErrorCode RiftViewFromOptions(Rift rift, PetscObject obj, const char name[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectViewFromOptions((PetscObject)rift, obj, name));
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftTSMonitor(TS ts, PetscInt step, PetscReal t, Vec X, void *ctx)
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

static PetscErrorCode RiftTSPreStep(TS ts)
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

static PetscErrorCode RiftTSPostStep(TS ts)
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
 * @brief RiftSetUp - builds the scene: runs the scene function, sets up only the physics modules it asked for (and
 * only their fields), creates the particles, the decomposition, the neighbour lists and the TS.
 *
 * RiftSolve() calls it; call it yourself to look at the particles before the run (RiftGetState(), RiftView()) or to
 * change the TS (RiftGetTS()).  A second call does nothing.  In order: the scene runs (it reads its `-rift_<scene>_*`
 * options), then the -rift_relax_* options are read (they override what the scene set with RiftSetRelaxation()) and
 * the pre-stage hook is called with RIFT_PRESTAGE_SETUP; the coupling module is added when the scene has water and
 * rock; the modules read their options and are set up in the order of their priorities; the particles get their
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
  PetscCall(TSSetPreStep(rift->ts, RiftTSPreStep));
  PetscCall(TSSetPostStep(rift->ts, RiftTSPostStep));
  PetscCall(TSMonitorSet(rift->ts, RiftTSMonitor, rift, NULL));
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
    /* PETSc 3.18's TSAdaptReset keeps the other adaptors' work vectors at the old local size */
    PetscCheck(size == 1 || ok1 || ok2, comm, PETSC_ERR_SUP, "-ts_adapt_type %s cannot follow particle migration between ranks in PETSc 3.18 (its work vectors keep the old size); use -ts_adapt_type rift (the default) or none on more than one rank", ((PetscObject)adapt)->type_name);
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
  if (rift->view) {
    PetscCall(PetscViewerPushFormat(rift->viewer, rift->viewfmt));
    PetscCall(RiftView(rift, rift->viewer));
    PetscCall(PetscViewerPopFormat(rift->viewer));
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
  if (rift->view) { /* how the run went: decomposition, balance and list rebuilds at the end */
    PetscViewer v = rift->viewer;
    PetscInt    steps;
    PetscCall(TSGetStepNumber(rift->ts, &steps));
    PetscCall(PetscViewerASCIIPrintf(v, "Rift at the end: %" PetscInt_FMT " steps\n", steps));
    PetscCall(PetscViewerASCIIPushTab(v));
    PetscCall(RiftDecompView(rift, v));
    PetscCall(PetscViewerASCIIPopTab(v));
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftView - prints what the run is: scene, kernel, spacing, domain and, after RiftSetUp(), the particles per
 * phase, the decomposition, the physics modules, the fields, the memory per particle, the stable step, the
 * pre-stage, the output and the TS.
 *
 * Only ASCII viewers print anything.
 *
 * @par Collective
 * on the Rift's communicator.
 *
 * @param[in] rift   the Rift
 * @param[in] viewer an ASCII viewer, or NULL for PETSC_VIEWER_STDOUT_ of the Rift's communicator
 *
 * @par Options Database Keys
 * - `-rift_view` - RiftSetUp() views the Rift on stdout
 *
 * @par Level
 * beginner
 *
 * @see RiftSetUp(), RiftSetFromOptions()
 */
PetscErrorCode RiftView(Rift rift, PetscViewer viewer)
{
  PetscBool iascii;
  MPI_Comm  comm;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(PetscObjectGetComm((PetscObject)rift, &comm));
  if (!viewer) PetscCall(PetscViewerASCIIGetStdout(comm, &viewer));
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &iascii));
  if (!iascii) PetscFunctionReturn(0);
  PetscCall(PetscObjectPrintClassNamePrefixType((PetscObject)rift, viewer));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  PetscCall(PetscViewerASCIIPrintf(viewer, "scene: %s, dimension %" PetscInt_FMT ", kernel %s (support %g h)\n", rift->scenetype, rift->dim, rift->kernel.name, (double)rift->kernel.f.support));
  if (rift->scene.view) { /* what the scene built */
    PetscCall(PetscViewerASCIIPushTab(viewer));
    PetscCall((*rift->scene.view)(rift, viewer));
    PetscCall(PetscViewerASCIIPopTab(viewer));
  }
  PetscCall(PetscViewerASCIIPrintf(viewer, "domain: [%g, %g] x [%g, %g]%s\n", (double)rift->lo[0], (double)rift->hi[0], (double)rift->lo[1], (double)rift->hi[1], rift->dim == 3 ? " x [..]" : ""));
  PetscCall(PetscViewerASCIIPrintf(viewer, "dp = %g, h = %g (h/dp = %g), support radius %g, wall layers %" PetscInt_FMT "\n", (double)rift->dp, (double)rift->h, (double)(rift->h / rift->dp), (double)rift->rc, rift->nlayers));
  if (rift->hph[RIFT_PHASE_WATER] != rift->hph[RIFT_PHASE_ROCK]) PetscCall(PetscViewerASCIIPrintf(viewer, "h per phase: water %g (h/dp %g), rock %g (h/dp %g); a water-rock pair uses the larger\n", (double)rift->hph[RIFT_PHASE_WATER], (double)(rift->hph[RIFT_PHASE_WATER] / rift->dp), (double)rift->hph[RIFT_PHASE_ROCK], (double)(rift->hph[RIFT_PHASE_ROCK] / rift->dp)));
  if (rift->setupcalled) {
    char sk[256] = "Verlet skins (in dp; a pair uses the mean):", piece0[64];
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++)
      if (rift->nphase[p]) {
        PetscCall(PetscSNPrintf(piece0, sizeof(piece0), " %s %g", RiftPhases[p], (double)rift->st->nb.skinph[p]));
        PetscCall(PetscStrlcat(sk, piece0, sizeof(sk)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", sk));
    size_t      bytes = 0;
    char line[1024], piece[256];
    PetscCall(PetscSNPrintf(line, sizeof(line), "particles: %" PetscInt64_FMT " total", rift->nglobal));
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++)
      if (rift->nphase[p]) {
        PetscCall(PetscSNPrintf(piece, sizeof(piece), ", %s %" PetscInt64_FMT, RiftPhases[p], rift->nphase[p]));
        PetscCall(PetscStrlcat(line, piece, sizeof(line)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    PetscCall(RiftDecompView(rift, viewer));
    PetscCall(PetscSNPrintf(line, sizeof(line), "physics modules (in order):"));
    for (PetscInt k = 0; k < rift->nphys; k++) {
      PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s", ((PetscObject)rift->phys[k])->type_name));
      PetscCall(PetscStrlcat(line, piece, sizeof(line)));
    }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    PetscCall(PetscViewerASCIIPushTab(viewer));
    for (PetscInt k = 0; k < rift->nphys; k++)
      if (rift->phys[k]->ops->view) PetscCall((*rift->phys[k]->ops->view)(rift->phys[k], viewer));
    PetscCall(PetscViewerASCIIPopTab(viewer));
    PetscCall(PetscSNPrintf(line, sizeof(line), "state (integrated): %" PetscInt_FMT " values per particle:", rift->bs));
    for (PetscInt c = 0; c < rift->nfield; c++)
      if (rift->field[c].flags & RIFT_FIELD_INTEGRATED) {
        PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s[%" PetscInt_FMT "]", rift->field[c].name, rift->field[c].bs));
        PetscCall(PetscStrlcat(line, piece, sizeof(line)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    PetscCall(PetscSNPrintf(line, sizeof(line), "fields (not integrated; m migrated, g ghosted, c checkpointed, w written):"));
    for (PetscInt c = 0; c < rift->nfield; c++) {
      const PetscInt fl = rift->field[c].flags;
      if (fl & RIFT_FIELD_INTEGRATED) continue;
      PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s[%" PetscInt_FMT "]%s%s%s%s%s", rift->field[c].name, rift->field[c].bs, fl ? " " : "", fl & RIFT_FIELD_MIGRATED ? "m" : "", fl & RIFT_FIELD_GHOSTED ? "g" : "", fl & RIFT_FIELD_CHECKPOINTED ? "c" : "", fl & RIFT_FIELD_WRITTEN ? "w" : ""));
      PetscCall(PetscStrlcat(line, piece, sizeof(line)));
    }
    for (PetscInt p = 0; p < rift->npairstore; p++) {
      PetscCall(PetscSNPrintf(piece, sizeof(piece), "; pair store %s[%" PetscInt_FMT " per entry]", rift->st->pairs[p].name, rift->st->pairs[p].nv));
      PetscCall(PetscStrlcat(line, piece, sizeof(line)));
    }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
    bytes = rift->swarmbytes;
    PetscCall(PetscViewerASCIIPrintf(viewer, "swarm fields: %" PetscInt_FMT " (%s), %zu bytes per particle\n", rift->nswarmfields, rift->swarmfieldnames, bytes));
    {
      size_t    integ, per = RiftStoreBytes(rift, &integ);
      PetscReal nbr        = rift->nlocal ? (PetscReal)rift->st->nb.nbr.size() / rift->nlocal : 0;
      PetscCall(PetscViewerASCIIPrintf(viewer, "memory: %zu bytes per particle on rank 0 (%zu B of integrated state; %.1f neighbour entries each)\n", per, integ, (double)nbr));
    }
    if (rift->cfl_rock > 0 && rift->hasphase[RIFT_PHASE_ROCK]) PetscCall(PetscViewerASCIIPrintf(viewer, "gravity: (%g, %g%s); stable dt %g (CFL %g, of the rock %g; force %g)\n", (double)rift->g[0], (double)rift->g[1], rift->dim == 3 ? ", ..." : "", (double)rift->dtstable, (double)rift->cfl, (double)rift->cfl_rock, (double)rift->cforce));
    else PetscCall(PetscViewerASCIIPrintf(viewer, "gravity: (%g, %g%s); stable dt %g (CFL %g, force %g)\n", (double)rift->g[0], (double)rift->g[1], rift->dim == 3 ? ", ..." : "", (double)rift->dtstable, (double)rift->cfl, (double)rift->cforce));
    PetscCall(RiftRelaxView_Private(rift, viewer));
    if (rift->output) PetscCall(PetscViewerASCIIPrintf(viewer, "output: HDF5 + XDMF in %s every %g\n", rift->outdir, (double)rift->outinterval));
    PetscCall(TSView(rift->ts, viewer));
  }
  PetscCall(PetscViewerASCIIPopTab(viewer));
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
