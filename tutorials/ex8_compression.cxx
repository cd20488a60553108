static const char help[] = "Uniaxial compression of an intact rectangular sample between bonded platens (scene compression).\n"
                           "The stress-strain curve from the platen reaction: the apparent modulus of its linear part against the\n"
                           "plane-strain modulus E/(1 - nu^2) (smooth ends: the elastic state is homogeneous uniaxial stress), and the\n"
                           "peak stress (UCS) against the Mohr-Coulomb value 2 c cos(phi)/(1 - sin(phi)) (information).\n"
                           "Options: -rift_compression_n (W/dp), -comp_tol_E (relative, default 0.03; VALIDATION aims at 0.02), -comp_csv FILE (strain, stress;\n"
                           "  default compression_stress_strain.csv, 'none' to skip), -comp_fit_lo/-comp_fit_hi (fit window in units\n"
                           "  of the peak stress, 0.1 and 0.5).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <cstring>
#include <vector>

typedef struct {
  PetscReal              W, H, v, smax, epsmax;
  PetscInt               stop;
  std::vector<PetscReal> eps, sig, ext; /* platen strain, stress, extensometer strain */
  std::vector<PetscReal> zz;             /* mean sigma_zz / sigma_yy of the sample's core (plane strain: nu) */
  std::vector<signed char> gauge;         /* by global id: 1 top gauge row, 2 bottom gauge row */
  PetscReal              L0;             /* initial gauge length */
  FILE                  *csv;
} Ctx;

/* virtual extensometer (a strain gauge on the sample, as in the laboratory): distance between the
   mean heights of two particle rows at y = +-H/4, away from the platens' end zones */
static PetscErrorCode Gauge(Rift rift, Ctx *c, PetscReal *L)
{
  PetscInt          n, bs, xo;
  const PetscReal  *x;
  const PetscInt64 *gid;
  PetscReal         l[4] = {0, 0, 0, 0}, g[4];

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    const signed char k = gid[i] < (PetscInt64)c->gauge.size() ? c->gauge[gid[i]] : 0;
    if (k) l[2 * (k - 1)] += x[i * bs + xo + 1], l[2 * (k - 1) + 1] += 1;
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(l, g, 4, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  *L = g[0] / g[1] - g[2] / g[3];
  PetscFunctionReturn(0);
}

static PetscErrorCode CompMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Ctx      *c = (Ctx *)ctx;
  PetscReal f1[2], f2[2];

  PetscFunctionBegin;
  PetscCall(RiftRockGetReaction(rift, 1, f1));
  PetscCall(RiftRockGetReaction(rift, 2, f2));
  const PetscReal s = 0.5 * (f1[1] - f2[1]) / c->W, e = 2 * c->v * t / c->H; /* compression positive */
  PetscReal        ey;
  PetscCall(Gauge(rift, c, &ey));
  if (step == 0) c->L0 = ey;
  const PetscReal ex = (c->L0 - ey) / c->L0;
  { /* the out-of-plane stress of the core |x| < W/4, |y| < H/4: sigma_zz = nu sigma_yy with smooth ends */
    PetscInt               n, bs, xo;
    const PetscReal       *x;
    PetscCall(RiftGetLocalSize(rift, &n));
    std::vector<PetscReal> sg((size_t)n * 4);
    std::vector<PetscInt>  dmg(n), grp(n);
    PetscReal              l[2] = {0, 0}, gsum[2];
    PetscCall(RiftRockGetStress(rift, sg.data()));
    PetscCall(RiftRockGetDamage(rift, dmg.data()));
    PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < n; i++)
      if (dmg[i] == 1 && grp[i] == 0 && PetscAbsReal(x[i * bs + xo]) < 0.25 * c->W && PetscAbsReal(x[i * bs + xo + 1]) < 0.25 * c->H) l[0] += sg[i * 4 + 3], l[1] += sg[i * 4 + 1];
    PetscCall(RiftRestoreState(rift, &x));
    PetscCallMPI(MPI_Allreduce(l, gsum, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
    c->zz.push_back(gsum[1] != 0 ? gsum[0] / gsum[1] : 0);
  }
  c->eps.push_back(e), c->sig.push_back(s), c->ext.push_back(ex);
  if (c->csv) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->csv, "%.6e,%.6e,%.6e,%.6e\n", (double)t, (double)e, (double)ex, (double)s));
  if (s > c->smax) c->smax = s, c->epsmax = e;
  if (!c->stop && c->smax > 0 && s < 0.5 * c->smax) { /* past the peak (the sample collapsed): stop after the next step */
    c->stop = 1;
    PetscCall(RiftStop(rift));
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift             rift;
  Ctx              c;
  PetscReal        tolE = 0.03, aimE = 0.02, tolU = 0.05, flo = 0.1, fhi = 0.5, t, dp, h;
  PetscInt         n = 20, steps, N;
  PetscLogDouble   w0, w1;
  PetscMPIInt      size;
  char             csv[PETSC_MAX_PATH_LEN] = "compression_stress_strain.csv", ends[64] = "smooth";
  RiftRockMaterial m;
  PetscBool        none;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  c.W = 0.025, c.H = 0.05, c.v = 0.1, c.smax = -PETSC_MAX_REAL, c.epsmax = 0, c.stop = 0, c.csv = NULL;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-comp_tol_E", &tolE, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-comp_fit_lo", &flo, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-comp_tol_ucs", &tolU, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-comp_fit_hi", &fhi, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-comp_csv", csv, sizeof(csv), NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_compression_width", &c.W, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_compression_height", &c.H, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_compression_speed", &c.v, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_compression_n", &n, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-rift_compression_ends", ends, sizeof(ends), NULL));
  PetscCheck(flo >= 0 && fhi > flo && fhi <= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "Fit window [%g, %g] of the peak stress must satisfy 0 <= lo < hi <= 1 (-comp_fit_lo, -comp_fit_hi)", (double)flo, (double)fhi);
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENECOMPRESSION));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  { /* the lattice sample the scene built: W = n dp, H = floor(H/dp) dp */
    c.W = std::floor(c.W / dp + 0.5) * dp;
    c.H = std::floor(c.H / dp + 1e-9) * dp;
  }
  { /* the gauge rows: the particle rows nearest y = +-H/4 */
    PetscInt          nl, bs, xo, Ng;
    const PetscReal  *x;
    const PetscInt64 *gid;
    std::vector<signed char> lg;
    PetscCall(RiftGetGlobalSize(rift, &Ng));
    lg.assign((size_t)Ng, 0), c.gauge.resize((size_t)Ng);
    PetscCall(RiftGetLocalSize(rift, &nl));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
    PetscCall(RiftGetGlobalIds(rift, &gid));
    PetscCall(RiftGetState(rift, &x));
    /* rows sit at (j + 1/2) dp - H/2; take the row whose centre is nearest y = H/4 and its mirror */
    const PetscReal yr = (std::floor(0.75 * c.H / dp) + 0.5) * dp - 0.5 * c.H;
    for (PetscInt i = 0; i < nl; i++) {
      const PetscReal y = x[i * bs + xo + 1];
      if (PetscAbsReal(y - yr) < 0.25 * dp) lg[gid[i]] = 1;
      if (PetscAbsReal(y + yr) < 0.25 * dp) lg[gid[i]] = 2;
    }
    PetscCall(RiftRestoreState(rift, &x));
    PetscCallMPI(MPI_Allreduce(lg.data(), c.gauge.data(), (PetscMPIInt)Ng, MPI_SIGNED_CHAR, MPI_MAX, PETSC_COMM_WORLD));
  }
  PetscCall(PetscStrcmp(csv, "none", &none));
  if (!none) PetscCall(RiftCSVOpen(PETSC_COMM_WORLD, csv, "t,strain_platens,strain_gauge,stress_Pa", &c.csv));
  PetscCall(RiftMonitorSet(rift, CompMonitor, &c, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  if (c.csv) fclose(c.csv);

  const PetscReal Eps = m.E / (1 - m.nu * m.nu), cc = m.cohesion / m.strength_reduction, phi = m.friction * M_PI / 180, ucs_mc = 2 * cc * std::cos(phi) / (1 - std::sin(phi));
  /* least-squares lines through the rising part of the curve with flo smax <= stress <= fhi smax */
  PetscReal Eapp = 0, Egauge = 0, np = 0;
  for (int w = 0; w < 2; w++) {
    const std::vector<PetscReal> &E = w ? c.ext : c.eps;
    PetscReal                     Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
    np = 0;
    for (size_t k = 0; k < E.size(); k++) {
      if (c.eps[k] > c.epsmax) break;
      if (c.sig[k] < flo * c.smax || c.sig[k] > fhi * c.smax) continue;
      Sx += E[k], Sy += c.sig[k], Sxx += E[k] * E[k], Sxy += E[k] * c.sig[k], np += 1;
    }
    (w ? Egauge : Eapp) = np >= 2 ? (np * Sxy - Sx * Sy) / (np * Sxx - Sx * Sx) : 0;
  }
  const PetscReal errE = (Egauge - Eps) / Eps, errP = (Eapp - Eps) / Eps, errU = (c.smax - ucs_mc) / ucs_mc;
  PetscReal       rzz  = 0; /* sigma_zz / sigma_yy when the stress first reaches 30 % of the peak */
  for (size_t k = 0; k < c.sig.size(); k++)
    if (c.sig[k] >= 0.3 * c.smax) {
      rzz = c.zz[k];
      break;
    }
  PetscInt64      nt, ns;
  PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Uniaxial compression: W/dp = %" PetscInt_FMT ", H/W = %.2f, %" PetscInt_FMT " particles, %s ends, %d rank%s\n", n, (double)(c.H / c.W), N, ends, size, size > 1 ? "s" : ""));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "strain rate %.3g /s; time to the peak %.3g s = %.0f wave transits H/c\n", (double)(2 * c.v / c.H), (double)(c.epsmax * c.H / (2 * c.v)),
                        (double)(c.epsmax * c.H / (2 * c.v) * std::sqrt((m.E / (3 * (1 - 2 * m.nu)) + 4.0 / 3 * m.E / (2 * (1 + m.nu))) / m.rho0) / c.H)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "fits of %d points between %.0f %% and %.0f %% of the peak stress; plane-strain modulus E/(1 - nu^2) = %.4g GPa (E = %.4g GPa)\n", (int)np, (double)(100 * flo), (double)(100 * fhi), (double)(Eps / 1e9), (double)(m.E / 1e9)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "apparent modulus from the platen displacement %.4g GPa: %+.2f %% (information: includes the O(h/H) compliance of the bonded ends)\n", (double)(Eapp / 1e9), (double)(100 * errP)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "apparent modulus from the gauge rows at y = +-H/4 %.4g GPa: error %+.2f %% (aim %.0f %%: %s; tolerance %.0f %%): %s\n", (double)(Egauge / 1e9), (double)(100 * errE), (double)(100 * aimE), PetscAbsReal(errE) <= aimE ? "met" : "aim not met", (double)(100 * tolE), PetscAbsReal(errE) <= tolE ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "UCS (peak stress) %.4g MPa at strain %.3e vs Mohr-Coulomb 2 c cos(phi)/(1 - sin(phi)) = %.4g MPa: %+.1f %% (tolerance %.0f %%): %s\n", (double)(c.smax / 1e6), (double)c.epsmax, (double)(ucs_mc / 1e6), (double)(100 * errU), (double)(100 * tolU), PetscAbsReal(errU) <= tolU ? "PASS" : "FAIL"));
  PetscBool smooth;
  PetscCall(PetscStrcmp(ends, "smooth", &smooth));
  if (smooth) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "out-of-plane stress of the core at 30 %% of the peak: sigma_zz/sigma_yy = %.4f vs nu = %.4g (plane strain): error %+.2f %% (tolerance 3 %%): %s\n", (double)rzz, (double)m.nu, (double)(100 * (rzz / m.nu - 1)), PetscAbsReal(rzz / m.nu - 1) <= 0.03 ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "failures at the end: %lld tensile, %lld shear; the run %s\n", (long long)nt, (long long)ns, c.stop ? "went past the peak (stress below half of it)" : "ended before the stress fell to half the peak"));
  if (!none) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "stress-strain curve written to %s\n", csv));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e err_platen=%.6e ucs_err=%.6e E=%.6e ucs=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)PetscAbsReal(errE), (double)errP, (double)errU, (double)Egauge, (double)c.smax, N, steps, (double)(w1 - w0)));
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
