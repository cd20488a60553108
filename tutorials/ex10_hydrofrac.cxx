static const char help[] = "Hydraulic fracturing of a rock sample with two water-filled flaws under uniaxial compression (scene hydrofrac,\n"
                           "the paper's §3 case, docs/physics.md §8.1).  Prints the particle counts, the apparent modulus (fit of the\n"
                           "stress-strain curve between 10 and 50 percent of the peak), the UCS at the flaw pressure P, the tensile and shear\n"
                           "crack counts, and checks what must hold: finite state, water mass conserved, no water inside intact rock,\n"
                           "the sample failed (peak reached and passed).\n"
                           "Options: -rift_hydrofrac_* (scene; -rift_hydrofrac_pressure P in Pa), -hf_csv FILE (t, strain, stress;\n"
                           "  default hydrofrac_stress_strain.csv, 'none' to skip), -hf_cracks_csv FILE (t, tensile, shear, mean water\n"
                           "  pressure; default hydrofrac_cracks.csv, 'none' to skip), -hf_fit_lo/-hf_fit_hi (0.1, 0.5 of the peak),\n"
                           "  -hf_inside 0.5 (bound in dp for water too close to intact rock), -hf_check_interval 50 (steps),\n"
                           "  -rift_contact_slots defaults to 16 in this scene (RiftContactSetSlots: the crushed zone needs more than 12),\n"
                           "  -hf_stop_fraction 0.5 (stop once the stress has fallen below this fraction of the peak; 0: run to the final\n"
                           "  time, e.g. -ts_max_time, past failure), -hf_study: run P = 0, 4 and 8 MPa in turn (or the list\n"
                           "  -hf_study_pressures p1,p2,... in Pa) and tabulate the UCS.\n"
                           "  With -rift_output_dir DIR the final state is written there (plots: share/rift/hydrofrac_study.py plot DIR).\n"
                           "Flaw pressure (docs/flaws.md): by default the scene pressurises the flaws before the loading (-rift_hydrofrac_prestage 1:\n"
                           "  platens still, pump on, relaxed with damping; -rift_relax_* as in docs/starts.md), then the flaws are\n"
                           "  -rift_hydrofrac_flaw sealed (default) or hold (the pump).  Check: the mean flaw-water pressure averaged over the\n"
                           "  first -hf_p0_window 1e-5 s of the loading lies within -hf_p0_tol 0.05 of P.  -rift_hydrofrac_jitter j (dp) and\n"
                           "  -rift_hydrofrac_seed s: a jittered lattice (ensembles: share/rift/hydrofrac_ensemble.py).\n"
                           "Calibration (-hf_calibrate; PETSc TAO, derivative-free least squares, TAOPOUNDERS by default, -tao_type nm\n"
                           "  -tao_nm_lamda 0.1 works too): finds the particle cohesion c and tensile strength R_t (and E with -hf_calibrate_E) for which the\n"
                           "  apparent E and the UCS at the flaw pressure of the run hit -hf_calibrate_E_target (6.12e9 Pa) and\n"
                           "  -hf_calibrate_ucs_target (17.6e6 Pa); every evaluation is one run as above (RiftCreate ... RiftDestroy with\n"
                           "  RiftRockSetMaterial).  -hf_calibrate_tie: c and R_t scale together (R_t/c of the start; one strength unknown),\n"
                           "  -hf_calibrate_start c,R_t[,E] (Pa; default the scene's material), -hf_calibrate_rtol 0.005 (stop when both\n"
                           "  relative errors are below), -hf_calibrate_max_evals 30, -hf_calibrate_bounds 0.2,5 (of the start value),\n"
                           "  -hf_calibrate_monitor (one line per evaluation), -hf_calibrate_csv FILE (the evaluations),\n"
                           "  -hf_calibrate_ensemble N: every evaluation (and the truth) is the mean E_app and UCS of N runs with the lattice\n"
                           "  jitter -hf_calibrate_ensemble_jitter (0.01 dp) and seeds 1..N (default 1: one run on the regular lattice),\n"
                           "  -hf_calibrate_truth c,R_t[,E]: self-test: the targets are the run's own E and UCS at this material and the\n"
                           "  calibration must recover it within -hf_calibrate_recover_tol (0.02), -hf_calibrate_then_study: then run\n"
                           "  -hf_study (P = 0, 4, 8 MPa) with the calibrated material.\n";

#include <rift.h>
#include "tutorial.h"
#include <petsctao.h>
#include <cmath>
#include <cstring>
#include <vector>
#include <string>
#include <cstdio>

typedef struct {
  PetscReal                W, H, v, smax, epsmax, dp, inside, stopfrac;
  PetscInt                 stop, fell, every, nwater0, nclose_max, nonfinite;
  PetscReal                mwater0, dmin_min, pw0, pwpeak;
  PetscReal                pwin, pwsum; /* the start window of the loading (s) and the sum of the mean water pressure over its steps */
  PetscInt                 pwn;         /* its steps */
  PetscBool                water;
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

/* the mean pressure of the flaw water (collective) */
static PetscErrorCode MeanWaterPressure(Rift rift, PetscReal *pm)
{
  PetscInt        n;
  const PetscInt *ph;
  const PetscReal *P;
  PetscReal       l[2] = {0, 0}, g[2];

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetPressures(rift, &P));
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_WATER) l[0] += 1, l[1] += P[i];
  PetscCallMPI(MPI_Allreduce(l, g, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  *pm = g[0] > 0 ? g[1] / g[0] : 0;
  PetscFunctionReturn(0);
}

static PetscErrorCode HFMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Ctx      *c = (Ctx *)ctx;
  PetscReal f1[2], f2[2];

  PetscFunctionBegin;
  if (c->water && t <= c->pwin * (1 + 1e-9)) { /* the flaw pressure as the loading starts: every step of the window */
    PetscReal pm;
    PetscCall(MeanWaterPressure(rift, &pm));
    c->pwsum += pm, c->pwn++;
  }
  PetscCall(RiftRockGetReaction(rift, 1, f1));
  PetscCall(RiftRockGetReaction(rift, 2, f2));
  const PetscReal s = 0.5 * (f1[1] - f2[1]) / c->W, e = 2 * c->v * t / c->H; /* compression positive */
  c->eps.push_back(e), c->sig.push_back(s);
  if (c->csv) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->csv, "%.6e,%.6e,%.6e\n", (double)t, (double)e, (double)s));
  if (s > c->smax) c->smax = s, c->epsmax = e;
  const PetscBool stopnow = (PetscBool)(!c->stop && c->stopfrac > 0 && c->smax > 0 && s < c->stopfrac * c->smax);
  if (step % c->every == 0 || stopnow) {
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
  if (c->smax > 0 && s < 0.5 * c->smax) c->fell = 1; /* past the peak */
  if (stopnow) { /* stop after the next step */
    c->stop = 1;
    PetscCall(RiftStop(rift));
  }
  PetscFunctionReturn(0);
}

typedef struct {
  PetscReal        P, E, ucs, epsmax, wall, pw0, pwpeak, pwstart, tpre; /* pwstart: mean water pressure over the start window; tpre: pre-stage length (s) */
  PetscInt         nrock, nwater, steps;
  PetscInt64       nt, ns;
  PetscBool        ok;
  RiftRockMaterial m; /* the material of the run */
} Result;

/* One run of the scene: the stress-strain curve, the apparent modulus (least-squares line through the rising
   part between flo and fhi of the peak), the UCS (peak stress), crack counts and the checks.  mat (if not NULL)
   is set with RiftRockSetMaterial() before RiftSetUp(), after adding the rock module (the scene keeps it; -rift_rock_*
   options still apply).
   quiet: no report (calibration evaluations). */
static PetscErrorCode RunOne(PetscReal Pset, PetscBool setP, const char csv[], const char ccsv[], const RiftRockMaterial *mat, PetscBool quiet, Result *res)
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
  c.W = 0.0762, c.H = 0.1524, c.v = 0.5, c.smax = -PETSC_MAX_REAL, c.epsmax = 0, c.stop = 0, c.fell = 0, c.csv = c.ccsv = NULL, c.inside = 0.5, c.every = 50, c.stopfrac = 0.5;
  c.nwater0 = 0, c.nclose_max = 0, c.nonfinite = 0, c.mwater0 = 0, c.dmin_min = PETSC_MAX_REAL, c.pw0 = 0, c.pwpeak = 0;
  c.pwin = 1e-5, c.pwsum = 0, c.pwn = 0;
  PetscReal P = 4e6, ptol = 0.05;
  PetscInt  flaw = 0;
  PetscBool hold = PETSC_FALSE, set;
  {
    const char *const flaws[] = {"sealed", "hold"};
    PetscCall(PetscOptionsGetEList(NULL, NULL, "-rift_hydrofrac_flaw", flaws, 2, &flaw, NULL));
    PetscCall(PetscOptionsGetBool(NULL, NULL, "-rift_hydrofrac_hold_pressure", &hold, &set));
    if (set) flaw = hold ? 1 : 0; /* the scene checks that the two agree */
  }
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_p0_window", &c.pwin, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_p0_tol", &ptol, NULL));
  PetscCheck(c.pwin > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_p0_window %g must be positive (s of loading over which the flaw pressure at the start is averaged)", (double)c.pwin);
  PetscCheck(ptol > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_p0_tol %g must be positive (relative)", (double)ptol);
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_fit_lo", &flo, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_fit_hi", &fhi, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_inside", &c.inside, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-hf_check_interval", &c.every, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_stop_fraction", &c.stopfrac, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_width", &c.W, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_height", &c.H, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_speed", &c.v, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_pressure", &P, NULL));
  PetscCheck(flo >= 0 && fhi > flo && fhi <= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "Fit window [%g, %g] of the peak stress must satisfy 0 <= lo < hi <= 1 (-hf_fit_lo, -hf_fit_hi)", (double)flo, (double)fhi);
  PetscCheck(c.every >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_check_interval %" PetscInt_FMT " must be positive", c.every);
  PetscCheck(c.stopfrac >= 0 && c.stopfrac < 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_stop_fraction %g must lie in [0, 1) (0: no stop at failure, run to the final time)", (double)c.stopfrac);
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEHYDROFRAC));
  PetscCall(RiftSetFromOptions(rift));
  if (mat) { /* the program's material beats the scene's default: the rock module first, then its setter */
    PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
    PetscCall(RiftRockSetMaterial(rift, mat));
  }
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftWaterGetReference(rift, &rho0, &c0)); /* 0 without water (-rift_hydrofrac_dry) */
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &c.water));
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
  if (!quiet) {
    if (res->nwater) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Hydraulic fracturing: sample %.1f x %.1f mm, dp %.3g mm, h/dp %.4g, flaw pressure P = %.4g MPa, %d rank%s\n", (double)(1e3 * c.W), (double)(1e3 * c.H), (double)(1e3 * dp), (double)(h / dp), (double)(P / 1e6), size, size > 1 ? "s" : ""));
    else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Hydraulic fracturing reference: sample %.1f x %.1f mm, dp %.3g mm, h/dp %.4g, DRY flaws (-rift_hydrofrac_dry), %d rank%s\n", (double)(1e3 * c.W), (double)(1e3 * c.H), (double)(1e3 * dp), (double)(h / dp), size, size > 1 ? "s" : ""));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particles: %" PetscInt_FMT " rock (sample and platens), %" PetscInt_FMT " water (flaws)\n", res->nrock, res->nwater));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "rock: E %.4g GPa, nu %.3g, c %.4g MPa, R_t %.4g MPa, phi %.4g deg; water c0 %.4g m/s (c0^2 rho0 / P = %.4g)\n", (double)(m.E / 1e9), (double)m.nu, (double)(m.cohesion / 1e6), (double)(m.tensile / 1e6), (double)m.friction, (double)c0,
                          (double)(P > 0 ? c0 * c0 * rho0 / P : 0)));
  }
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  PetscBool pdone, ploaded;
  PetscReal tpre, vpre;
  PetscInt  spre;
  PetscCall(RiftGetRelaxation(rift, &pdone, &ploaded, &tpre, &spre, &vpre, NULL));
  const PetscReal pstart = c.pwn ? c.pwsum / c.pwn : 0;
  const PetscBool okp0   = (PetscBool)(!c.water || P <= 0 || PetscAbsReal(pstart / P - 1) <= ptol); /* the flaws at P as the loading starts */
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
  const PetscBool oki = (PetscBool)(c.nclose_max == 0), okp = (PetscBool)(c.fell != 0);
  if (!quiet) {
    if (pdone) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "pressurised start (the flaws at P, the platens still, relaxed with damping): %.4g ms in %" PetscInt_FMT " steps, largest rock speed at its end %.2g m/s; flaws %s during the loading\n", (double)(1e3 * tpre), spre, (double)vpre, flaw ? "held at P (pump)" : "sealed"));
    else if (ploaded) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "pressurised start read from -rift_relax_file; flaws %s during the loading\n", flaw ? "held at P (pump)" : "sealed"));
    else if (c.water) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sudden start (the water at P at t = 0 in unstressed rock); flaws %s during the loading\n", flaw ? "held at P (pump)" : "sealed"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "fit of %d points between %.0f %% and %.0f %% of the peak stress: apparent modulus (platen displacement) %.4g GPa (paper 6.12 GPa; E/(1 - nu^2) = %.4g GPa)\n", (int)np, (double)(100 * flo), (double)(100 * fhi), (double)(Eapp / 1e9), (double)(m.E / (1 - m.nu * m.nu) / 1e9)));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "UCS (peak stress) at P = %.4g MPa: %.4g MPa at strain %.3e (paper at P = 4 MPa: 17.6 MPa)\n", (double)(P / 1e6), (double)(c.smax / 1e6), (double)c.epsmax));
    if (c.stopfrac == 0) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "ran past failure to t = %.4g ms, strain %.3e (%.3g times the strain at the peak)\n", (double)(1e3 * t), (double)(2 * c.v * t / c.H), (double)(c.epsmax > 0 ? 2 * c.v * t / c.H / c.epsmax : 0)));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "cracks at the end: %lld tensile, %lld shear\n", (long long)res->nt, (long long)res->ns));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mean water pressure: %.4g MPa at the start, %.4g MPa at the peak stress (information)\n", (double)(c.pw0 / 1e6), (double)(c.pwpeak / 1e6)));
    if (c.water && P > 0) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: mean flaw-water pressure over the first %.3g us of the loading %.4g MPa, P %.4g MPa (within %.3g %%; flaws %s, %s): %s\n", (double)(1e6 * c.pwin), (double)(pstart / 1e6), (double)(P / 1e6), (double)(100 * ptol), flaw ? "held" : "sealed",
                            pdone ? "pressurised start" : (ploaded ? "pressurised start read from -rift_relax_file" : "sudden start"), okp0 ? "PASS" : "FAIL"));
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: no non-finite state value: %s\n", okf ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water particles %" PetscInt_FMT " at the start, %" PetscInt_FMT " at the end: %s\n", c.nwater0, nw, okn ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water mass %.6e kg/m at the start, %.6e kg/m at the end: %s\n", (double)c.mwater0, (double)mw, okm ? "PASS" : "FAIL"));
    if (c.nwater0) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water particles closer than %.2g dp to intact rock (every %" PetscInt_FMT " steps and at the end): at most %" PetscInt_FMT "; smallest distance %.3f dp: %s\n", (double)c.inside, c.every, c.nclose_max, (double)c.dmin_min, oki ? "PASS" : "FAIL"));
    else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: no water (dry flaws)\n"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: the sample failed (peak reached, stress fell below half of it): %s\n", okp ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT P=%.6e E=%.6e ucs=%.6e tensile=%lld shear=%lld rock=%" PetscInt_FMT " water=%" PetscInt_FMT " steps=%" PetscInt_FMT " t=%.6e wall=%.3f c=%.6e Rt=%.6e Emat=%.6e dp=%.6e hdp=%.6e pstart=%.6e tpre=%.6e\n", (double)P, (double)Eapp, (double)c.smax, (long long)res->nt, (long long)res->ns, res->nrock, res->nwater, steps, (double)t, (double)(w1 - w0),
                          (double)m.cohesion, (double)m.tensile, (double)m.E, (double)dp, (double)(h / dp), (double)pstart, (double)tpre));
  }
  res->P = P, res->E = Eapp, res->ucs = c.smax, res->epsmax = c.epsmax, res->wall = w1 - w0, res->steps = steps, res->pw0 = c.pw0, res->pwpeak = c.pwpeak, res->m = m, res->pwstart = pstart, res->tpre = tpre;
  res->ok = (PetscBool)(okf && okn && okm && oki && okp && okp0);
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

/* ---- study: one run per flaw pressure */
static PetscErrorCode Study(PetscInt np, const PetscReal plist[], const char csv[], const char ccsv[], const RiftRockMaterial *mat)
{
  std::vector<Result> rs((size_t)np);
  PetscBool           na, nb;

  PetscFunctionBegin;
  PetscCall(PetscStrcmp(csv, "none", &na));
  PetscCall(PetscStrcmp(ccsv, "none", &nb));
  for (PetscInt k = 0; k < np; k++) {
    char a[PETSC_MAX_PATH_LEN], b[PETSC_MAX_PATH_LEN];
    /* FILE.csv -> FILE_P<MPa>.csv */
    std::string sa(csv), sb(ccsv);
    if (sa.size() > 4 && sa.compare(sa.size() - 4, 4, ".csv") == 0) sa.resize(sa.size() - 4);
    if (sb.size() > 4 && sb.compare(sb.size() - 4, 4, ".csv") == 0) sb.resize(sb.size() - 4);
    std::snprintf(a, sizeof(a), "%s_P%g.csv", sa.c_str(), (double)(plist[k] / 1e6));
    std::snprintf(b, sizeof(b), "%s_P%g.csv", sb.c_str(), (double)(plist[k] / 1e6));
    PetscCall(RunOne(plist[k], PETSC_TRUE, na ? "none" : a, nb ? "none" : b, mat, PETSC_FALSE, &rs[k]));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "study: P (MPa), UCS (MPa), apparent E (GPa), tensile, shear cracks, wall (s), checks\n"));
  for (PetscInt k = 0; k < np; k++)
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  %6.3g  %8.4g  %8.4g  %6lld  %6lld  %8.1f  %s\n", (double)(rs[k].P / 1e6), (double)(rs[k].ucs / 1e6), (double)(rs[k].E / 1e9), (long long)rs[k].nt, (long long)rs[k].ns, (double)rs[k].wall, rs[k].ok ? "PASS" : "FAIL"));
  if (np >= 2) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "study: UCS drop from P = %.3g to %.3g MPa: %.4g MPa (paper from 0 to 8 MPa: 6.5 MPa)\n", (double)(rs[0].P / 1e6), (double)(rs[np - 1].P / 1e6), (double)((rs[0].ucs - rs[np - 1].ucs) / 1e6)));
  PetscFunctionReturn(0);
}

/* ---- calibration with TAO: unknowns x (scaled by the start values, so x0 = 1), residuals the relative errors of
   the apparent E and of the UCS against their targets */
typedef struct {
  PetscReal x[3], Eapp, ucs, r[2], wall;
  PetscBool ok;
} Eval;

typedef struct {
  PetscBool         tie, calE, monitor;
  PetscInt          n, maxevals;
  PetscInt          nens;   /* -hf_calibrate_ensemble: every evaluation is the mean of this many jittered runs (1: one run) */
  PetscReal         jitter; /* their lattice jitter (dp) */
  PetscMPIInt       size;
  RiftRockMaterial  start;
  PetscReal         Et, Ut, rtol, lo, hi; /* targets, stop tolerance, bounds of the scaled unknowns */
  std::vector<Eval> evals;
  PetscInt          best;
  FILE             *csv;
} Calib;

/* the material of the scaled unknowns x: c = c0 x0, R_t = R_t0 x1 (or R_t0 x0 when tied), E = E0 x_last */
static void CalibMaterial(const Calib *cal, const PetscReal x[], RiftRockMaterial *m)
{
  *m          = cal->start;
  m->cohesion = cal->start.cohesion * x[0];
  m->tensile  = cal->start.tensile * (cal->tie ? x[0] : x[1]);
  if (cal->calE) m->E = cal->start.E * x[cal->n - 1];
}

/* one evaluation: the run at material m, or with -hf_calibrate_ensemble N the mean E_app and UCS of N runs with the
   lattice jitter and seeds 1..N (docs/flaws.md: the UCS scatters by 1-2 MPa between seeds); the first run that
   stops with an error ends the evaluation (its code in *ierr) */
static PetscErrorCode CalibRun(const Calib *cal, const RiftRockMaterial *m, Result *res, PetscErrorCode *ierr)
{
  char      buf[64];
  PetscReal E = 0, U = 0, wall = 0;
  PetscBool ok = PETSC_TRUE;

  PetscFunctionBegin;
  *ierr = 0;
  for (PetscInt k = 0; k < cal->nens && !*ierr; k++) {
    if (cal->nens > 1) {
      PetscCall(PetscSNPrintf(buf, sizeof(buf), "%.17g", (double)cal->jitter));
      PetscCall(PetscOptionsSetValue(NULL, "-rift_hydrofrac_jitter", buf));
      PetscCall(PetscSNPrintf(buf, sizeof(buf), "%" PetscInt_FMT, k + 1));
      PetscCall(PetscOptionsSetValue(NULL, "-rift_hydrofrac_seed", buf));
    }
    if (cal->size == 1) { /* a run that stops with an error (e.g. a contact-slot overflow while the broken sample
                             compacts, or a pressurisation above the breakdown pressure) is a failed evaluation, not
                             the end of the calibration; its Rift leaks */
      PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
      *ierr = RunOne(0, PETSC_FALSE, "none", "none", m, PETSC_TRUE, res);
      PetscCall(PetscPopErrorHandler());
    } else PetscCall(RunOne(0, PETSC_FALSE, "none", "none", m, PETSC_TRUE, res));
    if (*ierr) break;
    E += res->E / cal->nens, U += res->ucs / cal->nens, wall += res->wall, ok = (PetscBool)(ok && res->ok);
  }
  if (cal->nens > 1) {
    PetscCall(PetscOptionsClearValue(NULL, "-rift_hydrofrac_jitter"));
    PetscCall(PetscOptionsClearValue(NULL, "-rift_hydrofrac_seed"));
  }
  if (!*ierr) res->E = E, res->ucs = U, res->wall = wall, res->ok = ok;
  PetscFunctionReturn(0);
}

static PetscErrorCode CalibResidual(Tao tao, Vec X, Vec F, void *ctx)
{
  Calib            *cal = (Calib *)ctx;
  const PetscScalar *x;
  PetscScalar       *f;
  RiftRockMaterial  m;
  Result            res;
  Eval              e;
  PetscErrorCode    ierr = 0;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(X, &x));
  for (PetscInt k = 0; k < 3; k++) e.x[k] = k < cal->n ? PetscMin(PetscMax(PetscRealPart(x[k]), cal->lo), cal->hi) : 0; /* -tao_type nm ignores the bounds */
  PetscCall(VecRestoreArrayRead(X, &x));
  CalibMaterial(cal, e.x, &m);
  PetscCall(CalibRun(cal, &m, &res, &ierr));
  if (ierr) {
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  evaluation %2d: c %7.4f MPa, R_t %7.4f MPa, E %6.4f GPa: a run stopped with PETSc error %d; counted as a residual of 1 (100 %%) in both targets\n", (int)cal->evals.size() + 1, (double)(m.cohesion / 1e6), (double)(m.tensile / 1e6), (double)(m.E / 1e9), (int)ierr));
    res.E = 2 * cal->Et, res.ucs = 2 * cal->Ut, res.wall = 0, res.ok = PETSC_FALSE;
  }
  e.Eapp = res.E, e.ucs = res.ucs, e.wall = res.wall, e.ok = res.ok;
  e.r[0] = res.E / cal->Et - 1, e.r[1] = res.ucs / cal->Ut - 1;
  cal->evals.push_back(e);
  const PetscInt k = (PetscInt)cal->evals.size() - 1;
  if (cal->best < 0 || e.r[0] * e.r[0] + e.r[1] * e.r[1] < cal->evals[cal->best].r[0] * cal->evals[cal->best].r[0] + cal->evals[cal->best].r[1] * cal->evals[cal->best].r[1]) cal->best = k;
  PetscCall(VecGetArray(F, &f));
  f[0] = e.r[0], f[1] = e.r[1];
  PetscCall(VecRestoreArray(F, &f));
  if (cal->monitor && !ierr)
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  evaluation %2d: c %7.4f MPa, R_t %7.4f MPa, E %6.4f GPa -> E_app %6.4f GPa (%+6.2f %%), UCS %7.4f MPa (%+6.2f %%), %5.1f s%s\n", (int)k + 1, (double)(m.cohesion / 1e6), (double)(m.tensile / 1e6), (double)(m.E / 1e9), (double)(res.E / 1e9), (double)(100 * e.r[0]), (double)(res.ucs / 1e6), (double)(100 * e.r[1]), (double)res.wall,
                          res.ok ? "" : "  (a check of the run failed)"));
  if (cal->csv) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, cal->csv, "%d,%.9e,%.9e,%.9e,%.9e,%.9e,%.6e,%.6e,%.3f,%d\n", (int)k + 1, (double)m.cohesion, (double)m.tensile, (double)m.E, (double)res.E, (double)res.ucs, (double)e.r[0], (double)e.r[1], (double)res.wall, (int)res.ok));
  PetscFunctionReturn(0);
}

static PetscErrorCode CalibObjective(Tao tao, Vec X, PetscReal *f, void *ctx) /* sum of squares, for -tao_type nm */
{
  Vec F;

  PetscFunctionBegin;
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, 2, &F));
  PetscCall(CalibResidual(tao, X, F, ctx));
  PetscCall(VecDot(F, F, f));
  PetscCall(VecDestroy(&F));
  PetscFunctionReturn(0);
}

/* stop when the best evaluation meets both targets within rtol, or after maxevals evaluations */
static PetscErrorCode CalibConverged(Tao tao, void *ctx)
{
  Calib *cal = (Calib *)ctx;

  PetscFunctionBegin;
  if (cal->best >= 0 && PetscAbsReal(cal->evals[cal->best].r[0]) <= cal->rtol && PetscAbsReal(cal->evals[cal->best].r[1]) <= cal->rtol) PetscCall(TaoSetConvergedReason(tao, TAO_CONVERGED_USER));
  else if ((PetscInt)cal->evals.size() >= cal->maxevals) PetscCall(TaoSetConvergedReason(tao, TAO_DIVERGED_MAXFCN));
  else PetscCall(TaoDefaultConvergenceTest(tao, NULL));
  PetscFunctionReturn(0);
}

/* the scene's material with the -rift_rock_* options, and its spacing (a set-up without a solve) */
static PetscErrorCode SceneMaterial(RiftRockMaterial *m, PetscReal *dp)
{
  Rift      rift;
  PetscReal h;

  PetscFunctionBegin;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEHYDROFRAC));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, m));
  PetscCall(RiftGetSpacing(rift, dp, &h));
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

static PetscErrorCode Calibrate(const char csv[], const char ccsv[])
{
  Calib          cal;
  PetscReal      start[3], truth[3], bounds[2] = {0.2, 5}, rectol = 0.02, P = 4e6, dp;
  PetscInt       nstart = 3, ntruth = 3, nb = 2;
  PetscBool      hasstart, hastruth, setE, setU, then = PETSC_FALSE, flg;
  char           hist[PETSC_MAX_PATH_LEN] = "none";
  Tao            tao;
  Vec            x, f, xl, xu;
  PetscInt       its;
  TaoConvergedReason reason;
  TaoType        type;
  PetscLogDouble w0, w1;
  RiftRockMaterial truthm;
  PetscReal      Etruth = 0, Utruth = 0;

  PetscFunctionBegin;
  PetscCall(PetscTime(&w0));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &cal.size));
  cal.tie = PETSC_FALSE, cal.calE = PETSC_FALSE, cal.monitor = PETSC_TRUE, cal.maxevals = 30, cal.Et = 6.12e9, cal.Ut = 17.6e6, cal.rtol = 0.005, cal.best = -1, cal.csv = NULL;
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_calibrate_tie", &cal.tie, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_calibrate_E", &cal.calE, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_calibrate_monitor", &cal.monitor, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_calibrate_then_study", &then, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-hf_calibrate_max_evals", &cal.maxevals, NULL));
  cal.nens = 1, cal.jitter = 0.01;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-hf_calibrate_ensemble", &cal.nens, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_calibrate_ensemble_jitter", &cal.jitter, NULL));
  PetscCheck(cal.nens >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_ensemble %" PetscInt_FMT " must be at least 1 (runs per evaluation)", cal.nens);
  PetscCheck(cal.nens == 1 || (cal.jitter > 0 && cal.jitter < 0.25), PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_ensemble_jitter %g must lie in (0, 0.25) (dp): the ensemble's runs differ by their jitter", (double)cal.jitter);
  {
    PetscBool js, ss;
    PetscCall(PetscOptionsHasName(NULL, NULL, "-rift_hydrofrac_jitter", &js));
    PetscCall(PetscOptionsHasName(NULL, NULL, "-rift_hydrofrac_seed", &ss));
    PetscCheck(cal.nens == 1 || !(js || ss), PETSC_COMM_WORLD, PETSC_ERR_ARG_INCOMP, "-hf_calibrate_ensemble sets the jitter and the seeds of its runs: give -hf_calibrate_ensemble_jitter instead of -rift_hydrofrac_jitter, and drop -rift_hydrofrac_seed");
  }
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_calibrate_E_target", &cal.Et, &setE));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_calibrate_ucs_target", &cal.Ut, &setU));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_calibrate_rtol", &cal.rtol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hf_calibrate_recover_tol", &rectol, NULL));
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-hf_calibrate_bounds", bounds, &nb, &flg));
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-hf_calibrate_start", start, &nstart, &hasstart));
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-hf_calibrate_truth", truth, &ntruth, &hastruth));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-hf_calibrate_csv", hist, sizeof(hist), NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_hydrofrac_pressure", &P, NULL));
  cal.n = (cal.tie ? 1 : 2) + (cal.calE ? 1 : 0);
  const PetscInt nmat = cal.calE ? 3 : 2;
  PetscCheck(cal.maxevals > cal.n + 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_max_evals %" PetscInt_FMT " leaves no iteration: TAOPOUNDERS needs %" PetscInt_FMT " evaluations for its first model", cal.maxevals, cal.n + 1);
  PetscCheck(cal.Et > 0 && cal.Ut > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_E_target %g and -hf_calibrate_ucs_target %g must be positive (Pa)", (double)cal.Et, (double)cal.Ut);
  PetscCheck(cal.rtol > 0 && rectol > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_rtol %g and -hf_calibrate_recover_tol %g must be positive (relative)", (double)cal.rtol, (double)rectol);
  PetscCheck(!flg || (nb == 2 && bounds[0] > 0 && bounds[0] < 1 && bounds[1] > 1.1), PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_bounds lo,hi: the unknowns stay within [lo, hi] times their start values, 0 < lo < 1 and hi > 1.1 (TAOPOUNDERS' first step is 0.1)");
  PetscCheck(!hasstart || nstart == nmat, PETSC_COMM_WORLD, PETSC_ERR_ARG_SIZ, "-hf_calibrate_start takes %s (Pa), got %" PetscInt_FMT " values", cal.calE ? "c,R_t,E" : "c,R_t", nstart);
  PetscCheck(!hastruth || ntruth == nmat, PETSC_COMM_WORLD, PETSC_ERR_ARG_SIZ, "-hf_calibrate_truth takes %s (Pa), got %" PetscInt_FMT " values", cal.calE ? "c,R_t,E" : "c,R_t", ntruth);
  PetscCheck(!hastruth || !(setE || setU), PETSC_COMM_WORLD, PETSC_ERR_ARG_INCOMP, "-hf_calibrate_truth computes the targets: drop -hf_calibrate_E_target and -hf_calibrate_ucs_target");
  {
    const char *own[3] = {"-rift_rock_cohesion", "-rift_rock_tensile", "-rift_rock_E"};
    char        dir[PETSC_MAX_PATH_LEN];
    for (PetscInt k = 0; k < nmat; k++) {
      PetscCall(PetscOptionsHasName(NULL, NULL, own[k], &flg));
      PetscCheck(!flg, PETSC_COMM_WORLD, PETSC_ERR_ARG_INCOMP, "With -hf_calibrate, %s is an unknown that each evaluation sets with RiftRockSetMaterial(); the option would override it: give the starting point with -hf_calibrate_start %s (Pa) instead", own[k], cal.calE ? "c,R_t,E" : "c,R_t");
    }
    PetscCall(PetscOptionsGetString(NULL, NULL, "-rift_output_dir", dir, sizeof(dir), &flg));
    PetscCheck(!flg, PETSC_COMM_WORLD, PETSC_ERR_ARG_INCOMP, "-rift_output_dir with -hf_calibrate: every evaluation would overwrite the output; run ex10 once with the calibrated material (-rift_rock_cohesion, -rift_rock_tensile, -rift_rock_E) to write it");
  }
  cal.lo = bounds[0], cal.hi = bounds[1];
  PetscCall(SceneMaterial(&cal.start, &dp));
  if (hasstart) {
    cal.start.cohesion = start[0], cal.start.tensile = start[1];
    if (cal.calE) cal.start.E = start[2];
  }
  PetscCheck(cal.start.cohesion > 0 && cal.start.tensile > 0 && cal.start.E > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_start: c %g, R_t %g and E %g must be positive (Pa)", (double)cal.start.cohesion, (double)cal.start.tensile, (double)cal.start.E);
  if (hastruth) { /* self-test: the targets are the run's own E and UCS at the truth */
    Result r;
    truthm = cal.start, truthm.cohesion = truth[0], truthm.tensile = truth[1];
    if (cal.calE) truthm.E = truth[2];
    PetscCheck(truthm.cohesion > 0 && truthm.tensile > 0 && truthm.E > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-hf_calibrate_truth: c, R_t and E must be positive (Pa)");
    PetscErrorCode ierr;
    PetscCall(CalibRun(&cal, &truthm, &r, &ierr));
    PetscCheck(!ierr, PETSC_COMM_WORLD, PETSC_ERR_NOT_CONVERGED, "-hf_calibrate_truth: the run at the truth stopped with PETSc error %d: no targets", (int)ierr);
    cal.Et = Etruth = r.E, cal.Ut = Utruth = r.ucs;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "calibration self-test: the run at the truth c %.4g MPa, R_t %.4g MPa, E %.4g GPa gives E_app %.4g GPa and UCS %.4g MPa: these are the targets\n", (double)(truthm.cohesion / 1e6), (double)(truthm.tensile / 1e6), (double)(truthm.E / 1e9), (double)(Etruth / 1e9), (double)(Utruth / 1e6)));
  }
  PetscCall(PetscStrcmp(hist, "none", &flg));
  if (!flg) PetscCall(RiftCSVOpen(PETSC_COMM_WORLD, hist, "evaluation,c_Pa,Rt_Pa,E_Pa,Eapp_Pa,ucs_Pa,rel_error_E,rel_error_ucs,wall_s,checks_ok", &cal.csv));

  PetscCall(TaoCreate(PETSC_COMM_SELF, &tao)); /* every rank runs the (tiny) optimiser; each evaluation is collective */
  PetscCall(TaoSetType(tao, TAOPOUNDERS));
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, cal.n, &x));
  PetscCall(VecDuplicate(x, &xl));
  PetscCall(VecDuplicate(x, &xu));
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, 2, &f));
  PetscCall(VecSet(x, 1.0));
  PetscCall(VecSet(xl, bounds[0]));
  PetscCall(VecSet(xu, bounds[1]));
  PetscCall(TaoSetSolution(tao, x));
  PetscCall(TaoSetVariableBounds(tao, xl, xu));
  PetscCall(TaoSetResidualRoutine(tao, f, CalibResidual, &cal));
  PetscCall(TaoSetObjective(tao, CalibObjective, &cal));
  PetscCall(TaoSetConvergenceTest(tao, CalibConverged, &cal));
  PetscCall(TaoSetMaximumFunctionEvaluations(tao, cal.maxevals));
  PetscCall(TaoSetFromOptions(tao));
  PetscCall(TaoGetType(tao, &type));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "calibration (TAO %s) at dp %.3g mm, P = %.4g MPa: unknowns %s%s (scaled by the start, bounds [%g, %g] of it); targets E_app %.4g GPa, UCS %.4g MPa; stop when both within %.3g %% or after %" PetscInt_FMT " evaluations\n", type, (double)(1e3 * dp), (double)(P / 1e6),
                        cal.tie ? "c and R_t together (fixed R_t/c)" : "c, R_t", cal.calE ? ", E" : "", (double)bounds[0], (double)bounds[1], (double)(cal.Et / 1e9), (double)(cal.Ut / 1e6), (double)(100 * cal.rtol), cal.maxevals));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "start: c %.4g MPa, R_t %.4g MPa (R_t/c %.3g), E %.4g GPa\n", (double)(cal.start.cohesion / 1e6), (double)(cal.start.tensile / 1e6), (double)(cal.start.tensile / cal.start.cohesion), (double)(cal.start.E / 1e9)));
  if (cal.nens > 1) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "every evaluation: the mean of %" PetscInt_FMT " runs, lattice jitter %g dp, seeds 1-%" PetscInt_FMT "\n", cal.nens, (double)cal.jitter, cal.nens));
  if (cal.n > 2) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "note: %" PetscInt_FMT " unknowns for 2 targets: the answer is not unique (E_app and the UCS fix E and one combination of c and R_t); -hf_calibrate_tie fixes R_t/c\n", cal.n));
  PetscCall(TaoSolve(tao));
  PetscCall(TaoGetIterationNumber(tao, &its));
  PetscCall(TaoGetConvergedReason(tao, &reason));
  PetscCall(PetscTime(&w1));
  PetscCheck(cal.best >= 0, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "The calibration made no evaluation");

  const Eval      &b = cal.evals[cal.best];
  RiftRockMaterial mb;
  PetscInt         nbad = 0;
  CalibMaterial(&cal, b.x, &mb);
  for (const Eval &e : cal.evals) nbad += e.ok ? 0 : 1;
  const PetscBool met = (PetscBool)(PetscAbsReal(b.r[0]) <= 0.02 && PetscAbsReal(b.r[1]) <= 0.02);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "calibrated (best evaluation): c %.4g MPa, R_t %.4g MPa, E %.4g GPa; E_app %.4g GPa (error %+.2f %%), UCS %.4g MPa (error %+.2f %%)\n", (double)(mb.cohesion / 1e6), (double)(mb.tensile / 1e6), (double)(mb.E / 1e9), (double)(b.Eapp / 1e9), (double)(100 * b.r[0]), (double)(b.ucs / 1e6), (double)(100 * b.r[1])));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: E_app and UCS within 2 %% of the targets (docs/validation.md): %s\n", met ? "PASS" : "FAIL"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: every evaluation passed the run's checks (finite state, water count and mass, no water in intact rock, sample failed): %s\n", nbad ? "FAIL" : "PASS"));
  if (hastruth) {
    const PetscReal ec = mb.cohesion / truthm.cohesion - 1, et = mb.tensile / truthm.tensile - 1, eE = mb.E / truthm.E - 1;
    const PetscBool ok = (PetscBool)(PetscAbsReal(ec) <= rectol && PetscAbsReal(et) <= rectol && (!cal.calE || PetscAbsReal(eE) <= rectol));
    char            eE_s[64] = "";
    if (cal.calE) PetscCall(PetscSNPrintf(eE_s, sizeof(eE_s), ", E %+.2f %%", (double)(100 * eE)));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: recovered the truth within %.3g %%: c %+.2f %%, R_t %+.2f %%%s: %s\n", (double)(100 * rectol), (double)(100 * ec), (double)(100 * et), eE_s, ok ? "PASS" : "FAIL"));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT calibrate type=%s reason=%s iterations=%" PetscInt_FMT " evaluations=%d c=%.6e Rt=%.6e E=%.6e Eapp=%.6e ucs=%.6e rE=%.4e rU=%.4e wall=%.1f\n", type, TaoConvergedReasons[reason], its, (int)cal.evals.size(), (double)mb.cohesion, (double)mb.tensile, (double)mb.E, (double)b.Eapp, (double)b.ucs, (double)b.r[0], (double)b.r[1], (double)(w1 - w0)));
  if (cal.csv) fclose(cal.csv);
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&xl));
  PetscCall(VecDestroy(&xu));
  PetscCall(VecDestroy(&f));
  PetscCall(TaoDestroy(&tao));
  if (then) {
    PetscReal plist[16] = {0, 4e6, 8e6};
    PetscInt  np = 16;
    PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-hf_study_pressures", plist, &np, &flg));
    if (!flg) np = 3;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "with the calibrated material:\n"));
    PetscCall(Study(np, plist, csv, ccsv, &mb));
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  char      csv[PETSC_MAX_PATH_LEN] = "hydrofrac_stress_strain.csv", ccsv[PETSC_MAX_PATH_LEN] = "hydrofrac_cracks.csv";
  PetscBool study = PETSC_FALSE, calibrate = PETSC_FALSE;
  PetscReal plist[16] = {0, 4e6, 8e6};
  PetscInt  np = 3;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-hf_csv", csv, sizeof(csv), NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-hf_cracks_csv", ccsv, sizeof(ccsv), NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_study", &study, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-hf_calibrate", &calibrate, NULL));
  {
    PetscInt  nmax = 16;
    PetscBool set;
    PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-hf_study_pressures", plist, &nmax, &set));
    if (set) np = nmax, study = (PetscBool)!calibrate;
  }
  if (calibrate) PetscCall(Calibrate(csv, ccsv));
  else if (!study) {
    Result r;
    PetscCall(RunOne(0, PETSC_FALSE, csv, ccsv, NULL, PETSC_FALSE, &r));
  } else PetscCall(Study(np, plist, csv, ccsv, NULL));
  PetscCall(TutorialFinalize());
  return 0;
}
