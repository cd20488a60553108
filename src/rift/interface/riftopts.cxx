/* The Rift's options: RiftSetFromOptions() and the options prefix passed on to the modules and the TS. */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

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
  { /* -rift_view 0 (false, no, off) still switches it off, as when it was a boolean */
    char      vb[16] = "";
    PetscBool has;
    PetscCall(PetscOptionsGetString(((PetscObject)rift)->options, ((PetscObject)rift)->prefix, "-rift_view", vb, sizeof(vb), &has));
    if (!has || !RiftOptionValueIsOff(vb)) PetscCall(PetscOptionsViewer("-rift_view", "View the Rift after set-up and at the end of the run (a viewer: stdout, ascii:run.txt; 0: off)", "RiftView", &rift->viewer, &rift->viewfmt, NULL));
  }
  if (rift->viewer) {
    PetscBool isascii;
    PetscCall(PetscObjectTypeCompare((PetscObject)rift->viewer, PETSCVIEWERASCII, &isascii));
    PetscCheck(isascii, PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "-rift_view: the Rift views itself as text; give no value (the terminal) or ascii:FILE, not a %s viewer", ((PetscObject)rift->viewer)->type_name);
  }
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
