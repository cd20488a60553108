static const char help[] = "Oscillating cantilever plate (Gray, Monaghan & Swift 2001): the period of the first bending\n"
                           "mode against linear beam theory, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), kL = 1.875\n"
                           "(T = 0.2541 s for the defaults), and the tip against SPHinXsys (docs/validation.md).\n"
                           "With -rift_plate_vf 0.05 it also compares period and amplitude with SPHinXsys at dp = H/10.\n"
                           "With -rift_plate_free a free-free plate (no clamp; kL = 4.730).\n"
                           "Options: -rift_plate_nh (H/dp), -rift_plate_vf, -rift_plate_free, -plate_tol (relative period error, default 0.10).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

/* period (mean of the half periods between zero crossings) and largest |y| of a tip record */
static void PeriodOf(const std::vector<PetscReal> &t, const std::vector<PetscReal> &y, PetscReal *T, PetscReal *amp)
{
  std::vector<PetscReal> c;
  *amp = 0;
  for (size_t k = 0; k < y.size(); k++) {
    *amp = PetscMax(*amp, PetscAbsReal(y[k]));
    if (k && ((y[k - 1] < 0 && y[k] >= 0) || (y[k - 1] > 0 && y[k] <= 0))) c.push_back(t[k - 1] + (t[k] - t[k - 1]) * y[k - 1] / (y[k - 1] - y[k]));
  }
  *T = c.size() >= 3 ? 2 * (c.back() - c.front()) / (c.size() - 1) : 0;
}

/* the SPHinXsys tip record (docs/validation.md), read from its CSV */
static PetscErrorCode ReadSPHinXsys(PetscReal *T, PetscReal *amp)
{
  char                   file[PETSC_MAX_PATH_LEN], line[512];
  std::vector<PetscReal> t, y;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(file, sizeof(file), "%s/solid_oscillating_plate_sphinxsys_tip.csv", RIFT_DATA_DIR));
  FILE *fp = fopen(file, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open the reference %s", file);
  while (fgets(line, sizeof(line), fp)) {
    double a, b, c;
    if (line[0] == '#' || sscanf(line, "%lf,%lf,%lf", &a, &b, &c) != 3) continue;
    t.push_back(a), y.push_back(c);
  }
  fclose(fp);
  PeriodOf(t, y, T, amp);
  PetscFunctionReturn(0);
}

/* the tip: the plate particle with the largest x on the mid-plane (found once, followed by id) */
typedef struct {
  PetscInt64             tip;
  PetscReal              y0, ylast, tlast;
  std::vector<PetscReal> ts, ys; /* the tip displacement record */
} Tip;

static PetscErrorCode TipMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Tip              *tp = (Tip *)ctx;
  const PetscReal  *x;
  const PetscInt64 *gid;
  PetscInt          n, bs, xo;
  PetscReal         y = -PETSC_MAX_REAL, yg;

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (gid[i] == tp->tip) y = x[i * bs + xo + 1];
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(&y, &yg, 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
  tp->ts.push_back(t);
  tp->ys.push_back(yg - tp->y0);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift           rift;
  Tip            tp;
  PetscReal      tol = 0.10, aim = 0.03, vf = 0.01, L = 0.2, H = 0.02, E = 2e6, nu = 0.3975, rho = 1000, dp, h, t;
  PetscInt       nh = 10, steps, N;
  PetscBool      freefree = PETSC_FALSE, mirrored = PETSC_FALSE;
  PetscLogDouble w0, w1;
  PetscMPIInt    size;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-plate_tol", &tol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_plate_vf", &vf, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_plate_length", &L, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_plate_thickness", &H, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_plate_nh", &nh, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-rift_plate_free", &freefree, NULL));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEPLATE));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  {
    RiftRockMaterial m;
    PetscCall(RiftRockGetMaterial(rift, &m));
    E = m.E, nu = m.nu, rho = m.rho0;
  }
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  if (!freefree) { /* with -rift_rock_clamp_mirror the cantilever is clamped at the held column, dp/2 inside the clamp */
    PetscBool mirror;
    PetscCall(RiftRockGetClampMirror(rift, &mirror));
    if (mirror) L += 0.5 * dp, mirrored = PETSC_TRUE;
  }
  { /* the tip particle: largest x, then the one nearest the mid-plane */
    const PetscReal  *x;
    const PetscInt64 *gid;
    PetscInt          n, bs, xo;
    struct {
      double  key;
      int     rank;
    } loc = {-1e300, 0}, glob;
    PetscInt64 best = -1;
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
    PetscCall(RiftGetLocalSize(rift, &n));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
    PetscCall(RiftGetGlobalIds(rift, &gid));
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < n; i++) {
      const double key = x[i * bs + xo] - 1e-3 * std::fabs(x[i * bs + xo + 1] - 0.5 * dp); /* the row just above the mid-plane */
      if (key > loc.key) loc.key = key, best = gid[i], tp.y0 = x[i * bs + xo + 1];
    }
    PetscCall(RiftRestoreState(rift, &x));
    loc.rank = rank;
    PetscCallMPI(MPI_Allreduce(&loc, &glob, 1, MPI_DOUBLE_INT, MPI_MAXLOC, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Bcast(&best, 1, MPIU_INT64, glob.rank, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Bcast(&tp.y0, 1, MPIU_REAL, glob.rank, PETSC_COMM_WORLD));
    tp.tip = best;
  }
  PetscCall(RiftMonitorSet(rift, TipMonitor, &tp, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  {
    const PetscReal k = (freefree ? 4.730040744862704 : 1.875104068711961) / L, omega = std::sqrt(E * H * H * k * k * k * k / (12 * rho * (1 - nu * nu))), Tth = 2 * M_PI / omega;
    PetscReal       T, amp, Tref, aref;
    PeriodOf(tp.ts, tp.ys, &T, &amp);
    PetscCall(ReadSPHinXsys(&Tref, &aref));
    const PetscReal err = T > 0 ? (T - Tth) / Tth : 1.0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s plate: H/dp = %" PetscInt_FMT ", %" PetscInt_FMT " particles, initial tip speed %.3g c0, t = %.3g, %d rank%s\n", freefree ? "Free-free" : "Cantilever", nh, N, (double)vf, (double)t, size, size > 1 ? "s" : ""));
    if (mirrored) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mirror clamp: the beam theory's length is from the held column, %g m\n", (double)L));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "largest tip deflection %.4f m\n", (double)amp));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s plate, period %.4f s vs beam theory %.4f s: error %+.1f %% (tolerance %.0f %%): %s\n", freefree ? "free-free" : "cantilever", (double)T, (double)Tth, (double)(100 * err), (double)(100 * tol), T > 0 && PetscAbsReal(err) <= tol ? "PASS" : "FAIL"));
    { /* shear and rotary inertia (Timoshenko) lengthen the period by about (k r)^2 (1 + E'/(kappa G))/2, r^2 = H^2/12,
         E' = E/(1 - nu^2), kappa = 5/6: a first-order estimate (a Timoshenko beam model gives 1.0 % for both defaults) */
      const PetscReal kr2 = k * k * H * H / 12, dT = 0.5 * kr2 * (1 + 2 / ((5.0 / 6.0) * (1 - nu))), TT = Tth * (1 + dT);
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "vs Timoshenko (estimate, +%.1f %% on beam theory): error %+.1f %% (information, docs/bending.md)\n", (double)(100 * dT), (double)(100 * (T - TT) / TT)));
    }
    if (nh == 10 && !freefree) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "docs/validation.md aim, within %.0f %% of beam theory at H/dp = 10: %s\n", (double)(100 * aim), PetscAbsReal(err) <= aim ? "met" : "not met"));
    if (PetscAbsReal(vf - 0.05) < 1e-12) { /* the SPHinXsys run: same start, dp = H/10 */
      const PetscReal eT = (T - Tref) / Tref, ea = (amp - aref) / aref;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "vs SPHinXsys (dp = H/10): period %.4f s vs %.4f s (%+.1f %%), tip amplitude %.4f m vs %.4f m (%+.1f %%) (tolerance 3 %%): %s\n", (double)T, (double)Tref, (double)(100 * eT), (double)amp, (double)aref, (double)(100 * ea), PetscAbsReal(eT) <= 0.03 && PetscAbsReal(ea) <= 0.03 ? "PASS" : "FAIL"));
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)PetscAbsReal(err), N, steps, (double)(w1 - w0)));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
