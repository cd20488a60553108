static const char help[] = "RiftRockGetFailureIndex against its closed form (docs/physics.md §2): a block of rock at a uniform prescribed\n"
                           "stress, read at t = 0.  Three stress states (uniaxial tension, uniaxial compression, pure shear) with\n"
                           "c = 20 MPa, R_t = 10 MPa, phi = 30 deg and strength reduction K = 2: the index is max(sigma1 K/R_t,\n"
                           "tau/(c/K cos phi - sigma_m sin phi)).  A fourth state beyond the failure surface must break every particle\n"
                           "on the initial check (index 0 afterwards: broken particles carry none).  Then the rock's own h (RiftSetPhaseSmoothing).\n";
#include <rift.h>
#include <algorithm>
#include <cmath>
#include <vector>

static PetscReal sig0[4];      /* xx, yy, xy, zz */
static PetscReal hrock = 0; /* > 0: RiftSetPhaseSmoothing of the rock */

static PetscErrorCode Sigma0(const PetscReal x[], PetscReal sig[], void *ctx)
{
  PetscFunctionBegin;
  (void)x, (void)ctx;
  for (int k = 0; k < 4; k++) sig[k] = sig0[k];
  PetscFunctionReturn(0);
}

static PetscErrorCode SceneBlock(Rift rift)
{
  const PetscInt   n = 8;
  const PetscReal  dp = 0.1;
  RiftRockMaterial m = {2500.0, 1e10, 0.25, 20e6, 10e6, 30.0, 2.0};
  std::vector<PetscReal> x;

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, 1.3));
  if (hrock > 0) PetscCall(RiftSetPhaseSmoothing(rift, RIFT_PHASE_ROCK, hrock));
  const PetscReal lo[2] = {-1, -1}, hi[2] = {2, 2};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetInitialStress(rift, Sigma0, NULL));
  for (PetscInt j = 0; j < n; j++)
    for (PetscInt i = 0; i < n; i++) x.push_back((i + 0.5) * dp), x.push_back((j + 0.5) * dp);
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, n * n, x.data(), NULL, NULL));
  PetscFunctionReturn(0);
}

/* smallest and largest index over the particles after set-up (collective) */
static PetscErrorCode Index(PetscReal *lo, PetscReal *hi, PetscReal *h)
{
  Rift     rift;
  PetscInt n;

  PetscFunctionBegin;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "block"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetSpacing(rift, NULL, h));
  std::vector<PetscReal> fi((size_t)n);
  PetscCall(RiftRockGetFailureIndex(rift, fi.data()));
  PetscReal l[2] = {PETSC_MAX_REAL, PETSC_MAX_REAL}, g[2];
  for (PetscInt i = 0; i < n; i++) l[0] = PetscMin(l[0], fi[i]), l[1] = PetscMin(l[1], -fi[i]);
  PetscCallMPI(MPI_Allreduce(l, g, 2, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
  *lo = g[0], *hi = -g[1];
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  const PetscReal K = 2, c = 20e6 / K, Rt = 10e6 / K, sp = 0.5, cp = std::sqrt(3.0) / 2; /* phi = 30 deg */
  /* xx, yy, xy, zz (Pa, tension positive) and the closed form */
  const PetscReal states[4][4] = {{2e6, 0, 0, 0}, {-30e6, 0, 0, 0}, {0, 0, 4e6, 0}, {-60e6, 0, 0, 0}};
  const char     *names[4]     = {"uniaxial tension 2 MPa", "uniaxial compression 30 MPa", "pure shear 4 MPa", "compression 60 MPa (beyond)"};
  PetscReal       expect[4];
  PetscInt        fails = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(RiftSceneRegister("block", SceneBlock));
  for (int k = 0; k < 3; k++) {
    const PetscReal sxx = states[k][0], syy = states[k][1], sxy = states[k][2], szz = states[k][3];
    const PetscReal a = 0.5 * (sxx + syy), b = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    PetscReal       s[3] = {a + b, a - b, szz};
    std::sort(s, s + 3, [](PetscReal u, PetscReal v) { return u > v; });
    expect[k] = PetscMax(s[0] / Rt, 0.5 * (s[0] - s[2]) / (c * cp - 0.5 * (s[0] + s[2]) * sp));
  }
  expect[3] = 0; /* broken on the initial check */
  for (int k = 0; k < 4; k++) {
    PetscReal lo, hi, h;
    for (int q = 0; q < 4; q++) sig0[q] = states[k][q];
    PetscCall(Index(&lo, &hi, &h));
    const PetscBool ok = (PetscBool)(PetscAbsReal(lo - expect[k]) <= 1e-12 * PetscMax(1.0, expect[k]) && PetscAbsReal(hi - expect[k]) <= 1e-12 * PetscMax(1.0, expect[k]));
    fails += !ok;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%-28s failure index %.4f (closed form %.4f): %s\n", names[k], (double)hi, (double)expect[k], ok ? "PASS" : "FAIL"));
  }
  { /* the rock's own h (RiftSetPhaseSmoothing): the run's h is the largest phase's, the index is unchanged */
    const PetscReal hr[2] = {1.0, 2.0}, expect_h[2] = {1.3 * 0.1, 2.0 * 0.1};
    for (int k = 0; k < 2; k++) {
      PetscReal lo, hi, h;
      hrock = hr[k];
      for (int q = 0; q < 4; q++) sig0[q] = states[0][q];
      PetscCall(Index(&lo, &hi, &h));
      const PetscBool ok = (PetscBool)(PetscAbsReal(h - expect_h[k]) <= 1e-14 && PetscAbsReal(hi - expect[0]) <= 1e-12 && PetscAbsReal(lo - expect[0]) <= 1e-12);
      fails += !ok;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "rock h/dp %.1f (water 1.3): run's h %.3f (expected %.3f), index %.4f: %s\n", (double)hr[k], (double)h, (double)expect_h[k], (double)hi, ok ? "PASS" : "FAIL"));
    }
  }
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
