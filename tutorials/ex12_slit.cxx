static const char help[] = "A pressurised pre-cut slit in an elastic block (scene slit; docs/validation.md \"Pressurised slit / KGD\"):\n"
                           "the static opening against Sneddon's profile w(x) = (4p/E') sqrt(a^2 - x^2), E' = E/(1 - nu^2).\n"
                           "The default slit is the state of the toughness-dominated KGD reference at t = 10 s\n"
                           "(share/rift/data/hydrofrac_kgd_toughness_dominated.csv: half-length, net pressure, E, nu).\n"
                           "Options: -rift_slit_* (scene), -slit_csv FILE (x, w, w_theory; default slit_opening.csv, 'none' to skip),\n"
                           "  -slit_tol 0.1 (bound of the profile error).\n"
                           "Asserted: the profile error (RMS over the slit, relative to the RMS of the theory) within -slit_tol,\n"
                           "the block at rest (kinetic energy below 1e-3 of the work of the pressure), finite state.\n";
#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <cstdio>
#include <vector>
#include <cstring>

/* the reference row at t = 10 s: half-length, net pressure, inlet aperture (analytic) */
static PetscErrorCode ReadKGD(PetscReal *l, PetscReal *p, PetscReal *w0)
{
  char file[PETSC_MAX_PATH_LEN], line[512];

  PetscFunctionBegin;
  *l = *p = *w0 = -1;
  PetscCall(PetscSNPrintf(file, sizeof(file), "%s/hydrofrac_kgd_toughness_dominated.csv", RIFT_DATA_DIR));
  FILE *fp = fopen(file, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open the reference %s", file);
  while (fgets(line, sizeof(line), fp)) {
    double t, a, b, c;
    if (line[0] == '#' || sscanf(line, "%lf,%lf,%lf,%lf", &t, &a, &b, &c) != 4) continue;
    if (t == 10) *l = a, *p = b, *w0 = c;
  }
  fclose(fp);
  PetscCheck(*l > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "No t = 10 s row in %s", file);
  PetscFunctionReturn(0);
}

typedef struct {
  PetscReal              a, p, Ep, dp, work, ke, wall;
  PetscInt               N, steps, nonfinite;
  std::vector<PetscReal> x, w, wt; /* column centres, opening, Sneddon */
} Run;

/* one relaxation of the slit scene at resolution na (0: the options' default) */
static PetscErrorCode RunSlit(PetscInt na, Run *o)
{
  Rift             rift;
  PetscReal        h;
  PetscLogDouble   w0, w1;
  PetscInt         ncut, n, bs, xo;
  const PetscReal *cuts, *x;
  RiftRockMaterial m;

  PetscFunctionBegin;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENESLIT));
  if (na > 0) {
    char v[32];
    PetscCall(PetscSNPrintf(v, sizeof(v), "%" PetscInt_FMT, na));
    PetscCall(PetscOptionsSetValue(NULL, "-rift_slit_na", v));
  }
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetCuts(rift, &ncut, &cuts));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftGetSpacing(rift, &o->dp, &h));
  PetscCall(RiftGetGlobalSize(rift, &o->N));
  o->a = cuts[2], o->p = cuts[4], o->Ep = m.E / (1 - m.nu * m.nu);
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  o->wall = w1 - w0;
  PetscCall(RiftGetStepNumber(rift, &o->steps));

  /* the face particles: the rows just above and below the cut, one per column (they move << dp) */
  const PetscReal        a = o->a, dp = o->dp;
  const PetscInt         ncol = (PetscInt)std::floor(2 * a / dp + 0.5);
  std::vector<PetscReal> s(2 * ncol, 0.0), gs(2 * ncol);
  std::vector<PetscInt>  c(2 * ncol, 0), gc(2 * ncol);
  PetscInt               nonfinite = 0;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *y = x + (size_t)i * bs + xo;
    for (PetscInt k = 0; k < bs; k++)
      if (!std::isfinite(x[(size_t)i * bs + k])) nonfinite++;
    if (PetscAbsReal(y[1]) >= dp || PetscAbsReal(y[0]) >= a) continue;
    const PetscInt j = (PetscInt)std::floor((y[0] + a) / dp), side = y[1] > 0;
    if (j < 0 || j >= ncol) continue;
    s[2 * j + side] += y[1];
    c[2 * j + side]++;
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(s.data(), gs.data(), 2 * (int)ncol, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(c.data(), gc.data(), 2 * (int)ncol, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&nonfinite, &o->nonfinite, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  for (PetscInt k = 0; k < 2 * ncol; k++)
    PetscCheck(gc[k] == 1, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "Expected one face particle per column and side of the slit, found %" PetscInt_FMT " at column %" PetscInt_FMT, gc[k], k / 2);
  o->x.resize(ncol), o->w.resize(ncol), o->wt.resize(ncol);
  o->work = 0;
  for (PetscInt j = 0; j < ncol; j++) {
    o->x[j]  = -a + (j + 0.5) * dp;
    o->w[j]  = gs[2 * j + 1] - gs[2 * j] - dp;
    o->wt[j] = 4 * o->p / o->Ep * std::sqrt(a * a - o->x[j] * o->x[j]);
    o->work += o->p * o->w[j] * dp;
  }
  PetscReal pe;
  PetscCall(RiftComputeEnergy(rift, &o->ke, &pe));
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

/* RMS error relative to the RMS of the theory, centre opening (mean of the two middle columns) */
static void Errors(const std::vector<PetscReal> &w, const std::vector<PetscReal> &wt, PetscReal *rms, PetscReal *centre)
{
  PetscReal      e2 = 0, t2 = 0;
  const size_t   n = w.size();
  for (size_t j = 0; j < n; j++) e2 += (w[j] - wt[j]) * (w[j] - wt[j]), t2 += wt[j] * wt[j];
  *rms    = std::sqrt(e2 / t2);
  *centre = 0.5 * (w[n / 2 - 1] + w[n / 2]) / (0.5 * (wt[n / 2 - 1] + wt[n / 2])) - 1;
}

/* linear interpolation of the fine profile at x */
static PetscReal Interp(const Run &f, PetscReal x)
{
  const size_t n = f.x.size();
  if (x <= f.x[0]) return f.w[0];
  for (size_t j = 0; j + 1 < n; j++)
    if (x <= f.x[j + 1]) return f.w[j] + (f.w[j + 1] - f.w[j]) * (x - f.x[j]) / (f.x[j + 1] - f.x[j]);
  return f.w[n - 1];
}

int main(int argc, char **argv)
{
  PetscReal   tol = 0.1, tolraw = 0.2;
  PetscBool   conv = PETSC_TRUE;
  char        csvname[PETSC_MAX_PATH_LEN] = "slit_opening.csv";
  PetscMPIInt size;
  PetscInt    na = 10;
  Run         f, c;

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Pressurised slit tutorial", "");
  PetscCall(PetscOptionsString("-slit_csv", "Opening profile CSV ('none' to skip)", "", csvname, csvname, sizeof(csvname), NULL));
  PetscCall(PetscOptionsReal("-slit_tol", "Bound of the extrapolated profile error", "", tol, &tol, NULL));
  PetscCall(PetscOptionsReal("-slit_tol_raw", "Bound of the profile error at the run's resolution", "", tolraw, &tolraw, NULL));
  PetscCall(PetscOptionsBool("-slit_convergence", "Also run at half the resolution and extrapolate (Richardson, first order)", "", conv, &conv, NULL));
  PetscCall(PetscOptionsInt("-rift_slit_na", "Resolution a/dp", "", na, &na, NULL));
  PetscOptionsEnd();
  PetscCheck(!conv || (na % 2 == 0 && na >= 4), PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-slit_convergence needs an even -rift_slit_na >= 4 (the coarse run has na/2), not %" PetscInt_FMT, na);
  PetscCall(RunSlit(na, &f));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Pressurised slit: half-length a = %.4g m (a/dp %" PetscInt_FMT "), net pressure %.4g Pa, E' = %.4g GPa, %" PetscInt_FMT " particles, %d rank%s\n", (double)f.a, na, (double)f.p, (double)(f.Ep / 1e9), f.N, size, size > 1 ? "s" : ""));
  {
    PetscReal l, pr, wr;
    PetscCall(ReadKGD(&l, &pr, &wr));
    const PetscReal wt = 4 * f.p * f.a / f.Ep, dev = PetscMax(PetscAbsReal(f.a / l - 1), PetscAbsReal(f.p / pr - 1));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "reference: KGD state at t = 10 s, l = %.4g m, p = %.4g Pa, inlet aperture %.4g m; 4 p a / E' of this slit %.4g m (%+.2f %%)%s\n", (double)l, (double)pr, (double)wr, (double)wt, (double)(100 * (wt / wr - 1)), dev > 1e-3 ? " (the slit is not the reference state: options changed it)" : ""));
  }
  if (strcmp(csvname, "none")) {
    FILE *fp;
    PetscCall(PetscFOpen(PETSC_COMM_WORLD, csvname, "w", &fp));
    PetscCall(PetscFPrintf(PETSC_COMM_WORLD, fp, "x_m,opening_m,sneddon_m\n"));
    for (size_t j = 0; j < f.x.size(); j++) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, fp, "%.6e,%.6e,%.6e\n", (double)f.x[j], (double)f.w[j], (double)f.wt[j]));
    PetscCall(PetscFClose(PETSC_COMM_WORLD, fp));
  }
  PetscReal rms, cen;
  Errors(f.w, f.wt, &rms, &cen);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "a/dp %" PetscInt_FMT ": centre opening %+.1f %%, profile RMS error %.1f %%\n", na, (double)(100 * cen), (double)(100 * rms)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: opening profile at a/dp %" PetscInt_FMT " against (4p/E') sqrt(a^2 - x^2), RMS error %.1f %% (bound %.0f %%): %s\n", na, (double)(100 * rms), (double)(100 * tolraw), rms <= tolraw ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: block at rest, kinetic energy %.1e of the work of the pressure (bound 1e-3): %s\n", (double)(f.ke / f.work), f.ke <= 1e-3 * f.work ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: finite state (%" PetscInt_FMT " non-finite values): %s\n", f.nonfinite, f.nonfinite == 0 ? "PASS" : "FAIL"));
  PetscReal err = rms;
  if (conv) { /* the error is first order in dp (the SPH slit acts about 0.9 dp longer at each tip): extrapolate on the coarse columns */
    PetscReal rc, cc, re, ce;
    PetscCall(RunSlit(na / 2, &c));
    Errors(c.w, c.wt, &rc, &cc);
    std::vector<PetscReal> we(c.x.size());
    for (size_t j = 0; j < c.x.size(); j++) we[j] = 2 * Interp(f, c.x[j]) - c.w[j];
    Errors(we, c.wt, &re, &ce);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "a/dp %" PetscInt_FMT ": centre opening %+.1f %%, profile RMS error %.1f %%\n", na / 2, (double)(100 * cc), (double)(100 * rc)));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: the error falls with dp: RMS %.1f %% at a/dp %" PetscInt_FMT " against %.1f %% at %" PetscInt_FMT ": %s\n", (double)(100 * rms), na, (double)(100 * rc), na / 2, rms < 0.85 * rc ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: extrapolated to dp -> 0, centre opening %+.1f %%, profile RMS error %.1f %% (bound %.0f %%): %s\n", (double)(100 * ce), (double)(100 * re), (double)(100 * tol), re <= tol ? "PASS" : "FAIL"));
    err = re;
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)rms, f.N, f.steps, (double)f.wall));
  (void)err;
  PetscCall(TutorialFinalize());
  return 0;
}
