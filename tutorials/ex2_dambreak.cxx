static const char help[] = "2D dam break: a water column of width a and height 2a collapses in a tank.\n"
                           "Compares the surge front Z = x/a against T = t sqrt(2g/a) with Martin & Moyce (1952) and\n"
                           "Koshizuka & Oka (1996), and writes the front and the pressure at 0.2 H on the far wall to CSV.\n"
                           "Options: -rift_dambreak_nx (a/dp), -dambreak_tol (largest admissible mean lead, default 0.21),\n"
                           "-dambreak_prefix (CSV names),\n"
                           "-data_dir (reference CSVs).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

typedef struct {
  std::vector<PetscReal> t, front, probe;
  PetscReal              xprobe[2], a, g, H;
  FILE                  *fp;
} DamBreak;

static PetscErrorCode DamBreakMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  DamBreak *d = (DamBreak *)ctx;
  PetscReal e[2], p;

  PetscFunctionBegin;
  PetscCall(RiftComputeWaterExtent(rift, e));
  PetscCall(RiftProbePressure(rift, d->xprobe, &p));
  d->t.push_back(t);
  d->front.push_back(e[0]);
  d->probe.push_back(p);
  if (d->fp) fprintf(d->fp, "%.8e,%.8e,%.8e,%.8e,%.8e\n", (double)t, (double)(t * std::sqrt(2 * d->g / d->a)), (double)e[0], (double)(e[0] / d->a), (double)(p / (1000 * d->g * d->H))), fflush(d->fp);
  PetscFunctionReturn(0);
}

/* reads two columns (T, Z) of a reference CSV: '#' lines and the header are skipped */
static PetscErrorCode ReadReference(const char *file, std::vector<PetscReal> &T, std::vector<PetscReal> &Z)
{
  FILE *fp = fopen(file, "r");
  char  line[1024];

  PetscFunctionBegin;
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open reference data %s: give -data_dir", file);
  while (fgets(line, sizeof(line), fp)) {
    double a, b;
    if (line[0] == '#') continue;
    if (sscanf(line, "%lf,%lf", &a, &b) == 2) T.push_back(a), Z.push_back(b);
  }
  fclose(fp);
  PetscFunctionReturn(0);
}

/* the mass of the water in the domain, summed over the ranks */
static PetscErrorCode WaterMass(Rift rift, PetscReal *m)
{
  const PetscInt  *ph;
  const PetscReal *mass;
  PetscInt         n;
  PetscReal        loc = 0;

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &mass));
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_WATER) loc += mass[i];
  PetscCallMPI(MPI_Allreduce(&loc, m, 1, MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift        rift;
  DamBreak    d;
  PetscReal   a = 0.5, H = 1.0, L = -1, g = 9.81, tol = 0.21, Tmax = 2.5, t, dp, h;
  PetscLogDouble t0, t1;
  PetscInt    nx = 50, steps, N;
  char        datadir[PETSC_MAX_PATH_LEN] = RIFT_DATA_DIR, prefix[PETSC_MAX_PATH_LEN] = "dambreak";
  const char *refs[3]  = {"dambreak_martin_moyce_a1p125in.csv", "dambreak_martin_moyce_a2p25in.csv", "dambreak_koshizuka_oka_exp_pysph.csv"};
  const char *names[3] = {"Martin-Moyce a=1.125in", "Martin-Moyce a=2.25in", "Koshizuka-Oka"};

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_dambreak_width", &a, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_dambreak_height", &H, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_dambreak_length", &L, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_dambreak_g", &g, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_dambreak_nx", &nx, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-dambreak_tol", &tol, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-data_dir", datadir, sizeof(datadir), NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-dambreak_prefix", prefix, sizeof(prefix), NULL));
  if (L < 0) L = 5.366 * H;
  d.xprobe[0] = L;
  d.xprobe[1] = 0.2 * H;
  d.a         = a;
  d.g         = g;
  d.H         = H;
  d.fp        = NULL;

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEDAMBREAK));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  {
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
    if (!rank) {
      std::string f = std::string(prefix) + "_front_probe.csv";
      d.fp          = fopen(f.c_str(), "w");
      PetscCheck(d.fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s", f.c_str());
      fprintf(d.fp, "t,T,front_x,Z,p_probe_over_rho_g_H\n");
    }
  }
  PetscCall(RiftMonitorSet(rift, DamBreakMonitor, &d, NULL));
  PetscReal m0;
  PetscInt  N0;
  PetscCall(WaterMass(rift, &m0));
  PetscCall(RiftGetGlobalSize(rift, &N0));
  { /* what the scene made: a restarted run may have lost some already */
    PetscInt64 nrem0;
    PetscReal  mrem0;
    PetscCall(RiftGetRemoved(rift, RIFT_PHASE_WATER, &nrem0, &mrem0));
    N0 += (PetscInt)nrem0, m0 += mrem0;
  }
  PetscCall(PetscTime(&t0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&t1));
  if (d.fp) fclose(d.fp);
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  PetscCall(RiftGetSpacing(rift, &dp, &h));

  /* surge front vs the experiments: mean relative lead (Z_sim - Z_exp)/Z_exp over T <= 2.5 */
  const PetscReal        s = std::sqrt(2 * g / a);
  PetscReal              leadsum = 0;
  PetscInt               nsets   = 0;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Dam break: a/dp = %" PetscInt_FMT ", %" PetscInt_FMT " particles, t = %.3g\n", nx, N, (double)t));
  for (PetscInt k = 0; k < 3; k++) {
    std::vector<PetscReal> T, Z;
    std::string            f = std::string(datadir) + "/" + refs[k];
    PetscReal              lead = 0;
    PetscInt               n    = 0;
    PetscCall(ReadReference(f.c_str(), T, Z));
    for (size_t i = 0; i < T.size(); i++) {
      const PetscReal tt = T[i] / s;
      if (T[i] > Tmax || T[i] <= 0 || tt > d.t.back()) continue;
      size_t j = 1;
      while (j < d.t.size() - 1 && d.t[j] < tt) j++;
      const PetscReal w = (tt - d.t[j - 1]) / (d.t[j] - d.t[j - 1]), zs = ((1 - w) * d.front[j - 1] + w * d.front[j]) / a;
      lead += (zs - Z[i]) / Z[i];
      n++;
    }
    PetscCheck(n > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "No reference point of %s lies in the simulated time: raise -ts_max_time", refs[k]);
    lead /= n;
    leadsum += lead;
    nsets++;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "front vs %s: mean lead %+.1f %% over %" PetscInt_FMT " points\n", names[k], (double)(100 * lead), n));
  }
  /* docs/validation.md aims at a mean lead <= 10 %; published particle methods run 10-21 % ahead
     (the experiment's gate takes time to lift), so the check is the envelope [0, tol] and the
     10 % aim is reported beside it.  No physical constant is tuned to close the gap. */
  const PetscReal lead = leadsum / nsets;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mean lead over the experiments %+.1f %% (docs/validation.md aim 10 %%: %s)\n", (double)(100 * lead), PetscAbsReal(lead) <= 0.10 ? "met" : "not met"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lead within the envelope of SPH codes, 0 to %.0f %%: %s\n", (double)(100 * tol), lead >= 0 && lead <= tol ? "PASS" : "FAIL"));
  {
    PetscReal pmax = 0, tpk = 0;
    for (size_t i = 0; i < d.t.size(); i++)
      if (d.probe[i] > pmax) pmax = d.probe[i], tpk = d.t[i];
    const PetscBool hit = (PetscBool)(pmax > 0.1 * 1000 * g * H), reached = (PetscBool)(!d.front.empty() && d.front.back() >= 0.99 * d.xprobe[0]);
    if (hit || reached) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "far-wall probe at 0.2 H: peak %.3g rho g H at t sqrt(g/H) = %.3g: %s\n", (double)(pmax / (1000 * g * H)), (double)(tpk * std::sqrt(g / H)), hit ? "impact recorded" : "no impact (FAIL)"));
    else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "far-wall probe at 0.2 H: the front (x = %.3g) has not reached the far wall (x = %.3g) by the end: not checked (raise -ts_max_time)\n", (double)(d.front.empty() ? 0 : d.front.back()), (double)d.xprobe[0]));
  }
  { /* what splashed out through the open faces (docs/boundaries.md): the mass left in the domain plus the mass
       removed is the mass made (a conservation law; sums in a different order on other rank counts, so relative
       round-off, not zero) */
    PetscInt64 nrem;
    PetscReal  mrem, m1;
    PetscCall(RiftGetRemoved(rift, RIFT_PHASE_WATER, &nrem, &mrem));
    PetscCall(WaterMass(rift, &m1));
    if (nrem) {
      const PetscReal rel = PetscAbsReal(m1 + mrem - m0) / m0;
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "splash: %" PetscInt64_FMT " water particles (%.4g of the water's mass) left through the open faces; particles %" PetscInt_FMT " + %" PetscInt64_FMT " removed = %" PetscInt_FMT " made: %s; mass in the domain + removed = mass made within %.0e (tolerance 1e-12): %s\n", nrem, (double)(mrem / m0), N, nrem, N0, N + nrem == N0 ? "PASS" : "FAIL", (double)PetscMax(rel, 1e-16), rel <= 1e-12 ? "PASS" : "FAIL"));
    }
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT error=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)PetscAbsReal(lead), N, steps, (double)(t1 - t0)));
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
