static const char help[] = "Hydrostatic tank (Adami, Hu & Adams 2012): water at rest in a tank.\n"
                           "Checks the pressure profile against rho g (H - y), that the kinetic energy stays small and\n"
                           "decays, and that the free surface does not drift.  Options: -rift_tank_nh (H/dp), -ts_max_time,\n"
                           "-tank_tol (profile tolerance, fraction of rho g H), -tank_vtol (speed tolerance, fraction of sqrt(g H)),\n"
                           "-tank_drift (tolerance on the change of the mean water height, in dp), -tank_decay (final/peak kinetic energy).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <vector>

typedef struct {
  PetscReal ekmax, ek0, ek_end;
  PetscReal ymean0;
  PetscInt  n;
} TankStats;

/* mean height of the water particles (collective) */
static PetscErrorCode MeanWaterHeight(Rift rift, PetscReal *ym)
{
  const PetscReal *x;
  const PetscInt  *ph;
  PetscInt         n, bs, xo;
  PetscReal        s[2] = {0, 0}, g[2];

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_WATER) s[0] += x[i * bs + xo + 1], s[1] += 1;
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(s, g, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  *ym = g[0] / g[1];
  PetscFunctionReturn(0);
}

static PetscErrorCode TankMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  TankStats *s = (TankStats *)ctx;
  PetscReal  ek;

  PetscFunctionBegin;
  PetscCall(RiftComputeEnergy(rift, &ek, NULL));
  if (step == 0) s->ek0 = ek;
  s->ekmax  = PetscMax(s->ekmax, ek);
  s->ek_end = ek;
  s->n++;
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift      rift;
  TankStats stats = {0, 0, 0, 0, 0};
  PetscReal tol = 0.02, vtol = 0.05, dtol = 0.25, decay = 0.1, H = 0.9, g = 9.81, rho0, dp, h, t;
  PetscInt  nh = 40, steps, N;
  PetscLogDouble w0, w1;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tank_tol", &tol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tank_vtol", &vtol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tank_drift", &dtol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tank_decay", &decay, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_tank_depth", &H, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_tank_g", &g, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_tank_nh", &nh, NULL));

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENETANK));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(MeanWaterHeight(rift, &stats.ymean0));
  PetscCall(RiftMonitorSet(rift, TankMonitor, &stats, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  PetscCall(RiftWaterGetReference(rift, &rho0, NULL));
  PetscCall(RiftGetSpacing(rift, &dp, &h));

  /* pressure profile: particle pressures averaged in horizontal bands of height 2 dp,
     compared with rho0 g (H - y) at the band's mean height; error in units of rho0 g H */
  {
    const PetscInt   nb = (PetscInt)std::floor(H / (2 * dp));
    std::vector<PetscReal> loc(3 * nb, 0.0), glob(3 * nb);
    const PetscReal *x, *P;
    const PetscInt  *ph;
    PetscInt         n, bs, xo, vo;
    PetscReal        vmax = 0, gv, err = 0, ymean;
    PetscCall(RiftGetLocalSize(rift, &n));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, NULL));
    PetscCall(RiftGetPhases(rift, &ph));
    PetscCall(RiftGetPressures(rift, &P));
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < n; i++) {
      if (ph[i] != RIFT_PHASE_WATER) continue;
      const PetscReal y = x[i * bs + xo + 1];
      PetscInt        b = (PetscInt)std::floor(y / (2 * dp));
      if (b >= 0 && b < nb) loc[3 * b] += P[i], loc[3 * b + 1] += y, loc[3 * b + 2] += 1;
      vmax = PetscMax(vmax, std::sqrt(x[i * bs + vo] * x[i * bs + vo] + x[i * bs + vo + 1] * x[i * bs + vo + 1]));
    }
    PetscCall(RiftRestoreState(rift, &x));
    PetscCallMPI(MPI_Allreduce(loc.data(), glob.data(), 3 * nb, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(&vmax, &gv, 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
    for (PetscInt b = 0; b < nb; b++) {
      if (glob[3 * b + 2] == 0) continue;
      const PetscReal pm = glob[3 * b] / glob[3 * b + 2], ym = glob[3 * b + 1] / glob[3 * b + 2];
      err = PetscMax(err, PetscAbsReal(pm - rho0 * g * (H - ym)) / (rho0 * g * H));
    }
    PetscCall(MeanWaterHeight(rift, &ymean));
    const PetscReal drift = PetscAbsReal(ymean - stats.ymean0) / dp, vrel = gv / std::sqrt(g * H);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Hydrostatic tank: H/dp = %" PetscInt_FMT ", %" PetscInt_FMT " particles, t = %.3g\n", nh, N, (double)t));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "pressure profile error %.3f %% of rho g H (tolerance %.3g %%): %s\n", (double)(100 * err), (double)(100 * tol), err <= tol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "largest speed %.2e sqrt(g H) (tolerance %.2g): %s\n", (double)vrel, (double)vtol, vrel <= vtol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "kinetic energy decays: peak %.3e J/m, final %.3e J/m (final/peak tolerance %.2g): %s\n", (double)stats.ekmax, (double)stats.ek_end, (double)decay, stats.ek_end <= decay * stats.ekmax ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mean water height drift %.3f dp (tolerance %.2g dp): %s\n", (double)drift, (double)dtol, drift <= dtol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)err, N, steps, (double)(w1 - w0)));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
