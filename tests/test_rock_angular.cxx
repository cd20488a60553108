static const char help[] = "Angular momentum of a free, stressed rock block (docs/rock.md, Angular momentum): an n x m lattice with no\n"
                           "support and no gravity starts from a uniform stress and relaxes.  A continuum has no internal torque, so\n"
                           "its angular momentum about the mass centre stays zero; the test reports it against the sum of |m (x - xc) x v|\n"
                           "and asserts -tol on their ratio (-expect conserved) or that it exceeds -tol (-expect torque).\n"
                           "Options: -n, -m, -l (lattice sites; -l along z with -dim 3), -dim 2|3, -steps, -stress xx,yy,xy (initial\n"
                           "stress, Pa; in 3D zz = (xx + yy)/4, xz = yz = 0), -holes (knock out every 7th site inside: a cut-off\n"
                           "support inside the block), -expect conserved|torque, -tol.\n";
#include <rift.h>
#include <cmath>
#include <string>
#include <vector>

static PetscInt  nx = 16, ny = 8, nz = 4, dim = 2;
static PetscBool holes = PETSC_FALSE;
static PetscReal s0[3] = {-2e6, 1e6, 1.5e6};

static PetscErrorCode Stress(const PetscReal x[], PetscReal s[], void *ctx)
{
  (void)x, (void)ctx;
  if (dim == 2) s[0] = s0[0], s[1] = s0[1], s[2] = s0[2], s[3] = 0.25 * (s0[0] + s0[1]);
  else s[0] = s0[0], s[1] = s0[1], s[2] = 0.25 * (s0[0] + s0[1]), s[3] = s0[2], s[4] = 0, s[5] = 0; /* xx, yy, zz, xy, xz, yz */
  return 0;
}

static PetscErrorCode SceneBlock(Rift rift)
{
  const PetscReal  dp = 0.01;
  RiftRockMaterial m  = {2500.0, 1e9, 0.25, 1e7, 1e7, 30.0, 1.0};

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, dim));
  PetscCall(RiftSetSpacing(rift, dp, 1.3));
  const PetscReal lo[3] = {-(nx + 4) * dp, -(ny + 4) * dp, -(nz + 4) * dp}, hi[3] = {(2 * nx + 4) * dp, (2 * ny + 4) * dp, (2 * nz + 4) * dp};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftRockSetInitialStress(rift, Stress, NULL));
  std::vector<PetscReal> x;
  for (PetscInt k = 0; k < (dim == 3 ? nz : 1); k++)
    for (PetscInt j = 0; j < ny; j++)
      for (PetscInt i = 0; i < nx; i++) {
        if (holes && i > 1 && j > 1 && i < nx - 2 && j < ny - 2 && (3 * i + 5 * j + 2 * k) % 7 == 0) continue;
        x.push_back((i + 0.5) * dp), x.push_back((j + 0.5) * dp);
        if (dim == 3) x.push_back((k + 0.5) * dp);
      }
  PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / dim), x.data(), NULL, NULL));
  PetscFunctionReturn(0);
}

/* angular momentum about the mass centre, |L|, and the sum of |m (x - xc) x v| (collective; in 2D L is its z component) */
static PetscErrorCode Angular(Rift rift, PetscReal *L, PetscReal *S)
{
  PetscInt         n, bs, xo, vo;
  const PetscReal *x, *m;
  PetscReal        l[4] = {0, 0, 0, 0}, g[4], xc[3] = {0, 0, 0};

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, NULL));
  PetscCall(RiftGetMasses(rift, &m));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    l[0] += m[i];
    for (PetscInt d = 0; d < dim; d++) l[1 + d] += m[i] * x[i * bs + xo + d];
  }
  PetscCallMPI(MPI_Allreduce(l, g, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  for (PetscInt d = 0; d < dim; d++) xc[d] = g[1 + d] / g[0];
  l[0] = l[1] = l[2] = l[3] = 0; /* L (3 components), sum |m r x v| */
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *p = x + (size_t)i * bs, r[3] = {p[xo] - xc[0], p[xo + 1] - xc[1], dim == 3 ? p[xo + 2] - xc[2] : 0.0};
    const PetscReal  v[3] = {p[vo], p[vo + 1], dim == 3 ? p[vo + 2] : 0.0};
    const PetscReal  c[3] = {m[i] * (r[1] * v[2] - r[2] * v[1]), m[i] * (r[2] * v[0] - r[0] * v[2]), m[i] * (r[0] * v[1] - r[1] * v[0])};
    for (PetscInt d = 0; d < 3; d++) l[d] += c[d];
    l[3] += std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l, g, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  *L = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]), *S = g[3];
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift        rift;
  TS          ts;
  PetscInt    steps = 400, expect = 0, ns = 3;
  PetscReal   tol = 1e-10, L, S, Lmax = 0, Smax = 0;
  const char *expects[] = {"conserved", "torque"};

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Rock angular momentum test", "");
  PetscCall(PetscOptionsInt("-n", "Lattice sites along x", "", nx, &nx, NULL));
  PetscCall(PetscOptionsInt("-m", "Lattice sites along y", "", ny, &ny, NULL));
  PetscCall(PetscOptionsInt("-l", "Lattice sites along z (-dim 3)", "", nz, &nz, NULL));
  PetscCall(PetscOptionsInt("-dim", "Dimension, 2 or 3", "", dim, &dim, NULL));
  PetscCall(PetscOptionsInt("-steps", "Steps", "", steps, &steps, NULL));
  PetscBool set;
  PetscCall(PetscOptionsRealArray("-stress", "Initial stress xx,yy,xy (Pa, tension positive)", "", s0, &ns, &set));
  if (!set) ns = 3;
  PetscCall(PetscOptionsBool("-holes", "Knock out every 7th inner site", "", holes, &holes, NULL));
  PetscCall(PetscOptionsEList("-expect", "conserved: |L| / sum |m r x v| below -tol; torque: above it", "", expects, 2, expects[expect], &expect, NULL));
  PetscCall(PetscOptionsReal("-tol", "Bound on |L| / sum |m r x v|", "", tol, &tol, NULL));
  PetscOptionsEnd();
  PetscCheck(nx >= 4 && ny >= 4 && nz >= 4 && steps >= 1 && ns == 3, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-n, -m and -l must be at least 4, -steps at least 1, -stress three values");
  PetscCheck(dim == 2 || dim == 3, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-dim %" PetscInt_FMT " must be 2 or 3", dim);
  PetscCall(RiftSceneRegister("stressedblock", SceneBlock));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "stressedblock"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(TSSetMaxTime(ts, 1e9));
  for (PetscInt k = 0; k < 10; k++) { /* ten windows: the largest ratio over the run */
    PetscCall(TSSetMaxSteps(ts, (k + 1) * steps / 10));
    PetscCall(RiftSolve(rift));
    PetscCall(Angular(rift, &L, &S));
    if (PetscAbsReal(L) > Lmax) Lmax = PetscAbsReal(L), Smax = S;
  }
  const PetscReal r = Smax > 0 ? Lmax / Smax : 0;
  const PetscBool ok = expect == 0 ? (PetscBool)(r <= tol) : (PetscBool)(r > tol);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "free stressed block %" PetscInt_FMT " x %" PetscInt_FMT "%s%s%s, %" PetscInt_FMT " steps: largest |L| %.3e kg m^2/s, sum |m r x v| %.3e there: ratio %.3e (%s %g): %s\n", nx, ny, dim == 3 ? " x " : "", dim == 3 ? std::to_string(nz).c_str() : "", holes ? " with holes" : "", steps, (double)Lmax, (double)Smax, (double)r,
                        expect == 0 ? "at most" : "above", (double)tol, ok ? "PASS" : "FAIL"));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return ok ? 0 : 1;
}
