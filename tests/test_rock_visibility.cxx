static const char help[] = "No kernel bond across a crack one particle wide (rock visibility, docs/rock.md): two intact blocks of one\n"
                           "body on an n x n lattice, separated by a row of broken particles (debris, RiftSetBody(rift, RIFT_BODY_DEBRIS, 0)),\n"
                           "straight (-crack straight: the middle row) or at 45 degrees (-crack diagonal: the main diagonal, an 8-connected\n"
                           "chain).  No gravity, no contact, failure off, no stress: block A slides along the crack at -v0, block B is at\n"
                           "rest.  A bond across the crack is the only thing that can move B, so B's momentum after -steps steps is exactly\n"
                           "0 without such bonds.  -expect hidden asserts that (B's largest speed is 0.0 exactly), -expect bonded that B's\n"
                           "momentum is above -tol times A's (some bond crosses).  Run it with -rift_h_over_dp and -rift_rock_visibility.\n"
                           "-crack holes: one body with scattered broken particles (holes whose neighbours lose the bonds across them) in\n"
                           "a pure-strain velocity field: the pair forces must stay equal and opposite, so the momentum is conserved to\n"
                           "round-off (-expect conserved, within -tol of the sum of |m v|): both owners of a pair hide it or neither.\n"
                           "-crack vanish: the straight row's debris slides out along the crack at -vd (no contact: nothing stops it) while\n"
                           "A slides at -v0; once it has gone the faces are 2 dp apart, within the support at h/dp > 1: a hidden bond stays\n"
                           "broken (-expect hidden, B exactly at rest), and with -rift_rock_visibility_keep 0 it forms again (-expect bonded).\n";
#include <rift.h>
#include <cmath>
#include <cstring>
#include <vector>

typedef enum { CRACK_STRAIGHT, CRACK_DIAGONAL, CRACK_HOLES, CRACK_VANISH } CrackType;
static const char *const CrackTypes[] = {"straight", "diagonal", "holes", "vanish", "CrackType", "CRACK_", NULL};
static CrackType         crack        = CRACK_STRAIGHT;
static PetscInt          nlat         = 12;
static PetscReal         v0           = 1.0;
static PetscReal         vd           = 200.0; /* -crack vanish: the debris' speed along the crack */

/* the side of lattice site (i, j): +1 block A, -1 block B, 0 the crack (holes: 0 a broken site, 1 the body) */
static PetscInt Side(PetscInt i, PetscInt j)
{
  if (crack == CRACK_HOLES) return (3 * i + 5 * j) % 11 == 0 && i > 0 && j > 0 && i < nlat - 1 && j < nlat - 1 ? 0 : 1;
  const PetscInt s = crack != CRACK_DIAGONAL ? nlat / 2 - j : i - j;
  return s > 0 ? 1 : (s < 0 ? -1 : 0);
}

static PetscErrorCode SceneCrack(Rift rift)
{
  const PetscReal  dp = 1.0; /* lattice sites at half-integers: distances across the crack are exact */
  RiftRockMaterial m  = {2500.0, 1e9, 0.25, 1e6, 1e6, 30.0, 1.0};
  const PetscReal  u[2] = {crack != CRACK_DIAGONAL ? 1.0 : std::sqrt(0.5), crack != CRACK_DIAGONAL ? 0.0 : std::sqrt(0.5)}; /* along the crack */

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, 1.3));
  const PetscReal lo[2] = {-4 * dp, -4 * dp}, hi[2] = {(crack == CRACK_VANISH ? 6 * nlat : nlat + 4) * dp, (nlat + 4) * dp}; /* room for the debris to leave */
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK)); /* no gravity, no contact: only kernel bonds act */
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  for (PetscInt side : {1, -1, 0}) {
    std::vector<PetscReal> x, v;
    for (PetscInt j = 0; j < nlat; j++)
      for (PetscInt i = 0; i < nlat; i++) {
        if (Side(i, j) != side) continue;
        const PetscReal xi = (i + 0.5) * dp, yj = (j + 0.5) * dp, c = 0.5 * nlat * dp;
        x.push_back(xi), x.push_back(yj);
        if (crack == CRACK_HOLES) v.push_back(side ? v0 * (xi - c) / c : 0.0), v.push_back(side ? -v0 * (yj - c) / c : 0.0); /* pure strain */
        else if (crack == CRACK_VANISH && side == 0) v.push_back(vd), v.push_back(0.0);
        else v.push_back(side == 1 ? v0 * u[0] : 0.0), v.push_back(side == 1 ? v0 * u[1] : 0.0);
      }
    PetscCall(RiftSetBody(rift, side ? 0 : RIFT_BODY_DEBRIS, 0)); /* both blocks one body: bonded but for the crack */
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(x.size() / 2), x.data(), v.data(), NULL));
  }
  PetscFunctionReturn(0);
}

/* momentum and the sum of |m v| of all particles (collective) */
static PetscErrorCode Momentum(Rift rift, PetscReal P[3])
{
  PetscInt         n, bs, vo;
  const PetscReal *x, *m;
  PetscReal        l[3] = {0, 0, 0};

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, NULL, &vo, NULL));
  PetscCall(RiftGetMasses(rift, &m));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *v = x + (size_t)i * bs + vo;
    l[0] += m[i] * v[0], l[1] += m[i] * v[1], l[2] += m[i] * std::sqrt(v[0] * v[0] + v[1] * v[1]);
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l, P, 3, MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift             rift;
  TS               ts;
  PetscInt         steps = 100, n, bs, xo, vo, expect = 0;
  PetscReal        tol = 1e-6, h, dp;
  PetscBool        vis = PETSC_TRUE;
  const PetscReal *x, *m;
  const char      *expects[] = {"hidden", "bonded", "conserved", "Expect", "EXPECT_", NULL};
  PetscMPIInt      size;

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Rock visibility test", "");
  PetscCall(PetscOptionsEnum("-crack", "Crack row: straight (the middle row) or diagonal (45 degrees); or holes (scattered broken particles)", "", CrackTypes, (PetscEnum)crack, (PetscEnum *)&crack, NULL));
  PetscCall(PetscOptionsInt("-n", "Lattice sites per side", "", nlat, &nlat, NULL));
  PetscCall(PetscOptionsInt("-steps", "Steps", "", steps, &steps, NULL));
  PetscCall(PetscOptionsReal("-v0", "Speed of block A along the crack (m/s)", "", v0, &v0, NULL));
  PetscCall(PetscOptionsReal("-vd", "-crack vanish: speed of the debris along the crack (m/s)", "", vd, &vd, NULL));
  PetscCall(PetscOptionsEList("-expect", "hidden: B stays exactly at rest; bonded: B's momentum exceeds -tol times A's; conserved: the momentum (-crack holes)", "", expects, 3, expects[expect], &expect, NULL));
  PetscCall(PetscOptionsReal("-tol", "-expect bonded: smallest |P_B|/|P_A|; -expect conserved: largest momentum change over the sum of |m v|", "", tol, &tol, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-rift_rock_visibility", &vis, NULL));
  PetscOptionsEnd();
  PetscCheck(crack != CRACK_VANISH || vd > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-vd must be positive");
  PetscCheck(nlat >= 6 && steps >= 1 && v0 > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-n must be at least 6, -steps at least 1 and -v0 positive");
  PetscCheck((crack == CRACK_HOLES) == (expect == 2), PETSC_COMM_WORLD, PETSC_ERR_ARG_INCOMP, "-expect conserved goes with -crack holes, and only with it");
  PetscCall(RiftSceneRegister("crack", SceneCrack));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "crack"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(TSSetMaxTime(ts, 1e9));
  PetscCall(TSSetMaxSteps(ts, steps));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscReal P0[3]; /* momentum (2) and sum of |m v| at the start (holes) */
  PetscCall(Momentum(rift, P0));
  PetscCall(RiftSolve(rift));
  if (crack == CRACK_HOLES) {
    PetscReal P1[3];
    PetscCall(Momentum(rift, P1));
    const PetscReal dP = std::sqrt((P1[0] - P0[0]) * (P1[0] - P0[0]) + (P1[1] - P0[1]) * (P1[1] - P0[1]));
    const PetscBool ok = (PetscBool)(dP <= tol * P0[2] && P1[2] != P0[2]);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "One body with holes, h/dp %g, visibility %s, %d rank%s, %" PetscInt_FMT " steps: sum |m v| %.6e -> %.6e kg m/s, momentum change %.3e (%.1e of the sum, tolerance %.0e)\n", (double)(h / dp), vis ? "on" : "off", size, size > 1 ? "s" : "", steps, (double)P0[2], (double)P1[2], (double)dP, (double)(dP / P0[2]), (double)tol));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "pair forces equal and opposite (momentum conserved, the body deformed): %s\n", ok ? "PASS" : "FAIL"));
    PetscCall(RiftDestroy(&rift));
    PetscCall(PetscFinalize());
    return ok ? 0 : 1;
  }

  /* momentum and moving particles of each block at the end, by the block each particle started in (its global id
     gives the site: the blocks were added in the order A, B, crack) */
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, NULL));
  PetscCall(RiftGetMasses(rift, &m));
  const PetscInt64 *gid;
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscInt64 nA = 0;
  for (PetscInt j = 0; j < nlat; j++)
    for (PetscInt i = 0; i < nlat; i++) nA += Side(i, j) == 1;
  PetscInt64 nB = 0;
  for (PetscInt j = 0; j < nlat; j++)
    for (PetscInt i = 0; i < nlat; i++) nB += Side(i, j) == -1;
  PetscCall(RiftGetState(rift, &x));
  PetscReal l[6] = {0, 0, 0, 0, 0, 0}, g[6]; /* P_A (2), P_B (2), largest speed in B, moving particles in B */
  PetscReal xdmin = PETSC_MAX_REAL, gxdmin;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *y  = x + (size_t)i * bs;
    const PetscInt   bl = gid[i] < nA ? 0 : (gid[i] < nA + nB ? 1 : 2);
    if (bl == 2) {
      xdmin = PetscMin(xdmin, y[xo]); /* the debris (-crack vanish: must have left) */
      continue;
    }
    for (PetscInt d = 0; d < 2; d++) l[2 * bl + d] += m[i] * y[vo + d];
    const PetscReal sp = std::sqrt(y[vo] * y[vo] + y[vo + 1] * y[vo + 1]);
    if (bl == 1) l[4] = PetscMax(l[4], sp), l[5] += sp != 0;
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l, g, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(l + 4, g + 4, 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(l + 5, g + 5, 1, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&xdmin, &gxdmin, 1, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
  if (crack == CRACK_VANISH) {
    PetscCheck(gxdmin > nlat * dp + 2 * h, PETSC_COMM_WORLD, PETSC_ERR_NOT_CONVERGED, "The debris has not left the lattice's reach (its last particle at x = %g, the reach ends at %g): raise -steps or -vd", (double)gxdmin, (double)(nlat * dp + 2 * h));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "the debris has gone: its last particle at x = %g dp, beyond the lattice's reach (%g dp)\n", (double)(gxdmin / dp), (double)((nlat * dp + 2 * h) / dp)));
  }
  const PetscReal PA = std::sqrt(g[0] * g[0] + g[1] * g[1]), PB = std::sqrt(g[2] * g[2] + g[3] * g[3]);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Crack %s one particle wide, h/dp %g, visibility %s, %" PetscInt64_FMT " + %" PetscInt64_FMT " intact particles, %" PetscInt_FMT " steps, %d rank%s\n", CrackTypes[crack], (double)(h / dp), vis ? "on" : "off", nA, nB, steps, size, size > 1 ? "s" : ""));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "block A momentum %.6e kg m/s; block B momentum %.6e kg m/s (%.3e of A), largest speed %.3e m/s, %d of its particles moving\n", (double)PA, (double)PB, (double)(PB / PA), (double)g[4], (int)g[5]));
  PetscBool ok;
  if (expect == 0) ok = (PetscBool)(g[4] == 0 && PB == 0 && g[5] == 0 && PA > 0);
  else ok = (PetscBool)(PB > tol * PA);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", expect == 0 ? "no bond across the crack (B exactly at rest)" : "bonds across the crack (B moves)", ok ? "PASS" : "FAIL"));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return ok ? 0 : 1;
}
