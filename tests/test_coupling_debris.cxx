static const char help[] = "Water on a bed of debris (discontinuous particles, docs/physics.md §5): a water layer rests on a bed of\n"
                           "broken particles (RiftSetBody(rift, RIFT_BODY_DEBRIS, 0)) in a box of fixed rock.  The water presses on\n"
                           "the debris only through the water-DP repulsion and the debris on the box only through contact, so at rest\n"
                           "the box must carry the weight of both (the pair forces are equal and opposite), the water must stay above\n"
                           "the bed and the bed must not lift.  Gravity rises smoothly over -ramp seconds.\n"
                           "Options: -width, -bed, -depth (m), -dp, -ramp, -average (s at the end), -tol (equilibrium).\n";
#include <rift.h>
#include <cmath>
#include <vector>

typedef struct {
  PetscReal W, bed, depth, dp, ramp, g;
} Box;
static Box box = {0.2, 0.05, 0.15, 0.01, 0.2, 9.81};

static PetscErrorCode Gravity(PetscReal t, PetscReal g[], void *ctx)
{
  (void)ctx;
  PetscFunctionBegin;
  g[0] = 0;
  g[1] = -box.g * (t < box.ramp ? 0.5 * (1 - std::cos(M_PI * t / box.ramp)) : 1.0);
  PetscFunctionReturn(0);
}

static PetscErrorCode SceneDebris(Rift rift)
{
  RiftRockMaterial m = {2500.0, 1e7, 0.25, 0, 0, 30.0, 1.0};
  const PetscReal  W = box.W, dp = box.dp, top = box.bed + box.depth;
  PetscReal        h;

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp, 1.3));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 10.0 * std::sqrt(box.g * box.depth)));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftContactSetParameters(rift, 1e8, 30.0));
  PetscCall(RiftSetGravityFunction(rift, Gravity, NULL, NULL));
  PetscCall(RiftSetDefaultFinalTime(rift, 3 * box.ramp));
  PetscCall(RiftGetSpacing(rift, NULL, &h));
  const PetscReal t = 3 * dp; /* box wall thickness: covers the support */
  {
    const PetscReal lo[2] = {-t - 4 * h, -t - 4 * h}, hi[2] = {W + t + 4 * h, top + 2 * t};
    PetscCall(RiftSetDomain(rift, lo, hi));
  }
  { /* the box: fixed rock */
    const PetscReal flo[2] = {-t, -t}, fhi[2] = {W + t, 0}, llo[2] = {-t, 0}, lhi[2] = {0, top + t}, rlo[2] = {W, 0}, rhi[2] = {W + t, top + t};
    PetscCall(RiftSetBody(rift, 0, 1));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, flo, fhi, NULL));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, llo, lhi, NULL));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, rlo, rhi, NULL));
  }
  { /* the debris bed and the water on it */
    const PetscReal blo[2] = {0, 0}, bhi[2] = {W, box.bed}, wlo[2] = {0, box.bed}, whi[2] = {W, top};
    PetscCall(RiftSetBody(rift, RIFT_BODY_DEBRIS, 0));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, blo, bhi, NULL));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_WATER, wlo, whi, NULL));
  }
  PetscFunctionReturn(0);
}

typedef struct {
  PetscReal              tavg;
  std::vector<PetscReal> fy;
} Mon;

static PetscErrorCode Monitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Mon      *mo = (Mon *)ctx;
  PetscReal f[3];

  PetscFunctionBegin;
  (void)step;
  PetscCall(RiftRockGetReaction(rift, 1, f));
  if (t >= mo->tavg) mo->fy.push_back(f[1]);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift             rift;
  PetscReal        tol = 0.02, avg = 0.2, tmax;
  PetscInt         n, bs, xo, N;
  const PetscReal *x, *m;
  const PetscInt  *ph;
  PetscMPIInt      size;
  Mon              mo;

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Water on debris test", "");
  PetscCall(PetscOptionsReal("-width", "Box width (m)", "", box.W, &box.W, NULL));
  PetscCall(PetscOptionsReal("-bed", "Debris bed height (m)", "", box.bed, &box.bed, NULL));
  PetscCall(PetscOptionsReal("-depth", "Water depth (m)", "", box.depth, &box.depth, NULL));
  PetscCall(PetscOptionsReal("-dp", "Particle spacing (m)", "", box.dp, &box.dp, NULL));
  PetscCall(PetscOptionsReal("-ramp", "Gravity ramp (s)", "", box.ramp, &box.ramp, NULL));
  PetscCall(PetscOptionsReal("-average", "Averaging time at the end (s)", "", avg, &avg, NULL));
  PetscCall(PetscOptionsReal("-tol", "Bound of the equilibrium error", "", tol, &tol, NULL));
  PetscOptionsEnd();
  PetscCheck(box.W > 0 && box.bed > 0 && box.depth > 0 && box.dp > 0 && box.ramp > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-width, -bed, -depth, -dp and -ramp must be positive");
  PetscCall(RiftSceneRegister("debris", SceneDebris));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "debris"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetGlobalSize(rift, &N));
  {
    TS ts;
    PetscCall(RiftGetTS(rift, &ts));
    PetscCall(TSGetMaxTime(ts, &tmax));
  }
  mo.tavg = tmax - avg;
  PetscCall(RiftMonitorSet(rift, Monitor, &mo, NULL));

  /* weights and counts at the start */
  PetscReal l0[4] = {0, 0, 0, 0}, g0[4], l1[8], g1[8];
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &m));
  std::vector<PetscInt> dmg(n);
  PetscCall(RiftRockGetDamage(rift, dmg.data()));
  for (PetscInt i = 0; i < n; i++) {
    if (ph[i] == RIFT_PHASE_WATER) l0[0] += m[i], l0[1] += 1;
    if (dmg[i] == 4) l0[2] += m[i], l0[3] += 1;
  }
  PetscCallMPI(MPI_Allreduce(l0, g0, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Water on debris: %" PetscInt_FMT " particles (%d water, %d debris), %d rank%s\n", N, (int)g0[1], (int)g0[3], size, size > 1 ? "s" : ""));
  PetscCall(RiftSolve(rift));

  /* at the end: water and debris counts, lowest water, highest debris, non-finite values */
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &m));
  dmg.resize(n);
  PetscCall(RiftRockGetDamage(rift, dmg.data()));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetState(rift, &x));
  PetscReal wmin = PETSC_MAX_REAL, dmax = -PETSC_MAX_REAL, nf = 0, cw = 0, cd = 0, mw = 0;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *y = x + (size_t)i * bs;
    for (PetscInt k = 0; k < bs; k++)
      if (!std::isfinite(y[k])) nf++;
    if (ph[i] == RIFT_PHASE_WATER) wmin = PetscMin(wmin, y[xo + 1]), cw++, mw += m[i];
    if (dmg[i] == 4) dmax = PetscMax(dmax, y[xo + 1]), cd++;
  }
  PetscCall(RiftRestoreState(rift, &x));
  l1[0] = nf, l1[1] = cw, l1[2] = cd, l1[3] = mw;
  PetscCallMPI(MPI_Allreduce(l1, g1, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &wmin, 1, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &dmax, 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
  PetscReal fy = 0;
  for (PetscReal f : mo.fy) fy += f;
  fy /= PetscMax((PetscReal)mo.fy.size(), 1.0);
  const PetscReal weight = box.g * (g0[0] + g0[2]), err = -fy / weight - 1, dpb = box.dp;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "box reaction (mean of the last %.2g s) %.1f N/m against the weight of water and debris %.1f N/m: %+.2f %% (bound %.0f %%): %s\n", (double)avg, (double)(-fy), (double)weight, (double)(100 * err), (double)(100 * tol), PetscAbsReal(err) <= tol ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: the water stays on the bed, lowest water particle %.2f dp above the bed top (bound -0.5): %s\n", (double)((wmin - box.bed) / dpb), wmin - box.bed > -0.5 * dpb ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: the bed does not lift, highest debris particle %.2f dp below the bed top (bound 0): %s\n", (double)((box.bed - dmax) / dpb), dmax < box.bed ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water mass conserved (%d particles, relative change %.1e) and every debris particle kept (%d): %s\n", (int)g1[1], (double)(g1[3] / g0[0] - 1), (int)g1[2], g1[1] == g0[1] && g1[2] == g0[3] && PetscAbsReal(g1[3] / g0[0] - 1) < 1e-12 ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: finite state (%d non-finite values): %s\n", (int)g1[0], g1[0] == 0 ? "PASS" : "FAIL"));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
