static const char help[] = "Rock throughput benchmark: an intact elastic rock block (tunnel rock of docs/physics.md §8.2:\n"
                           "E 3 GPa, nu 0.3, rho 2500, dp 0.2 m) of NX x NY particles under gravity on three layers of\n"
                           "fixed rock, failure checks on.  Times -bench_steps steps after -bench_warmup and prints\n"
                           "particle-steps per second per core.  -bench_contact adds the contact module (and its state).\n"
                           "Options: -bench_nx, -bench_ny (265 x 265 = 70,225), -rift_h_over_dp (1.0, the paper's for rock).\n";
#include <rift.h>

static PetscInt  bnx = 265, bny = 265;
static PetscBool bcontact = PETSC_FALSE;

static PetscErrorCode SceneBlock(Rift rift)
{
  const PetscReal  dp = 0.2, g[2] = {0, -9.8};
  RiftRockMaterial m = {2500.0, 3e9, 0.3, 25e6, 12.5e6, 35.0, 1.0};

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, 1.0));
  const PetscReal lo[2] = {-1, -2}, hi[2] = {bnx * dp + 1, bny * dp + 1}, blo[2] = {0, 0}, bhi[2] = {bnx * dp, bny * dp}, flo[2] = {0, -3 * dp}, fhi[2] = {bnx * dp, 0};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetGravity(rift, g));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  if (bcontact) PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftSetBody(rift, 0, 1));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, flo, fhi, NULL));
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, blo, bhi, NULL));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift           rift;
  TS             ts;
  PetscInt       warmup = 20, nsteps = 100, N, s0, s1;
  PetscLogDouble w0, w1;
  PetscMPIInt    size;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_nx", &bnx, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_ny", &bny, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_warmup", &warmup, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_steps", &nsteps, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-bench_contact", &bcontact, NULL));
  PetscCheck(bnx > 0 && bny > 0 && nsteps > 0 && warmup >= 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-bench_nx, -bench_ny, -bench_steps must be positive and -bench_warmup non-negative");
  PetscCall(RiftSceneRegister("rockblock", SceneBlock));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "rockblock"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(RiftGetGlobalSize(rift, &N));
  if (warmup) {
    PetscCall(TSSetMaxSteps(ts, warmup));
    PetscCall(RiftSolve(rift));
  }
  PetscCall(TSGetStepNumber(ts, &s0));
  PetscCall(TSSetMaxSteps(ts, warmup + nsteps));
  PetscCall(TSSetMaxTime(ts, 1e30));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  PetscCall(PetscTime(&w1));
  PetscCall(TSGetStepNumber(ts, &s1));
  {
    PetscInt64      nt, ns;
    const PetscReal wall = w1 - w0, rate = (PetscReal)N * (s1 - s0) / wall / size;
    PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Rock block benchmark: %" PetscInt_FMT " particles on %d rank(s), contact %s; %" PetscInt_FMT " timed steps in %.3f s (%.3f ms/step); cracks %" PetscInt64_FMT "\n", N, size, bcontact ? "on" : "off", s1 - s0, (double)wall, (double)(1e3 * wall / (s1 - s0)), nt + ns));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "BENCH code=rift_rock particles=%" PetscInt_FMT " ranks=%d steps=%" PetscInt_FMT " time=%.6f psps_core=%.6e contact=%d\n", N, size, s1 - s0, (double)wall, (double)rate, (int)bcontact));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
