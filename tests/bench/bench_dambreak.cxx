static const char help[] = "Throughput benchmark: the 2D dam break scene through the public Rift API.\n"
                           "Runs -bench_warmup W steps (default 20), then times exactly -bench_steps M more steps (default 200)\n"
                           "and prints particle-steps per second per core, counting water particles only and all particles.\n"
                           "Default resolution -rift_dambreak_nx 187 (187 x 374 = 69,938 water particles).\n"
                           "Options: -bench_warmup, -bench_steps, -bench_log (count neighbour-list rebuilds through PETSc\n"
                           "logging; default true), -bench_until T (only run to time T, untimed: with -rift_checkpoint_* it\n"
                           "prepares a later state to time from with -rift_restart), any -rift_* / -ts_* option.\n"
                           "Last line: BENCH code=rift water=<n> all=<n> ranks=<p> warmup=<W> steps=<M> time=<s>\n"
                           "           water_psps_core=<..> all_psps_core=<..> rebuilds=<k|-1>\n";

#include <rift.h>

int main(int argc, char **argv)
{
  Rift           rift;
  TS             ts;
  PetscInt       warmup = 20, nsteps = 200, nwater_loc = 0, nloc, step0, step1;
  PetscInt64     nwater, nall;
  PetscInt       nglobal;
  PetscMPIInt    size;
  PetscBool      flg, uselog = PETSC_TRUE, logon;
  PetscLogDouble t0, t1;
  PetscReal      time0, time1;
  PetscLogStage  stage;
  PetscLogEvent  evnb   = -1;
  int            rebuilds = -1;
  const PetscInt *ph;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_warmup", &warmup, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_steps", &nsteps, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-bench_log", &uselog, NULL));
  PetscReal until = 0;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_until", &until, NULL));
  PetscCheck(warmup >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-bench_warmup %" PetscInt_FMT " must be at least 1: the first step sets up the TS and evaluates the first rates", warmup);
  PetscCheck(nsteps >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-bench_steps %" PetscInt_FMT " must be at least 1", nsteps);
  PetscCall(PetscOptionsHasName(NULL, NULL, "-rift_dambreak_nx", &flg));
  if (!flg) PetscCall(PetscOptionsSetValue(NULL, "-rift_dambreak_nx", "187"));

  /* neighbour-list rebuilds are counted from the RiftNeighbors log event: needs PETSc logging */
  PetscCall(PetscLogIsActive(&logon));
  if (!logon && uselog) PetscCall(PetscLogDefaultBegin());
  PetscCall(PetscLogIsActive(&logon));
  PetscCall(PetscLogStageRegister("BenchTimed", &stage));

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEDAMBREAK));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));

  PetscCall(RiftGetLocalSize(rift, &nloc));
  PetscCall(RiftGetPhases(rift, &ph));
  for (PetscInt i = 0; i < nloc; i++)
    if (ph[i] == RIFT_PHASE_WATER) nwater_loc++;
  {
    PetscInt64 l = nwater_loc;
    PetscCallMPI(MPI_Allreduce(&l, &nwater, 1, MPIU_INT64, MPI_SUM, PETSC_COMM_WORLD));
  }
  PetscCall(RiftGetGlobalSize(rift, &nglobal));
  nall = nglobal;

  /* step-limited runs: the final time must not stop them (TSSolve stops at whichever comes first) */
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(TSSetMaxTime(ts, PETSC_MAX_REAL));

  if (until > 0) { /* preparation only: run to this time (with -rift_checkpoint_* to keep the state) */
    PetscCall(TSSetMaxTime(ts, until));
    PetscCall(TSSetMaxSteps(ts, PETSC_MAX_INT));
    PetscCall(RiftSolve(rift));
    PetscCall(RiftGetTime(rift, &time0));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "ran to t = %.4e s (preparation, not timed)\n", (double)time0));
    PetscCall(RiftDestroy(&rift));
    PetscCall(PetscFinalize());
    return 0;
  }
  /* warm-up: TS set-up, first (non-FSAL) rate evaluation, first neighbour lists, caches
     (steps count from the start step: a run restarted with -rift_restart begins later) */
  PetscInt start;
  PetscCall(RiftGetStepNumber(rift, &start));
  PetscCall(TSSetMaxSteps(ts, start + warmup));
  PetscCall(RiftSolve(rift));
  PetscCall(RiftGetStepNumber(rift, &step0));
  PetscCall(RiftGetTime(rift, &time0));
  PetscCheck(step0 == start + warmup, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "Warm-up ended at step %" PetscInt_FMT ", not %" PetscInt_FMT, step0, warmup);

  /* timed: TSSolve continues from the current step number up to the raised step limit */
  PetscCall(TSSetMaxSteps(ts, step0 + nsteps));
  PetscCall(PetscLogStagePush(stage));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  PetscCall(PetscTime(&t0));
  PetscCall(RiftSolve(rift));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  PetscCall(PetscTime(&t1));
  PetscCall(PetscLogStagePop());
  PetscCall(RiftGetStepNumber(rift, &step1));
  PetscCall(RiftGetTime(rift, &time1));
  PetscCheck(step1 - step0 == nsteps, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "Timed run made %" PetscInt_FMT " steps, not %" PetscInt_FMT, step1 - step0, nsteps);

  PetscReal halo = -1, migr = -1;
  if (logon) {
    PetscEventPerfInfo info;
    PetscCall(PetscLogEventGetId("RiftNeighbors", &evnb));
    PetscCall(PetscLogEventGetPerfInfo(stage, evnb, &info));
    rebuilds = info.count;
    /* share of the timed steps spent on ghosts (building the SF, updating ghost values) and on
       migration + rebalancing, on the slowest rank */
    const char *hev[2] = {"RiftGhosts", "RiftGhostUpdate"}, *mev[2] = {"RiftMigrate", "RiftBalance"};
    PetscReal   loc[2] = {0, 0}, glob[2];
    for (int k = 0; k < 2; k++) {
      PetscLogEvent e;
      PetscCall(PetscLogEventGetId(hev[k], &e));
      PetscCall(PetscLogEventGetPerfInfo(stage, e, &info));
      loc[0] += info.time;
      PetscCall(PetscLogEventGetId(mev[k], &e));
      PetscCall(PetscLogEventGetPerfInfo(stage, e, &info));
      loc[1] += info.time;
    }
    PetscCallMPI(MPI_Allreduce(loc, glob, 2, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
    halo = glob[0] / (PetscReal)(t1 - t0);
    migr = glob[1] / (PetscReal)(t1 - t0);
  }
  PetscInt   ngl;
  PetscInt64 ng, ngs;
  PetscReal  imb;
  PetscCall(RiftGetGhostCount(rift, &ngl, NULL));
  ng = ngl;
  PetscCallMPI(MPI_Allreduce(&ng, &ngs, 1, MPIU_INT64, MPI_SUM, PETSC_COMM_WORLD));
  PetscCall(RiftGetLoadBalance(rift, &imb, NULL, NULL));

  const PetscReal wall = (PetscReal)(t1 - t0);
  const PetscReal rw = (PetscReal)nwater * nsteps / wall / size, ra = (PetscReal)nall * nsteps / wall / size;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Dam break benchmark: %" PetscInt64_FMT " water + %" PetscInt64_FMT " wall particles on %d rank(s)\n", nwater, nall - nwater, size));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "warm-up %" PetscInt_FMT " steps to t = %.4e s; timed %" PetscInt_FMT " steps to t = %.4e s in %.3f s (%.3f ms/step)\n", warmup, (double)time0, nsteps, (double)time1, (double)wall, (double)(1e3 * wall / nsteps)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particle-steps/s/core: water %.4e, all %.4e\n", (double)rw, (double)ra));
  if (rebuilds >= 0) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "neighbour-list rebuilds in the timed steps: %d\n", rebuilds));
  else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "neighbour-list rebuilds: not counted (PETSc logging off: -bench_log or -log_view)\n"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "ghost particles on all ranks %" PetscInt64_FMT " (%.4f of the particles), work imbalance %.3f; ghost share of the timed steps %.4f, migration + balance share %.4f\n", ngs, (double)ngs / (double)nall, (double)imb, (double)halo, (double)migr));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "BENCH code=rift water=%" PetscInt64_FMT " all=%" PetscInt64_FMT " ranks=%d warmup=%" PetscInt_FMT " steps=%" PetscInt_FMT " time=%.6f water_psps_core=%.6e all_psps_core=%.6e rebuilds=%d ghosts=%" PetscInt64_FMT " halo_share=%.5f migrate_share=%.5f imbalance=%.4f t0=%.5e\n", nwater, nall, size, warmup,
                        nsteps, (double)wall, (double)rw, (double)ra, rebuilds, ngs, (double)halo, (double)migr, (double)imb, (double)time0));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
