static const char help[] = "Hydraulic fracturing of a rock sample with two water-filled flaws under uniaxial compression (scene hydrofrac,\n"
                           "the paper's §3 case, PHYSICS.md §8.1).  Prints the particle counts, the apparent modulus (fit of the\n"
                           "stress-strain curve between 10 and 50 percent of the peak), the UCS at the flaw pressure P, the tensile and shear\n"
                           "crack counts, and checks what must hold: finite state, water mass conserved, no water inside intact rock,\n"
                           "the sample failed (peak reached and passed).\n"
                           "Options: -rift_hydrofrac_* (scene; -rift_hydrofrac_pressure P in Pa), -hf_csv FILE (t, strain, stress;\n"
                           "  default hydrofrac_stress_strain.csv, 'none' to skip), -hf_cracks_csv FILE (t, tensile, shear, mean water\n"
                           "  pressure; default hydrofrac_cracks.csv, 'none' to skip), -hf_fit_lo/-hf_fit_hi (0.1, 0.5 of the peak),\n"
                           "  -hf_inside 0.5 (bound in dp for water too close to intact rock), -hf_check_interval 50 (steps),\n"
                           "  -hf_study: run P = 0, 4 and 8 MPa in turn (or the list -hf_study_pressures p1,p2,...) and tabulate the UCS.\n"
                           "  With -rift_output_dir DIR the final state is written there (plot with share/rift/plot_particles.py).\n";

#include <rift.h>
#include <cmath>
#include <cstring>
#include <vector>
#include <string>
#include <cstdio>

typedef struct {
  PetscReal                W, H, v, smax, epsmax, dp, inside;
  PetscInt                 stop, every, nwater0, nclose_max, nonfinite;
  PetscReal                mwater0, dmin_min, pw0, pwpeak;
  std::vector<PetscReal>   eps, sig;
  FILE                    *csv, *ccsv;
} Ctx;

/* the checks of the state: non-finite values, water count and mass, water too close to intact rock.
   Water positions are gathered on every rank (the flaws hold a few hundred particles at most); each rank
   finds the nearest intact rock it owns, then a min over ranks. */
static PetscErrorCode Checks(Rift rift, Ctx *c, PetscInt *nwater, PetscReal *mwater, PetscInt *nclose, PetscReal *dmin, PetscInt *nonfinite, PetscReal *pmean)
{
  PetscInt          n, bs, xo, N;
  const PetscReal  *x, *m, *P;
  const PetscInt   *ph;
  PetscMPIInt       size;
  std::vector<PetscInt> dmg;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  dmg.resize(n);
  PetscCall(RiftRockGetDamage(rift, dmg.data()));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &m));
  {
    PetscBool water;
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &water));
    if (water) PetscCall(RiftGetPressures(rift, &P));
    else P = NULL; /* -rift_hydrofrac_dry */
  }
  PetscCall(RiftGetState(rift, &x));
  std::vector<PetscReal> wl;
  PetscReal              lsum[3] = {0, 0, 0}, gsum[3];
  PetscInt               nf = 0;
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt k = 0; k < bs; k++)
      if (!std::isfinite(x[(size_t)i * bs + k])) nf++;
    if (ph[i] == RIFT_PHASE_WATER) {
      wl.push_back(x[(size_t)i * bs + xo]), wl.push_back(x[(size_t)i * bs + xo + 1]);
      lsum[0] += 1, lsum[1] += m[i], lsum[2] += P ? P[i] : 0;
    }
  }
  PetscCallMPI(MPI_Allreduce(lsum, gsum, 3, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&nf, nonfinite, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  *nwater = (PetscInt)gsum[0], *mwater = gsum[1], *pmean = gsum[0] > 0 ? gsum[2] / gsum[0] : 0;
  /* gather the water positions */
  std::vector<PetscMPIInt> cnt(size), dsp(size);
  PetscMPIInt              mine = (PetscMPIInt)wl.size();
  PetscCallMPI(MPI_Allgather(&mine, 1, MPI_INT, cnt.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  N = 0;
  for (PetscMPIInt r = 0; r < size; r++) dsp[r] = (PetscMPIInt)N, N += cnt[r];
  std::vector<PetscReal> wx((size_t)N), dl((size_t)N / 2, PETSC_MAX_REAL), dg((size_t)N / 2);
  PetscCallMPI(MPI_Allgatherv(wl.data(), mine, MPIU_REAL, wx.data(), cnt.data(), dsp.data(), MPIU_REAL, PETSC_COMM_WORLD));
  for (PetscInt i = 0; i < n; i++) {
    if (dmg[i] != 1) continue; /* intact rock (sample and platens) */
    const PetscReal xi = x[(size_t)i * bs + xo], yi = x[(size_t)i * bs + xo + 1];
    for (PetscInt a = 0; a < N / 2; a++) {
      const PetscReal dx = wx[2 * a] - xi, dy = wx[2 * a + 1] - yi, d2 = dx * dx + dy * dy;
      if (d2 < dl[a]) dl[a] = d2;
    }
  }
  PetscCall(RiftRestoreState(rift, &x));
  if (N) PetscCallMPI(MPI_Allreduce(dl.data(), dg.data(), (PetscMPIInt)(N / 2), MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
  *nclose = 0, *dmin = PETSC_MAX_REAL;
  for (PetscInt a = 0; a < N / 2; a++) {
    const PetscReal d = std::sqrt(dg[a]) / c->dp;
    if (d < c->inside) (*nclose)++;
    *dmin = PetscMin(*dmin, d);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode HFMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Ctx      *c = (Ctx *)ctx;
  PetscReal f1[2], f2[2];

  PetscFunctionBegin;
  PetscCall(RiftRockGetReaction(rift, 1, f1));
  PetscCall(RiftRockGetReaction(rift, 2, f2));
  const PetscReal s = 0.5 * (f1[1] - f2[1]) / c->W, e = 2 * c->v * t / c->H; /* compression positive */
  c->eps.push_back(e), c->sig.push_back(s);
  if (c->csv) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->csv, "%.6e,%.6e,%.6e\n", (double)t, (double)e, (double)s));
  if (s > c->smax) c->smax = s, c->epsmax = e;
  if (step % c->every == 0 || c->stop) {
    PetscInt   nw, ncl, nf;
    PetscReal  mw, dmin, pm;
    PetscInt64 nt, ns;
    PetscCall(Checks(rift, c, &nw, &mw, &ncl, &dmin, &nf, &pm));
    PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
    if (step == 0) c->nwater0 = nw, c->mwater0 = mw, c->pw0 = pm;
    c->nclose_max = PetscMax(c->nclose_max, ncl);
    c->dmin_min   = PetscMin(c->dmin_min, dmin);
    c->nonfinite += nf;
    if (s >= c->smax) c->pwpeak = pm;
    if (c->ccsv) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->ccsv, "%.6e,%lld,%lld,%.6e,%.6e,%.4f,%" PetscInt_FMT "\n", (double)t, (long long)nt, (long long)ns, (double)pm, (double)s, (double)dmin, ncl));
    PetscCheck(nf == 0, PETSC_COMM_WORLD, PETSC_ERR_FP, "Non-finite state values (%" PetscInt_FMT ") at step %" PetscInt_FMT, nf, step);
  }
  if (!c->stop && c->smax > 0 && s < 0.5 * c->smax) { /* past the peak: stop after the next step */
    c->stop = 1;
    PetscCall(RiftStop(rift));
  }
  PetscFunctionReturn(0);
}

typedef struct {
  PetscReal P, E, ucs, epsmax, wall, pw0, pwpeak;
  PetscInt  nrock, nwater, steps, failed;
  PetscInt64 nt, ns;
  PetscBool ok;
} Result;

static PetscErrorCode RunOne(PetscReal Pset, PetscBool setP, const char csv[], const char ccsv[], Result *res)
{
  Rift             rift;
  Ctx              c;
  PetscReal        flo = 0.1, fhi = 0.5, t, dp, h, rho0, c0;
  PetscInt         steps, N;
  PetscLogDouble   w0, w1;
  PetscMPIInt      size;
  RiftRockMaterial m;
  PetscBool        none;
  char             buf[64];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  if (setP) {
    PetscCall(PetscSNPrintf(buf, sizeof(buf), "%.17g", (double)Pset));
    PetscCall(PetscOptionsSetValue(NULL, "-rift_hydrofrac_pressure", buf));
  }
  c.W = 0.0762, c.H = 0.1524, c.v = 0.5, c.smax = -PETSC_MAX_REAL, c.epsmax = 0, c.stop = 0, c.csv = c.ccsv = NULL, c.inside = 0.5, c.every = 50;
  c.nwater0 = 0, c.nclose_max = 0, c.nonfinite = 0, c.mwater0 = 0, c.dmin_min = PETSC_MAX_REAL, c.pw0 = 0, c.pwpeak = 0;
  PetscReal P = 4e6;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_fit_lo", &flo, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_fit_hi", &fhi, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_inside", &c.inside, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-hf_check_interval", &c.every, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_width", &c.W, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_height", &c.H, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_speed", &c.v, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_pressure", &P, NULL));
  PetscCheck(flo >= 0 && fhi > flo && fhi <= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "Fit window [%g, %g] of the peak stress must satisfy 0 <= lo < hi <= 1 (-hf_fit_lo, -hf_fit_hi)", (double)flo, (double)fhi);
  PetscCheck(c.every >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_check_interval %" PetscInt_FMT " must be positive", c.every);
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEHYDROFRAC));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftWaterGetReference(rift, &rho0, &c0)); /* 0 without water (-rift_hydrofrac_dry) */
  c.dp = dp;
  c.W  = std::floor(c.W / dp + 0.5) * dp; /* the lattice sample the scene built */
  c.H  = std::floor(c.H / dp + 1e-9) * dp;
  { /* particle counts by phase */
    PetscInt        n, l[2] = {0, 0};
    const PetscInt *ph;
    PetscCall(RiftGetLocalSize(rift, &n));
    PetscCall(RiftGetPhases(rift, &ph));
    for (PetscInt i = 0; i < n; i++) l[ph[i] == RIFT_PHASE_WATER ? 1 : 0]++;
    PetscCallMPI(MPI_Allreduce(l, &res->nrock, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(l + 1, &res->nwater, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  }
  PetscCall(PetscStrcmp(csv, "none", &none));
  if (!none) PetscCall(RiftCSVOpen(PETSC_COMM_WORLD, csv, "t,strain_platens,stress_Pa", &c.csv));
  PetscCall(PetscStrcmp(ccsv, "none", &none));
  if (!none) PetscCall(RiftCSVOpen(PETSC_COMM_WORLD, ccsv, "t,tensile,shear,mean_water_pressure_Pa,stress_Pa,min_water_rock_distance_dp,water_closer_than_bound", &c.ccsv));
  PetscCall(RiftMonitorSet(rift, HFMonitor, &c, NULL));
  if (res->nwater) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Hydraulic fracturing: sample %.1f x %.1f mm, dp %.3g mm, h/dp %.4g, flaw pressure P = %.4g MPa, %d rank%s\n", (double)(1e3 * c.W), (double)(1e3 * c.H), (double)(1e3 * dp), (double)(h / dp), (double)(P / 1e6), size, size > 1 ? "s" : ""));
  else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Hydraulic fracturing reference: sample %.1f x %.1f mm, dp %.3g mm, h/dp %.4g, DRY flaws (-rift_hydrofrac_dry), %d rank%s\n", (double)(1e3 * c.W), (double)(1e3 * c.H), (double)(1e3 * dp), (double)(h / dp), size, size > 1 ? "s" : ""));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particles: %" PetscInt_FMT " rock (sample and platens), %" PetscInt_FMT " water (flaws)\n", res->nrock, res->nwater));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "rock: E %.4g GPa, nu %.3g, c %.4g MPa, R_t %.4g MPa, phi %.4g deg; water c0 %.4g m/s (c0^2 rho0 / P = %.4g)\n", (double)(m.E / 1e9), (double)m.nu, (double)(m.cohesion / 1e6), (double)(m.tensile / 1e6), (double)m.friction, (double)c0,
                        (double)(P > 0 ? c0 * c0 * rho0 / P : 0)));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  /* final checks */
  PetscInt  nw, ncl, nf;
  PetscReal mw, dmin, pm;
  PetscCall(Checks(rift, &c, &nw, &mw, &ncl, &dmin, &nf, &pm));
  c.nclose_max = PetscMax(c.nclose_max, ncl), c.dmin_min = PetscMin(c.dmin_min, dmin), c.nonfinite += nf;
  if (c.csv) fclose(c.csv);
  if (c.ccsv) fclose(c.ccsv);
  {
    PetscBool out;
    char      dir[PETSC_MAX_PATH_LEN];
    PetscCall(PetscOptionsGetString(NULL, NULL, "-rift_output_dir", dir, sizeof(dir), &out));
    if (out) PetscCall(RiftWriteOutput(rift));
  }

  /* least-squares line through the rising part of the curve with flo smax <= stress <= fhi smax */
  PetscReal Sx = 0, Sy = 0, Sxx = 0, Sxy = 0, np = 0;
  for (size_t k = 0; k < c.eps.size(); k++) {
    if (c.eps[k] > c.epsmax) break;
    if (c.sig[k] < flo * c.smax || c.sig[k] > fhi * c.smax) continue;
    Sx += c.eps[k], Sy += c.sig[k], Sxx += c.eps[k] * c.eps[k], Sxy += c.eps[k] * c.sig[k], np += 1;
  }
  const PetscReal Eapp = np >= 2 ? (np * Sxy - Sx * Sy) / (np * Sxx - Sx * Sx) : 0;
  PetscCall(RiftRockGetCrackCounts(rift, &res->nt, &res->ns));
  const PetscBool okf = (PetscBool)(c.nonfinite == 0), okn = (PetscBool)(nw == c.nwater0 && nw == res->nwater), okm = (PetscBool)(PetscAbsReal(mw - c.mwater0) <= 1e-12 * c.mwater0);
  const PetscBool oki = (PetscBool)(c.nclose_max == 0), okp = (PetscBool)(c.stop != 0);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "fit of %d points between %.0f %% and %.0f %% of the peak stress: apparent modulus (platen displacement) %.4g GPa (paper 6.12 GPa; E/(1 - nu^2) = %.4g GPa)\n", (int)np, (double)(100 * flo), (double)(100 * fhi), (double)(Eapp / 1e9), (double)(m.E / (1 - m.nu * m.nu) / 1e9)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "UCS (peak stress) at P = %.4g MPa: %.4g MPa at strain %.3e (paper at P = 4 MPa: 17.6 MPa)\n", (double)(P / 1e6), (double)(c.smax / 1e6), (double)c.epsmax));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "cracks at the end: %lld tensile, %lld shear\n", (long long)res->nt, (long long)res->ns));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mean water pressure: %.4g MPa at the start, %.4g MPa at the peak stress (information)\n", (double)(c.pw0 / 1e6), (double)(c.pwpeak / 1e6)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: no non-finite state value: %s\n", okf ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water particles %" PetscInt_FMT " at the start, %" PetscInt_FMT " at the end: %s\n", c.nwater0, nw, okn ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water mass %.6e kg/m at the start, %.6e kg/m at the end: %s\n", (double)c.mwater0, (double)mw, okm ? "PASS" : "FAIL"));
  if (c.nwater0) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water particles closer than %.2g dp to intact rock (every %" PetscInt_FMT " steps and at the end): at most %" PetscInt_FMT "; smallest distance %.3f dp: %s\n", (double)c.inside, c.every, c.nclose_max, (double)c.dmin_min, oki ? "PASS" : "FAIL"));
  else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: no water (dry flaws)\n"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: the sample failed (peak reached, stress fell below half of it): %s\n", okp ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT P=%.6e E=%.6e ucs=%.6e tensile=%lld shear=%lld rock=%" PetscInt_FMT " water=%" PetscInt_FMT " steps=%" PetscInt_FMT " t=%.6e wall=%.3f\n", (double)P, (double)Eapp, (double)c.smax, (long long)res->nt, (long long)res->ns, res->nrock, res->nwater, steps, (double)t, (double)(w1 - w0)));
  res->P = P, res->E = Eapp, res->ucs = c.smax, res->epsmax = c.epsmax, res->wall = w1 - w0, res->steps = steps, res->pw0 = c.pw0, res->pwpeak = c.pwpeak;
  res->ok = (PetscBool)(okf && okn && okm && oki && okp);
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  char      csv[PETSC_MAX_PATH_LEN] = "hydrofrac_stress_strain.csv", ccsv[PETSC_MAX_PATH_LEN] = "hydrofrac_cracks.csv";
  PetscBool study = PETSC_FALSE;
  PetscReal plist[16] = {0, 4e6, 8e6};
  PetscInt  np = 3;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-hf_csv", csv, sizeof(csv), NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-hf_cracks_csv", ccsv, sizeof(ccsv), NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_study", &study, NULL));
  {
    PetscInt  nmax = 16;
    PetscBool set;
    PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-hf_study_pressures", plist, &nmax, &set));
    if (set) np = nmax, study = PETSC_TRUE;
  }
  if (!study) {
    Result r;
    PetscCall(RunOne(0, PETSC_FALSE, csv, ccsv, &r));
  } else {
    std::vector<Result> rs((size_t)np);
    for (PetscInt k = 0; k < np; k++) {
      char a[PETSC_MAX_PATH_LEN], b[PETSC_MAX_PATH_LEN];
      PetscBool na, nb;
      PetscCall(PetscStrcmp(csv, "none", &na));
      PetscCall(PetscStrcmp(ccsv, "none", &nb));
      /* FILE.csv -> FILE_P<MPa>.csv */
      std::string sa(csv), sb(ccsv);
      if (sa.size() > 4 && sa.compare(sa.size() - 4, 4, ".csv") == 0) sa.resize(sa.size() - 4);
      if (sb.size() > 4 && sb.compare(sb.size() - 4, 4, ".csv") == 0) sb.resize(sb.size() - 4);
      std::snprintf(a, sizeof(a), "%s_P%g.csv", sa.c_str(), (double)(plist[k] / 1e6));
      std::snprintf(b, sizeof(b), "%s_P%g.csv", sb.c_str(), (double)(plist[k] / 1e6));
      PetscCall(RunOne(plist[k], PETSC_TRUE, na ? "none" : a, nb ? "none" : b, &rs[k]));
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "study: P (MPa), UCS (MPa), apparent E (GPa), tensile, shear cracks, wall (s), checks\n"));
    for (PetscInt k = 0; k < np; k++)
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  %6.3g  %8.4g  %8.4g  %6lld  %6lld  %8.1f  %s\n", (double)(rs[k].P / 1e6), (double)(rs[k].ucs / 1e6), (double)(rs[k].E / 1e9), (long long)rs[k].nt, (long long)rs[k].ns, (double)rs[k].wall, rs[k].ok ? "PASS" : "FAIL"));
    if (np >= 2) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "study: UCS drop from P = %.3g to %.3g MPa: %.4g MPa (paper from 0 to 8 MPa: 6.5 MPa)\n", (double)(rs[0].P / 1e6), (double)(rs[np - 1].P / 1e6), (double)((rs[0].ucs - rs[np - 1].ucs) / 1e6)));
  }
  PetscCall(PetscFinalize());
  return 0;
}
