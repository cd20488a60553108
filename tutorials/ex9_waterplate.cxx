static const char help[] = "Elastic plate clamped at both ends under a still water column (fluid-solid coupling,\n"
                           "docs/physics.md §5): the midspan deflection against clamped-beam theory w = q L^4 / (384 D), with\n"
                           "q = rho_w g H + rho_s g t (the water and the plate's own weight) and D = E t^3 / (12 (1 - nu^2)).\n"
                           "Also the water pressure on the plate against rho_w g H.\n"
                           "Options: -rift_waterplate_nt (t/dp), -rift_waterplate_*,\n"
                           "-wp_average (time at the end over which the deflection is averaged, 0.15 s).\n"
                           "Asserted: the clamps carry the weight of the plate and the water (global equilibrium: the pair\n"
                           "forces of the coupling are equal and opposite), and the pressure on the plate.\n";
#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <algorithm>
#include <vector>

typedef struct {
  PetscReal              L, y0, dp;
  std::vector<PetscInt64> mid; /* global ids of the midspan plate particles (picked at the start) */
  std::vector<PetscReal> t, w, p, yp, fy; /* time, deflection, bottom water pressure and its height, clamp reaction */
} WP;

/* mean vertical position of the midspan plate particles (the two columns nearest x = L/2, chosen
   at the start and followed by global id), and the mean water pressure of the lowest water layer
   over the middle third of the span */
static PetscErrorCode MidY(Rift rift, WP *c, PetscReal dp, PetscReal *y, PetscReal *pw, PetscReal *ypw)
{
  const PetscReal *x, *P;
  const PetscInt  *ph;
  PetscInt         n, bs, xo;
  PetscReal        l[5] = {0, 0, 0, 0, 0}, g[5];

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscBool wet;
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &wet));
  P = NULL;
  if (wet) PetscCall(RiftGetPressures(rift, &P));
  std::vector<PetscInt> grp(n);
  PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
  const PetscInt64 *gid;
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  const bool pick = c->mid.empty();
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal xx = x[i * bs + xo], yy = x[i * bs + xo + 1];
    if (pick && ph[i] == RIFT_PHASE_ROCK && grp[i] == 0 && PetscAbsReal(xx - 0.5 * c->L) < 0.6 * dp) c->mid.push_back(gid[i]);
    if (std::binary_search(c->mid.begin(), c->mid.end(), gid[i])) l[0] += yy, l[1] += 1;
    if (P && ph[i] == RIFT_PHASE_WATER && PetscAbsReal(xx - 0.5 * c->L) < c->L / 6 && yy < dp) l[2] += P[i], l[3] += yy, l[4] += 1;
  }
  PetscCall(RiftRestoreState(rift, &x));
  if (pick) { /* every rank knows every picked id */
    PetscMPIInt nloc = (PetscMPIInt)c->mid.size(), size;
    PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
    std::vector<PetscMPIInt> cnt(size), dsp(size);
    PetscCallMPI(MPI_Allgather(&nloc, 1, MPI_INT, cnt.data(), 1, MPI_INT, PETSC_COMM_WORLD));
    PetscMPIInt tot = 0;
    for (PetscMPIInt r = 0; r < size; r++) dsp[r] = tot, tot += cnt[r];
    std::vector<PetscInt64> all(tot);
    PetscCallMPI(MPI_Allgatherv(c->mid.data(), nloc, MPIU_INT64, all.data(), cnt.data(), dsp.data(), MPIU_INT64, PETSC_COMM_WORLD));
    std::sort(all.begin(), all.end());
    c->mid.swap(all);
    l[0] = l[1] = 0;
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < n; i++)
      if (std::binary_search(c->mid.begin(), c->mid.end(), gid[i])) l[0] += x[i * bs + xo + 1], l[1] += 1;
    PetscCall(RiftRestoreState(rift, &x));
  }
  PetscCallMPI(MPI_Allreduce(l, g, 5, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  *y   = g[0] / g[1];
  *pw  = g[4] > 0 ? g[2] / g[4] : 0;
  *ypw = g[4] > 0 ? g[3] / g[4] : 0;
  PetscFunctionReturn(0);
}

static PetscErrorCode WPMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  WP       *c = (WP *)ctx;
  PetscReal y, pw, ypw;

  PetscFunctionBegin;
  PetscCall(MidY(rift, c, c->dp, &y, &pw, &ypw));
  if (step == 0) c->y0 = y;
  PetscReal f[2];
  PetscCall(RiftRockGetReaction(rift, 1, f)); /* what the plate and the water push on the clamps */
  c->t.push_back(t), c->w.push_back(c->y0 - y), c->p.push_back(pw), c->yp.push_back(ypw), c->fy.push_back(f[1]);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift             rift;
  WP               c;
  PetscReal        avg = 0.15, L = 1.0, t = 0.1, H = 1.0, tend, dp, h, rhow, g = 9.81;
  PetscInt         nt = 5, steps, N;
  PetscLogDouble   w0, w1;
  PetscBool        mirrored = PETSC_FALSE;
  PetscMPIInt      size;
  RiftRockMaterial m;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-wp_average", &avg, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_waterplate_span", &L, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_waterplate_thickness", &t, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_waterplate_depth", &H, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_waterplate_nt", &nt, NULL));
  c.L = L;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEWATERPLATE));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftWaterGetReference(rift, &rhow, NULL));
  if (H == 0) rhow = 0;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  c.dp = dp;
  { /* with -rift_rock_clamp_mirror the span ends on the held columns, dp/2 inside each clamp (docs/bending.md) */
    PetscBool mirror;
    PetscCall(RiftRockGetClampMirror(rift, &mirror));
    if (mirror) L += dp, mirrored = PETSC_TRUE;
  }
  PetscCall(RiftMonitorSet(rift, WPMonitor, &c, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &tend));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  {
    const PetscReal q = rhow * g * H + m.rho0 * g * t, D = m.E * t * t * t / (12 * (1 - m.nu * m.nu)), wth = q * L * L * L * L / (384 * D);
    PetscReal       s = 0, n = 0, wmin = PETSC_MAX_REAL, wmax = -PETSC_MAX_REAL, sp = 0, sy = 0, sf = 0;
    for (size_t k = 0; k < c.t.size(); k++)
      if (c.t[k] >= tend - avg) s += c.w[k], sp += c.p[k], sy += c.yp[k], sf += c.fy[k], n += 1, wmin = PetscMin(wmin, c.w[k]), wmax = PetscMax(wmax, c.w[k]);
    /* global equilibrium: the clamps carry the weight of the plate and of the water above it */
    PetscReal W = 0;
    {
      const PetscInt *ph;
      const PetscReal *mass;
      PetscInt         nloc;
      PetscCall(RiftGetLocalSize(rift, &nloc));
      PetscCall(RiftGetPhases(rift, &ph));
      PetscCall(RiftGetMasses(rift, &mass));
      std::vector<PetscInt> grp(nloc);
      PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
      PetscReal lw = 0;
      for (PetscInt i = 0; i < nloc; i++)
        if (ph[i] == RIFT_PHASE_WATER || (ph[i] == RIFT_PHASE_ROCK && grp[i] == 0)) lw += mass[i] * g;
      PetscCallMPI(MPI_Allreduce(&lw, &W, 1, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
    }
    const PetscReal fm = n > 0 ? -sf / n : 0, ferr = (fm - W) / W;
    const PetscReal wm = n > 0 ? s / n : 0, err = (wm - wth) / wth, pm = n > 0 ? sp / n : 0, ym = n > 0 ? sy / n : 0;
    const PetscReal pth = rhow * g * (H - ym), perr = (pm - pth) / (rhow * g * H); /* the layer moved down with the plate */
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Plate under water: span %g m, t/dp = %" PetscInt_FMT ", water depth %g m, %" PetscInt_FMT " particles, t = %.3g s, %d rank%s\n", (double)(mirrored ? L - dp : L), nt, (double)H, N, (double)tend, size, size > 1 ? "s" : ""));
    if (mirrored) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mirror clamp: the beam theories' span is between the held columns, %g m\n", (double)L));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "midspan deflection (mean over the last %.3g s) %.4e m, oscillating within [%.4e, %.4e]\n", (double)avg, (double)wm, (double)wmin, (double)wmax));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "equilibrium: the clamps carry %.5g N/m vs the weight of the plate and the water %.5g N/m: error %+.2f %% (tolerance 1 %%): %s\n", (double)fm, (double)W, (double)(100 * ferr), PetscAbsReal(ferr) <= 0.01 ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "clamped-beam theory q L^4/(384 D) = %.4e m (q = %.4g N/m: water %.4g + plate %.4g): error %+.1f %% (information)\n", (double)wth, (double)q, (double)(rhow * g * H), (double)(m.rho0 * g * t), (double)(100 * err)));
    { /* Timoshenko: the shear deformation q L^2/(8 kappa G t), kappa = 5/6, exact for this beam model (docs/bending.md) */
      const PetscReal G = m.E / (2 * (1 + m.nu)), wT = wth + q * L * L / (8 * (5.0 / 6.0) * G * t);
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Timoshenko beam theory (shear included) %.4e m: error %+.1f %% (information: the SPH solid is soft in bending at a few particles through the thickness, docs/bending.md)\n", (double)wT, (double)(100 * (wm - wT) / wT)));
    }
    if (H > 0) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "water pressure on the plate (lowest layer, middle third) %.4g Pa vs rho g (H - y) = %.4g Pa: error %+.2f %% of rho g H (tolerance 3 %%): %s\n", (double)pm, (double)pth, (double)(100 * perr), PetscAbsReal(perr) <= 0.03 ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)PetscAbsReal(err), N, steps, (double)(w1 - w0)));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
