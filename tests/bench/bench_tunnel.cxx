static const char help[] = "Karst-tunnel benchmark (issue 6): the tunnel scene (docs/physics.md §8.2; -rift_tunnel_*, default\n"
                           "R = 6, D = 1, K = 1 at the paper's dp = 0.2 m) timed over -bench_steps steps after -bench_warmup.\n"
                           "Prints particle-steps per second per core and the wall time the full -bench_tmax (2 s) would take\n"
                           "at the measured cost per step and the current stable dt (the dt falls a little once water\n"
                           "accelerates, so this is a lower bound).  -log_view gives the breakdown by event.\n";
#include <rift.h>

int main(int argc, char **argv)
{
  Rift           rift;
  TS             ts;
  PetscInt       warmup = 10, nsteps = 50, N, s0, s1;
  PetscReal      tmax = 2.0, t0, t1, dt;
  PetscLogDouble w0, w1;
  PetscMPIInt    size;
  PetscBool      info = PETSC_FALSE;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Tunnel benchmark", "");
  PetscCall(PetscOptionsInt("-bench_warmup", "Untimed steps first", "", warmup, &warmup, NULL));
  PetscCall(PetscOptionsInt("-bench_steps", "Timed steps", "", nsteps, &nsteps, NULL));
  PetscCall(PetscOptionsReal("-bench_tmax", "Simulated time the extrapolated wall time is for (s)", "", tmax, &tmax, NULL));
  PetscCall(PetscOptionsBool("-bench_info", "Print the set-up (particles, the rock's h/dp) and stop", "", info, &info, NULL));
  PetscOptionsEnd();
  PetscCheck(nsteps > 0 && warmup >= 0 && tmax > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-bench_steps and -bench_tmax must be positive, -bench_warmup non-negative");
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENETUNNEL));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(RiftGetGlobalSize(rift, &N));
  if (info) {
    PetscReal hr;
    PetscCall(RiftGetPhaseSmoothing(rift, RIFT_PHASE_ROCK, &hr));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "BENCHINFO particles=%" PetscInt_FMT " hdp_rock=%g\n", N, (double)hr));
    PetscCall(RiftDestroy(&rift));
    PetscCall(PetscFinalize());
    return 0;
  }
  PetscCall(TSSetMaxTime(ts, 1e30));
  if (warmup) {
    PetscCall(TSSetMaxSteps(ts, warmup));
    PetscCall(RiftSolve(rift));
  }
  PetscCall(TSGetStepNumber(ts, &s0));
  PetscCall(TSGetTime(ts, &t0));
  PetscCall(TSSetMaxSteps(ts, warmup + nsteps));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  PetscCall(PetscTime(&w1));
  PetscCall(TSGetStepNumber(ts, &s1));
  PetscCall(TSGetTime(ts, &t1));
  dt = (t1 - t0) / (s1 - s0);
  {
    const PetscReal wall = w1 - w0, rate = (PetscReal)N * (s1 - s0) / wall / size, full = wall / (s1 - s0) * tmax / dt;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Tunnel benchmark: %" PetscInt_FMT " particles on %d rank(s); %" PetscInt_FMT " timed steps in %.3f s (%.2f ms/step), dt %.3e s; %.0f steps and about %.0f s for %g s simulated\n", N, size, s1 - s0, (double)wall, (double)(1e3 * wall / (s1 - s0)), (double)dt, (double)(tmax / dt), (double)full, (double)tmax));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "BENCH code=rift_tunnel particles=%" PetscInt_FMT " ranks=%d steps=%" PetscInt_FMT " time=%.6f psps_core=%.6e dt=%.6e full_s=%.1f\n", N, size, s1 - s0, (double)wall, (double)rate, (double)dt, (double)full));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
