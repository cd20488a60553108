static const char help[] = "Objective stress rate: a prestressed rock block rotating rigidly.  The Jaumann rate must turn\n"
                           "the stress with the material, sigma(t) = R(theta) sigma0 R(theta)^T, theta = omega t, while the\n"
                           "strain rate is zero; checked in the core of the block before the release waves from the free\n"
                           "faces reach it (t = 0.15 L/c: the kernel spreads their front ahead of it).  The spin also stretches the block (particles fly off the circle at\n"
                           "O(theta^2)); a second run without prestress measures that part, and the difference of the two is\n"
                           "compared.  A sign or transpose error in the spin term turns the stress the other way.  Options: -theta (rotation angle, default 0.05), -s (prestress magnitude, Pa).\n";
#include <rift.h>
#include <cmath>
#include <vector>

static PetscReal s0 = 1e7, omega = 0;

static PetscErrorCode Sigma0(const PetscReal x[], PetscReal sig[], void *ctx)
{
  PetscFunctionBegin;
  (void)x, (void)ctx;
  sig[0] = -s0, sig[1] = 0, sig[2] = 0, sig[3] = 0; /* uniaxial compression along x (no artificial stress acts) */
  PetscFunctionReturn(0);
}

static PetscErrorCode SceneSpin(Rift rift)
{
  const PetscReal  L = 1.0, n = 20, dp = L / n;
  RiftRockMaterial m = {1000.0, 1e9, 0.25, 0, 0, 30.0, 1.0};
  std::vector<PetscReal> x, v;

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, 1.3));
  const PetscReal lo[2] = {-L, -L}, hi[2] = {L, L};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftRockSetInitialStress(rift, Sigma0, NULL));
  for (PetscInt j = 0; j < n; j++)
    for (PetscInt i = 0; i < n; i++) {
      const PetscReal xx = -0.5 * L + (i + 0.5) * dp, yy = -0.5 * L + (j + 0.5) * dp;
      x.push_back(xx), x.push_back(yy), v.push_back(-omega * yy), v.push_back(omega * xx);
    }
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / 2), x.data(), v.data(), NULL));
  PetscFunctionReturn(0);
}

/* mean stress (xx, yy, xy) of the particles within 0.1 of the centre after the run; t: final time */
static PetscErrorCode Run(PetscReal tend, PetscReal m[3], PetscReal *t, PetscReal *ncore)
{
  Rift rift;

  PetscFunctionBegin;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "spin"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  {
    TS ts;
    PetscCall(RiftGetTS(rift, &ts));
    PetscCall(TSSetMaxTime(ts, tend));
  }
  PetscCall(RiftSolve(rift));
  PetscCall(RiftGetTime(rift, t));
  PetscInt         n, bs, xo;
  const PetscReal *x;
  PetscCall(RiftGetLocalSize(rift, &n));
  std::vector<PetscReal> sg((size_t)n * 4);
  PetscReal              l[4] = {0, 0, 0, 0}, g[4];
  PetscCall(RiftRockGetStress(rift, sg.data()));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) /* the centre stays at 0 */
    if (std::hypot(x[i * bs + xo], x[i * bs + xo + 1]) < 0.1) l[0] += sg[4 * i], l[1] += sg[4 * i + 1], l[2] += sg[4 * i + 2], l[3] += 1;
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l, g, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  for (PetscInt k = 0; k < 3; k++) m[k] = g[k] / g[3];
  *ncore = g[3];
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscReal theta = 0.05, tol = 0.05, t, ncore, m0[3], m1[3];
  PetscInt  fails = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-theta", &theta, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-s", &s0, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tol", &tol, NULL));
  PetscReal tfrac = 0.15;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tfrac", &tfrac, NULL));
  const PetscReal E = 1e9, nu = 0.25, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu)), c = std::sqrt((K + 4 * G / 3) / 1000.0), tend = tfrac / c;
  omega = theta / tend;
  PetscCall(RiftSceneRegister("spin", SceneSpin));
  const PetscReal sp = s0;
  s0                 = 0; /* the stretch of the spin alone */
  PetscCall(Run(tend, m0, &t, &ncore));
  s0 = sp;
  PetscCall(Run(tend, m1, &t, &ncore));
  {
    const PetscReal th = omega * t, cs = std::cos(th), sn = std::sin(th);
    const PetscReal ex[3] = {-s0 * cs * cs, -s0 * sn * sn, -s0 * sn * cs}; /* R sigma0 R^T */
    const PetscReal me[3] = {m1[0] - m0[0], m1[1] - m0[1], m1[2] - m0[2]};
    const PetscReal exy = (me[2] - ex[2]) / PetscAbsReal(ex[2]), emax = PetscMax(PetscAbsReal(me[0] - ex[0]), PetscAbsReal(me[1] - ex[1])) / s0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Rigid rotation of a prestressed block by %.4f rad (omega %.4g rad/s, t = %.3g s = %.2g L/c), %g particles in the core\n", (double)th, (double)omega, (double)t, (double)tfrac, (double)ncore));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "stress of the spin alone (stretch): xx %.3e, yy %.3e, xy %.3e Pa\n", (double)m0[0], (double)m0[1], (double)m0[2]));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "prestress part: sigma_xy %.5e vs R sigma0 R^T %.5e: relative error %+.2f %% (tolerance %.0f %%): %s\n", (double)me[2], (double)ex[2], (double)(100 * exy), (double)(100 * tol), PetscAbsReal(exy) <= tol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "prestress part: sigma_xx %.5e, sigma_yy %.5e vs %.5e, %.5e: largest error %.2e s0 (tolerance 0.01): %s\n", (double)me[0], (double)me[1], (double)ex[0], (double)ex[1], (double)emax, emax <= 0.01 ? "PASS" : "FAIL"));
    fails += PetscAbsReal(exy) > tol || emax > 0.01;
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "test_rock_jaumann: %s\n", fails ? "FAIL" : "PASS"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
