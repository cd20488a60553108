static const char help[] = "Periodic channel: a water layer flowing at u0 over a free-slip floor, periodic along the\n"
                           "channel.  It must translate unchanged (Galilean invariance: mean velocity u0 + gx t, uniform)\n"
                           "and stay hydrostatic, also next to the periodic faces; run it on any number of ranks.\n"
                           "Options: -rift_channel_nh (H/dp), -rift_channel_u0, -rift_channel_gx, -ts_max_time, -channel_tol\n"
                           "(mean velocity, relative), -channel_spread (velocity spread / u), -channel_ptol (profile, of rho g H).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <vector>

int main(int argc, char **argv)
{
  Rift           rift;
  PetscReal      tol = 1e-3, spread = 0.05, ptol = 0.03, H = 0.5, g = 9.81, gx = 0.0, u0 = 0.5, rho0, dp, h, t, lo[2], hi[2];
  PetscInt       nh = 20, steps, N;
  PetscLogDouble w0, w1;
  PetscMPIInt    size;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-channel_tol", &tol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-channel_spread", &spread, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-channel_ptol", &ptol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_channel_depth", &H, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_channel_g", &g, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_channel_gx", &gx, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_channel_u0", &u0, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_channel_nh", &nh, NULL));

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENECHANNEL));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  PetscCall(RiftWaterGetReference(rift, &rho0, NULL));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetDomain(rift, lo, hi));
  {
    /* bands of height 2 dp, separately for the strips within 2h of the periodic faces and the rest */
    const PetscReal  L = hi[0] - lo[0];
    const PetscInt   nb = (PetscInt)std::floor(H / (2 * dp));
    std::vector<PetscReal> loc(6 * nb + 4, 0.0), glob(6 * nb + 4);
    const PetscReal *x, *P;
    const PetscInt  *ph;
    PetscInt         n, bs, xo, vo;
    PetscCall(RiftGetLocalSize(rift, &n));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, NULL));
    PetscCall(RiftGetPhases(rift, &ph));
    PetscCall(RiftGetPressures(rift, &P));
    PetscCall(RiftGetState(rift, &x));
    PetscReal vmin = PETSC_MAX_REAL, vmax = -PETSC_MAX_REAL, vy = 0;
    for (PetscInt i = 0; i < n; i++) {
      if (ph[i] != RIFT_PHASE_WATER) continue;
      PetscReal       xx = std::fmod(x[i * bs + xo] - lo[0], L);
      const PetscReal y = x[i * bs + xo + 1], u = x[i * bs + vo];
      if (xx < 0) xx += L;
      const PetscInt side = (xx < 2 * h || xx > L - 2 * h) ? 1 : 0, b = (PetscInt)std::floor(y / (2 * dp));
      if (b >= 0 && b < nb) loc[6 * b + 3 * side] += P[i], loc[6 * b + 3 * side + 1] += y, loc[6 * b + 3 * side + 2] += 1;
      loc[6 * nb] += u;
      loc[6 * nb + 1] += 1;
      vmin = PetscMin(vmin, u);
      vmax = PetscMax(vmax, u);
      vy   = PetscMax(vy, PetscAbsReal(x[i * bs + vo + 1]));
    }
    PetscCall(RiftRestoreState(rift, &x));
    PetscCallMPI(MPI_Allreduce(loc.data(), glob.data(), 6 * nb + 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
    PetscReal mm[3] = {-vmin, vmax, vy}, gm[3];
    PetscCallMPI(MPI_Allreduce(mm, gm, 3, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
    PetscReal err[2] = {0, 0};
    for (PetscInt b = 0; b < nb; b++)
      for (PetscInt s = 0; s < 2; s++) {
        const PetscReal *q = &glob[6 * b + 3 * s];
        if (q[2] == 0) continue;
        err[s] = PetscMax(err[s], PetscAbsReal(q[0] / q[2] - rho0 * g * (H - q[1] / q[2])) / (rho0 * g * H));
      }
    /* velocities relative to u (or to 0.01 sqrt(g H) for still water); the spread comes from the
       water sliding over the lattice of floor particles */
    const PetscReal umean = glob[6 * nb] / glob[6 * nb + 1], uex = u0 + gx * t, uref = PetscMax(PetscAbsReal(uex), 0.01 * std::sqrt(g * H)), uerr = PetscAbsReal(umean - uex) / uref, usp = (gm[1] + gm[0]) / uref;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Periodic channel: H/dp = %" PetscInt_FMT ", %" PetscInt_FMT " particles, t = %.3g, %d rank%s\n", nh, N, (double)t, size, size > 1 ? "s" : ""));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mean velocity %.6f m/s vs u0 + gx t = %.6f: relative error %.1e (tolerance %.1e): %s\n", (double)umean, (double)uex, (double)uerr, (double)tol, uerr <= tol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "velocity spread (max - min) / u %.2e (tolerance %.2g): %s\n", (double)usp, (double)spread, usp <= spread ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "pressure profile error %.3f %% of rho g H away from the periodic faces, %.3f %% within 2h of them (tolerance %.3g %%): %s\n", (double)(100 * err[0]), (double)(100 * err[1]), (double)(100 * ptol), PetscMax(err[0], err[1]) <= ptol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "largest vertical speed %.2e sqrt(g H) (tolerance 0.05): %s\n", (double)(gm[2] / std::sqrt(g * H)), gm[2] <= 0.05 * std::sqrt(g * H) ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT uerr=%.6e perr=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)uerr, (double)PetscMax(err[0], err[1]), N, steps, (double)(w1 - w0)));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
