static const char help[] = "Throughput benchmark: the 2D dam break scene through the public Rift API.\n"
                           "Runs -bench_warmup W steps (default 20), then times exactly -bench_steps M more steps (default 200)\n"
                           "and prints particle-steps per second per core, counting water particles only and all particles.\n"
                           "Default resolution -rift_dambreak_nx 187 (187 x 374 = 69,938 water particles).\n"
                           "Options: -bench_warmup, -bench_steps, -bench_log (count neighbour-list rebuilds through PETSc\n"
                           "logging; default true), any -rift_* / -ts_* option of the dam break scene.\n"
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

  /* warm-up: TS set-up, first (non-FSAL) rate evaluation, first neighbour lists, caches */
  PetscCall(TSSetMaxSteps(ts, warmup));
  PetscCall(RiftSolve(rift));
  PetscCall(RiftGetStepNumber(rift, &step0));
  PetscCall(RiftGetTime(rift, &time0));
  PetscCheck(step0 == warmup, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "Warm-up ended at step %" PetscInt_FMT ", not %" PetscInt_FMT, step0, warmup);

  /* timed: TSSolve continues from the current step number up to the raised step limit */
  PetscCall(TSSetMaxSteps(ts, warmup + nsteps));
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

  if (logon) {
    PetscEventPerfInfo info;
    PetscCall(PetscLogEventGetId("RiftNeighbors", &evnb));
    PetscCall(PetscLogEventGetPerfInfo(stage, evnb, &info));
    rebuilds = info.count;
  }

  const PetscReal wall = (PetscReal)(t1 - t0);
  const PetscReal rw = (PetscReal)nwater * nsteps / wall / size, ra = (PetscReal)nall * nsteps / wall / size;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Dam break benchmark: %" PetscInt64_FMT " water + %" PetscInt64_FMT " wall particles on %d rank(s)\n", nwater, nall - nwater, size));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "warm-up %" PetscInt_FMT " steps to t = %.4e s; timed %" PetscInt_FMT " steps to t = %.4e s in %.3f s (%.3f ms/step)\n", warmup, (double)time0, nsteps, (double)time1, (double)wall, (double)(1e3 * wall / nsteps)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particle-steps/s/core: water %.4e, all %.4e\n", (double)rw, (double)ra));
  if (rebuilds >= 0) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "neighbour-list rebuilds in the timed steps: %d\n", rebuilds));
  else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "neighbour-list rebuilds: not counted (PETSc logging off: -bench_log or -log_view)\n"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "BENCH code=rift water=%" PetscInt64_FMT " all=%" PetscInt64_FMT " ranks=%d warmup=%" PetscInt_FMT " steps=%" PetscInt_FMT " time=%.6f water_psps_core=%.6e all_psps_core=%.6e rebuilds=%d\n", nwater, nall, size, warmup,
                        nsteps, (double)wall, (double)rw, (double)ra, rebuilds));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
