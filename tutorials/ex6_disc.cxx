static const char help[] = "Brazilian disc (docs/validation.md): a disc between two bonded flat platens (scene disc).\n"
                           "(a) below failure, the stress along both diameters against the point-load solution\n"
                           "    (brazilian_disc_analytic_profiles.csv), normalised by sigma0 = 2P/(pi D), P the measured load, r/R <= r_max;\n"
                           "(b) the peak load with failure on against P_f = R_t pi D / 2;\n"
                           "(c) the crack runs along the loaded (vertical) diameter.\n"
                           "Options: -rift_disc_n (D/dp), -disc_tol_field (0.05), -disc_tol_peak (0.15), -disc_rmax (0.6),\n"
                           "  -disc_elastic_fraction (load at which the field is taken, in units of P_f; 0.5), -disc_band (0.15 R),\n"
                           "  -disc_csv FILE (t, platen displacement, load), -disc_data FILE (reference profiles).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

typedef struct {
  PetscReal D, R, Pf, frac, rmax, v;
  PetscReal Pmax, tmax_load, Psnap, tsnap;
  PetscInt  snapped, stop;
  PetscInt64 nfail_snap;
  /* profiles: 0 hor sxx, 1 hor syy, 2 vert sxx, 3 vert syy: sum (sim-ref)^2, sum ref^2, max |sim-ref|, count */
  PetscReal e2[4], r2[4], emax[4], cnt[4];
  PetscReal he2[4], hr2[4]; /* against Hondros (flat of half-angle alpha) */
  PetscReal alpha;
  PetscBool dump;
  std::vector<PetscReal> ref[5];
  FILE     *csv;
} Ctx;

static PetscErrorCode ReadProfiles(const char *file, Ctx *c)
{
  FILE *fp;
  char  line[1024];

  PetscFunctionBegin;
  fp = fopen(file, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open the reference profiles %s (-disc_data)", file);
  while (fgets(line, sizeof(line), fp)) {
    double v[5];
    if (line[0] == '#' || line[0] == 'r') continue;
    if (sscanf(line, "%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4]) != 5) continue;
    for (int k = 0; k < 5; k++) c->ref[k].push_back(v[k]);
  }
  fclose(fp);
  PetscCheck(c->ref[0].size() >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "No profile rows in %s", file);
  PetscFunctionReturn(0);
}

static PetscReal Interp(const Ctx *c, PetscInt col, PetscReal r)
{
  const std::vector<PetscReal> &R = c->ref[0], &V = c->ref[col];
  if (r <= R[0]) return V[0];
  for (size_t k = 1; k < R.size(); k++)
    if (r <= R[k]) return V[k - 1] + (V[k] - V[k - 1]) * (r - R[k - 1]) / (R[k] - R[k - 1]);
  return V.back();
}

/* Hondros (1959): pressure over the arc 2 alpha, along the vertical diameter (rho = r/R), in units
   of sigma0 = 2P/(pi D), P = 2 alpha R p: sxx, syy */
static void Hondros(PetscReal a, PetscReal rho, PetscReal *sxx, PetscReal *syy)
{
  const PetscReal r2 = rho * rho, A = (1 - r2) * std::sin(2 * a) / (1 - 2 * r2 * std::cos(2 * a) + r2 * r2), B = std::atan((1 + r2) / (1 - r2) * std::tan(a));
  *sxx = (A - B) / a;
  *syy = -(A + B) / a;
}

/* the platen load P per unit thickness (mean of both platens) */
static PetscErrorCode Load(Rift rift, PetscReal *P)
{
  PetscReal f1[2], f2[2];

  PetscFunctionBegin;
  PetscCall(RiftRockGetReaction(rift, 1, f1));
  PetscCall(RiftRockGetReaction(rift, 2, f2));
  *P = 0.5 * (f1[1] - f2[1]);
  PetscFunctionReturn(0);
}

/* The field on the two diameters at the rows of the reference (r/R = 0, 0.05, ..., both signs),
   as the Shepard-normalised SPH interpolation sum_j V_j sigma_j W_j / sum_j V_j W_j over intact
   rock: the field a continuum would see (single particles carry lattice-scale noise). */
static PetscErrorCode Snapshot(Rift rift, Ctx *c, PetscReal P)
{
  PetscInt               n, bs, xo, ro;
  const PetscReal       *x, *mass;
  const PetscInt        *ph;
  PetscReal              dp, h;
  std::vector<PetscReal> sig, pts, l, g;
  std::vector<PetscInt>  dmg;

  PetscFunctionBegin;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, &ro));
  sig.resize((size_t)4 * n + 1);
  dmg.resize((size_t)n + 1);
  PetscCall(RiftRockGetStress(rift, sig.data()));
  PetscCall(RiftRockGetDamage(rift, dmg.data()));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &mass));
  for (size_t k = 0; k < c->ref[0].size(); k++) { /* (dir, signed r/R) */
    const PetscReal r = c->ref[0][k];
    if (r > c->rmax + 1e-9) break;
    for (int sg = (r > 0 ? -1 : 1); sg <= 1; sg += 2)
      for (int dir = 0; dir < 2; dir++) pts.push_back(dir), pts.push_back(sg * r);
  }
  const size_t np = pts.size() / 2;
  l.assign(3 * np, 0), g.resize(3 * np);
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    if (ph[i] != RIFT_PHASE_ROCK || dmg[i] != 1) continue;
    const PetscReal xx = x[i * bs + xo], yy = x[i * bs + xo + 1], V = mass[i] / x[i * bs + ro];
    for (size_t k = 0; k < np; k++) {
      const PetscReal px = pts[2 * k] ? 0 : pts[2 * k + 1] * c->R, py = pts[2 * k] ? pts[2 * k + 1] * c->R : 0, rr = std::hypot(xx - px, yy - py);
      PetscReal       W, dW;
      if (rr >= 2 * h) continue;
      PetscCall(RiftKernelEvaluate(rift, rr, &W, &dW));
      l[3 * k] += V * W, l[3 * k + 1] += V * W * sig[(size_t)4 * i], l[3 * k + 2] += V * W * sig[(size_t)4 * i + 1];
    }
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l.data(), g.data(), (PetscMPIInt)(3 * np), MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  const PetscReal s0 = 2 * P / (M_PI * c->D);
  for (int k = 0; k < 4; k++) c->e2[k] = c->r2[k] = c->emax[k] = c->cnt[k] = 0;
  for (int k = 0; k < 2; k++) c->he2[k] = c->hr2[k] = 0;
  for (size_t k = 0; k < np; k++) {
    const int       dir = (int)pts[2 * k];
    const PetscReal rho = PetscAbsReal(pts[2 * k + 1]);
    for (int comp = 0; comp < 2; comp++) {
      const int       pr  = 2 * dir + comp;
      const PetscReal sim = g[3 * k + 1 + comp] / g[3 * k] / s0, ref = Interp(c, 1 + pr, rho), e = sim - ref;
      if (c->dump) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dump %d %+.2f %.4f %.4f\n", pr, (double)pts[2 * k + 1], (double)sim, (double)ref));
      c->e2[pr] += e * e, c->r2[pr] += ref * ref, c->emax[pr] = PetscMax(c->emax[pr], PetscAbsReal(e)), c->cnt[pr] += 1;
      if (dir == 1) {
        PetscReal hx, hy;
        Hondros(c->alpha, rho, &hx, &hy);
        const PetscReal hr = comp ? hy : hx;
        c->he2[comp] += (sim - hr) * (sim - hr), c->hr2[comp] += hr * hr;
      }
    }
  }
  {
    PetscInt64 nt, ns;
    PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
    c->nfail_snap = nt + ns;
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode DiscMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Ctx      *c = (Ctx *)ctx;
  PetscReal P;

  PetscFunctionBegin;
  PetscCall(Load(rift, &P));
  if (c->csv) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->csv, "%.6e,%.6e,%.6e\n", (double)t, (double)(2 * c->v * t), (double)P));
  if (P > c->Pmax) c->Pmax = P, c->tmax_load = t;
  if (!c->snapped && P >= c->frac * c->Pf) {
    PetscCall(Snapshot(rift, c, P));
    c->snapped = 1, c->Psnap = P, c->tsnap = t;
  }
  /* the disc has split: the load fell below half its peak; stop after the next step */
  if (!c->stop && c->Pmax > 0.2 * c->Pf && P < 0.5 * c->Pmax) {
    c->stop = 1;
    PetscCall(RiftStop(rift));
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift             rift;
  Ctx              c;
  PetscReal        tolf = 0.05, tolp = 0.15, band = 0.15, t, dp, h, alpha = 8.0;
  PetscInt         n = 40, steps, N;
  PetscLogDouble   w0, w1;
  PetscMPIInt      size;
  char             data[PETSC_MAX_PATH_LEN] = RIFT_DATA_DIR "/brazilian_disc_analytic_profiles.csv", csv[PETSC_MAX_PATH_LEN] = "";
  RiftRockMaterial m;
  PetscBool        failure = PETSC_TRUE;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  c.D = 0.05, c.frac = 0.5, c.rmax = 0.6, c.v = 0.04;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-disc_tol_field", &tolf, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-disc_tol_peak", &tolp, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-disc_band", &band, NULL));
  c.dump = PETSC_FALSE;
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-disc_dump", &c.dump, NULL)); /* per-particle profiles, for plotting */
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-disc_rmax", &c.rmax, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-disc_elastic_fraction", &c.frac, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-disc_data", data, sizeof(data), NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-disc_csv", csv, sizeof(csv), NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_disc_diameter", &c.D, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_disc_speed", &c.v, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_disc_flat_angle", &alpha, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_disc_n", &n, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-rift_rock_failure", &failure, NULL));
  PetscCheck(c.frac > 0 && c.frac < 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-disc_elastic_fraction %g must lie in (0, 1)", (double)c.frac);
  PetscCheck(c.rmax > 0 && c.rmax < 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-disc_rmax %g must lie in (0, 1)", (double)c.rmax);
  c.R = 0.5 * c.D;
  PetscCall(ReadProfiles(data, &c));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEDISC));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  { /* the flat the lattice makes: particles |x| <= R sin(alpha), each dp wide (as in the scene) */
    const PetscReal b = c.R * std::sin(alpha * M_PI / 180);
    c.alpha = std::asin((std::floor(b / dp + 1e-12) + 0.5) * dp / c.R);
  }
  c.Pf = m.tensile / m.strength_reduction * M_PI * c.D / 2;
  c.Pmax = -PETSC_MAX_REAL, c.tmax_load = 0, c.snapped = 0, c.stop = 0, c.csv = NULL, c.Psnap = 0, c.tsnap = 0, c.nfail_snap = 0;
  if (csv[0]) PetscCall(RiftCSVOpen(PETSC_COMM_WORLD, csv, "t,platen_displacement,load_per_thickness", &c.csv));
  PetscCall(RiftMonitorSet(rift, DiscMonitor, &c, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  if (c.csv) fclose(c.csv);

  const PetscReal K = m.E / (3 * (1 - 2 * m.nu)), G = m.E / (2 * (1 + m.nu)), cw = std::sqrt((K + 4 * G / 3) / m.rho0);
  PetscReal       errf = 1, errp = 1, errcsv = 1;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Brazilian disc: D/dp = %" PetscInt_FMT ", %" PetscInt_FMT " particles, flats of half-angle %g deg, failure %s, %d rank%s\n", n, N, (double)alpha, failure ? "on" : "off", size, size > 1 ? "s" : ""));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "loading time to the peak %.3g s = %.0f wave transits D/c (quasi-static: >> 1)\n", (double)c.tmax_load, (double)(c.tmax_load * cw / c.D)));
  /* (a) the elastic field */
  if (c.snapped) {
    const char *names[4] = {"horizontal diameter sxx", "horizontal diameter syy", "vertical diameter sxx", "vertical diameter syy"};
    errf = 0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "(a) field at P = %.3f P_f (t = %.3g s, %lld failed particles), r/R <= %g, sigma0 = 2P/(pi D):\n", (double)(c.Psnap / c.Pf), (double)c.tsnap, (long long)c.nfail_snap, (double)c.rmax));
    for (int k = 0; k < 4; k++) {
      const PetscReal e = c.r2[k] > 0 ? std::sqrt(c.e2[k] / c.r2[k]) : 1;
      errf = PetscMax(errf, e);
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "    %s: relative L2 error %.2f %%, largest deviation %.3f sigma0 (%d points)\n", names[k], (double)(100 * e), (double)c.emax[k], (int)c.cnt[k]));
    }
    const PetscReal hx = std::sqrt(c.he2[0] / c.hr2[0]), hy = std::sqrt(c.he2[1] / c.hr2[1]);
    const PetscReal errh = PetscMax(PetscMax(std::sqrt(c.e2[0] / c.r2[0]), std::sqrt(c.e2[1] / c.r2[1])), PetscMax(hx, hy));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "    vertical diameter against Hondros (the load spread over the flats, half-angle %.2f deg): sxx %.2f %%, syy %.2f %%\n", (double)(c.alpha * 180 / M_PI), (double)(100 * hx), (double)(100 * hy)));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "(a) all four profiles against the point-load solution: largest error %.2f %% (aim %.0f %%: %s)\n", (double)(100 * errf), (double)(100 * tolf), errf <= tolf ? "met" : "aim not met: the flats spread the load, see Hondros"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "(a) horizontal diameter vs point load, vertical vs Hondros: largest error %.2f %% (tolerance %.0f %%): %s\n", (double)(100 * errh), (double)(100 * tolf), errh <= tolf ? "PASS" : "FAIL"));
    errcsv = errf, errf = errh;
  } else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "(a) the load never reached %.2f P_f: FAIL\n", (double)c.frac));
  /* (b) peak load */
  if (failure) {
    errp = (c.Pmax - c.Pf) / c.Pf;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "(b) peak load %.4g N/m vs P_f = R_t pi D/2 = %.4g N/m: error %+.1f %% (aim %.0f %%): %s\n", (double)c.Pmax, (double)c.Pf, (double)(100 * errp), (double)(100 * tolp), PetscAbsReal(errp) <= tolp ? "PASS" : "FAIL (aim not met)"));
  }
  /* (c) the crack */
  PetscReal band_frac = 0, span = 0;
  if (failure) {
    PetscInt         nl, bs, xo;
    const PetscReal *x;
    std::vector<PetscInt> dmg;
    PetscReal        l[4] = {0, 0, PETSC_MAX_REAL, -PETSC_MAX_REAL}, g[4];
    PetscInt64       nt, ns;
    PetscCall(RiftGetLocalSize(rift, &nl));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
    dmg.resize((size_t)nl + 1);
    PetscCall(RiftRockGetDamage(rift, dmg.data()));
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < nl; i++) {
      if (dmg[i] != 2) continue;
      const PetscReal xx = x[i * bs + xo], yy = x[i * bs + xo + 1];
      l[0] += 1;
      if (PetscAbsReal(xx) <= band * c.R) l[1] += 1, l[2] = PetscMin(l[2], yy), l[3] = PetscMax(l[3], yy);
    }
    PetscCall(RiftRestoreState(rift, &x));
    PetscCallMPI(MPI_Allreduce(l, g, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(&l[2], &g[2], 1, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(&l[3], &g[3], 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
    PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
    band_frac = g[0] > 0 ? g[1] / g[0] : 0;
    span      = g[1] > 0 ? (g[3] - g[2]) / c.D : 0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "(c) %lld tensile and %lld shear failures; %.0f %% of the tensile ones within |x| <= %g R, spanning %.0f %% of D (aim: >= 60 %% and >= 50 %%): %s\n", (long long)nt, (long long)ns, (double)(100 * band_frac), (double)band, (double)(100 * span), band_frac >= 0.6 && span >= 0.5 ? "PASS" : "FAIL (aim not met)"));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e err_pointload=%.6e peak_err=%.6e band=%.4f span=%.4f particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)errf, (double)errcsv, (double)errp, (double)band_frac, (double)span, N, steps, (double)(w1 - w0)));
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
