static const char help[] = "Block on an incline (docs/validation.md): an elastic block on a fixed floor, gravity tilted by theta,\n"
                           "Coulomb contact friction mu.  Sticks for mu >= tan theta; otherwise slides with\n"
                           "a = g (sin theta - mu cos theta).  The acceleration is fitted to the block's centre of mass,\n"
                           "s(t) = s0 + v0 t + a t^2/2, after the tilt ramp, and compared with\n"
                           "share/rift/data/contact_block_on_incline_analytic.csv.  One run per value of -incline_mu.\n"
                           "Options: -incline_mu m1,m2,... (default 0,0.2,0.4,0.7), -incline_tol (relative error of a, default 0.02),\n"
                           "-incline_creep (largest fitted displacement after the ramp when sticking, in dp, default 0.005),\n"
                           "-incline_elastic (largest displacement from the start when sticking, in dp, default 0.05),\n"
                           "-incline_fit_delay (s after the ramp before the fit window, default 0.02), -incline_trace (print s(t)), and the scene's -rift_incline_*.\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

typedef struct {
  PetscInt64             nfloor; /* the floor's particles come first: block = gid >= nfloor */
  std::vector<PetscReal> t, sx, sy;
} Track;

static PetscErrorCode BlockCentre(Rift rift, PetscInt64 nfloor, PetscReal c[2])
{
  const PetscReal  *x;
  const PetscInt64 *gid;
  PetscInt          n, bs, xo;
  PetscReal         l[3] = {0, 0, 0}, g[3];

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (gid[i] >= nfloor) l[0] += x[i * bs + xo], l[1] += x[i * bs + xo + 1], l[2] += 1;
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l, g, 3, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD)); /* equal masses */
  c[0] = g[0] / g[2], c[1] = g[1] / g[2];
  PetscFunctionReturn(0);
}

static PetscErrorCode TrackMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Track    *tr = (Track *)ctx;
  PetscReal c[2];

  PetscFunctionBegin;
  (void)step;
  PetscCall(BlockCentre(rift, tr->nfloor, c));
  tr->t.push_back(t), tr->sx.push_back(c[0]), tr->sy.push_back(c[1]);
  PetscFunctionReturn(0);
}

/* least-squares s = c0 + c1 t + c2 t^2 over the samples with t >= t0 (times shifted by t0) */
static void FitQuadratic(const Track &tr, PetscReal t0, PetscReal c[3], PetscInt *ns)
{
  double A[3][4] = {{0}};
  *ns            = 0;
  for (size_t k = 0; k < tr.t.size(); k++) {
    if (tr.t[k] < t0) continue;
    const double tt = tr.t[k] - t0, p[3] = {1, tt, tt * tt};
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) A[i][j] += p[i] * p[j];
      A[i][3] += p[i] * tr.sx[k];
    }
    (*ns)++;
  }
  for (int i = 0; i < 3; i++) /* Gauss-Jordan on the 3x3 normal equations */
    for (int r = 0; r < 3; r++) {
      if (r == i) continue;
      const double f = A[r][i] / A[i][i];
      for (int j = 0; j < 4; j++) A[r][j] -= f * A[i][j];
    }
  for (int i = 0; i < 3; i++) c[i] = A[i][3] / A[i][i];
}

/* the CSV row with this theta and mu (within 1e-3); *found false if none */
static PetscErrorCode ReferenceRow(PetscReal theta, PetscReal mu, PetscBool *found, PetscBool *slide, PetscReal *a)
{
  char  line[1024];
  FILE *fp;

  PetscFunctionBegin;
  *found = PETSC_FALSE;
  fp     = fopen(RIFT_DATA_DIR "/contact_block_on_incline_analytic.csv", "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open %s", RIFT_DATA_DIR "/contact_block_on_incline_analytic.csv");
  while (fgets(line, sizeof(line), fp)) {
    double th, m, aa;
    char   regime[32];
    if (line[0] == '#' || std::strncmp(line, "theta", 5) == 0) continue;
    if (sscanf(line, "%lf,%lf,%31[^,],%lf", &th, &m, regime, &aa) != 4) continue;
    if (std::fabs(th - theta) < 1e-6 && std::fabs(m - mu) < 1e-3) {
      *found = PETSC_TRUE;
      *slide = (PetscBool)(std::strcmp(regime, "slide") == 0);
      *a     = aa;
      break;
    }
  }
  fclose(fp);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscReal   mus[16] = {0, 0.2, 0.4, 0.7}, tol = 0.02, creep = 0.005, elastic = 0.05, delay = 0.02;
  PetscReal   theta = 30, tsettle = 0.1, tramp = 0.1, g = 9.81;
  PetscInt    nmu = 16, nfail = 0;
  PetscBool   flg, trace = PETSC_FALSE;
  PetscMPIInt size;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-incline_mu", mus, &nmu, &flg));
  if (!flg) nmu = 4;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-incline_tol", &tol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-incline_creep", &creep, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-incline_elastic", &elastic, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-incline_fit_delay", &delay, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-incline_trace", &trace, NULL));
  /* the scene's defaults, needed for the reference and the fit window */
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_incline_theta", &theta, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_incline_settle", &tsettle, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_incline_ramp", &tramp, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_incline_g", &g, NULL));
  PetscCall(PetscOptionsHasName(NULL, NULL, "-rift_contact_friction", &flg));
  PetscCheck(!flg, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "ex7 sets the friction per run from -incline_mu; do not give -rift_contact_friction");
  PetscCheck(nmu >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "-incline_mu needs at least one value");

  for (PetscInt k = 0; k < nmu; k++) {
    const PetscReal mu = mus[k], th = theta * M_PI / 180.0;
    Rift            rift;
    Track           tr;
    PetscReal       dp, h, c0[2], c1[2], t;
    PetscInt        N, steps;
    PetscLogDouble  w0, w1;
    char            val[64];

    PetscCheck(mu >= 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-incline_mu %g must be non-negative", (double)mu);
    PetscCall(PetscSNPrintf(val, sizeof(val), "%.12g", (double)mu));
    PetscCall(PetscOptionsSetValue(NULL, "-rift_incline_mu", val));
    PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
    PetscCall(RiftSetSceneType(rift, RIFTSCENEINCLINE));
    PetscCall(RiftSetFromOptions(rift));
    PetscCall(RiftSetUp(rift));
    PetscCall(RiftGetSpacing(rift, &dp, &h));
    PetscCall(RiftGetGlobalSize(rift, &N));
    { /* the floor's particles (y < 0 at the start) were added first */
      const PetscReal *x;
      PetscInt         n, bs, xo;
      PetscInt64       l = 0;
      PetscCall(RiftGetLocalSize(rift, &n));
      PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
      PetscCall(RiftGetState(rift, &x));
      for (PetscInt i = 0; i < n; i++) l += x[i * bs + xo + 1] < 0;
      PetscCall(RiftRestoreState(rift, &x));
      PetscCallMPI(MPI_Allreduce(&l, &tr.nfloor, 1, MPIU_INT64, MPI_SUM, PETSC_COMM_WORLD));
    }
    PetscCall(BlockCentre(rift, tr.nfloor, c0));
    PetscCall(RiftMonitorSet(rift, TrackMonitor, &tr, NULL));
    PetscCall(PetscTime(&w0));
    PetscCall(RiftSolve(rift));
    PetscCall(PetscTime(&w1));
    PetscCall(RiftGetTime(rift, &t));
    PetscCall(RiftGetStepNumber(rift, &steps));
    PetscCall(BlockCentre(rift, tr.nfloor, c1));

    PetscBool found, slide = (PetscBool)(std::tan(th) > mu);
    PetscReal aref = slide ? g * (std::sin(th) - mu * std::cos(th)) : 0;
    PetscCall(ReferenceRow(theta, mu, &found, &slide, &aref));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Block on a %g deg incline, mu = %.3f: %" PetscInt_FMT " particles, dp %g, t = %.3g, %d rank%s; reference %s: %s, a = %.4f m/s^2\n", (double)theta, (double)mu, N, (double)dp, (double)t, size, size > 1 ? "s" : "", found ? "CSV row" : "formula (no CSV row)", slide ? "slide" : "stick", (double)aref));
    PetscReal err = 0, a = 0, disp = c1[0] - c0[0], drift = 0;
    PetscInt  ns  = 0;
    const PetscReal tf = tsettle + tramp + delay;
    {
      PetscReal c[3];
      FitQuadratic(tr, tf, c, &ns);
      a = 2 * c[2];
      /* creep: fitted displacement over the window (insensitive to small oscillations) */
      drift = c[1] * (t - tf) + c[2] * (t - tf) * (t - tf);
    }
    if (ns < 10) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "only %" PetscInt_FMT " samples after t = %g: run longer (-ts_max_time): FAIL\n", ns, (double)tf));
      nfail++;
    } else if (slide) {
      err = (a - aref) / aref;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "slides: fitted a = %.4f m/s^2 over t in [%.3f, %.3f] (%" PetscInt_FMT " samples), error %+.2f %% (tolerance %.0f %%): %s\n", (double)a, (double)tf, (double)t, ns, (double)(100 * err), (double)(100 * tol), PetscAbsReal(err) <= tol ? "PASS" : "FAIL"));
      if (PetscAbsReal(err) > tol) nfail++;
    } else {
      err = PetscAbsReal(disp) / dp;
      const PetscReal cr = PetscAbsReal(drift) / dp;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sticks: centre moved %.1e dp along the floor in all (elastic; bound %.2g dp): %s\n", (double)err, (double)elastic, err <= elastic ? "PASS" : "FAIL"));
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "creep over t in [%.3f, %.3f] (fitted): %.1e dp (bound %.2g dp): %s\n", (double)tf, (double)t, (double)cr, (double)creep, cr <= creep ? "PASS" : "FAIL"));
      if (err > elastic || cr > creep) nfail++;
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT mu=%.4f a=%.6e aref=%.6e err=%.6e disp=%.6e drift=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)mu, (double)a, (double)aref, (double)err, (double)disp, (double)drift, N, steps, (double)(w1 - w0)));
    if (trace) /* t, centre of the block */
      for (size_t q = 0; q < tr.t.size(); q += PetscMax(1, tr.t.size() / 50)) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  trace t %.4f x %.6e y %.6e\n", (double)tr.t[q], (double)(tr.sx[q] - c0[0]), (double)(tr.sy[q] - c0[1])));
    PetscCall(RiftDestroy(&rift));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "incline: %s\n", nfail ? "FAIL" : "PASS"));
  PetscCall(TutorialFinalize());
  return 0;
}
