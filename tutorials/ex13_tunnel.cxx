static const char help[] = "Water inrush into the Jigongling karst tunnel (scene tunnel, docs/physics.md §7 and §8.2; the paper's §4): a\n"
                           "water-filled cave of radius R at thickness D above the crown of a horseshoe tunnel in rock of strength c/K, R_t/K.\n"
                           "Monitors (TS monitors every -tunnel_monitor_interval steps, all reduced over ranks) go to P_monitor.csv:\n"
                           "  t, water_level_m (mean height of the top layer, within dp of the highest, of the water still inside the cave\n"
                           "  circle), cave_water_fraction, max_speed_water, max_speed_tunnel, mean_speed_tunnel, n_water_tunnel (water\n"
                           "  inside the tunnel opening), tensile, shear (cumulative crack counts), Pt_kPa = (rho_w g H_c + rho_w vbar^2)/1000\n"
                           "  (Eq. 18, vbar the mean speed of the water in the tunnel, H_c the channel width; 0 while no water is in the\n"
                           "  tunnel), max_speed_rock (free rock), failure_index and failure_index_wall (largest RiftRockGetFailureIndex,\n"
                           "  1 = failure, of the intact free rock and of the water-resistant wall above the crown), rock_asleep (sleeping\n"
                           "  rock particles, -rift_rock_sleep), p99_speed_water (the 99th percentile of the water speed: robust beside the\n"
                           "  maximum, which one splash particle sets) and discharge_crown (m^2/s: the water's volume flux per metre of\n"
                           "  tunnel down through the crown line y = y_crown, |x - x_c| < r_c).\n"
                           "At the end a hazard summary (also P_summary.md): inrush, first crack, tunnel face filled, peak velocity, level\n"
                           "drop, crack counts, peak P_t and the time above the limit, and the inrush stages I-V.  Checks (PASS/FAIL):\n"
                           "finite state, water count and mass conserved, speeds below -tunnel_speed_bound 5 v_ff (a blow-up check: the blow-ups\n"
                           "seen were at 10^2-10^4 m/s; water falling from the cave top reaches 1.3-1.6 v_ff); with -tunnel_expect_stable\n"
                           "no crack and quiet rock and water; with -tunnel_expect_relaxed a relaxed start (-rift_relax_time; docs/starts.md)\n"
                           "whose largest speed at t0 is below 1e-3 m/s.\n"
                           "Options: -tunnel_prefix P (tunnel), -tunnel_monitor_interval N (10 steps), -tunnel_channel_width H_c (3 m,\n"
                           "  1.5-6), -tunnel_pt_limit (100 kPa), -tunnel_inrush_fraction (0.01 of the cave water in the tunnel),\n"
                           "  -tunnel_stage_fast (0.2: stage III once the max water speed exceeds this fraction of the free-fall speed\n"
                           "  v_ff = sqrt(2 g (y_cave_bottom - y_floor)), or the level has dropped by more than -tunnel_stage_drop 2 dp),\n"
                           "  -tunnel_stage_decay (0.5:\n"
                           "  stage V once the max speed is below this fraction of the peak and the level moves by less than dp over\n"
                           "  -tunnel_stage_window 0.1 s), -tunnel_expect_stable (assert: no crack, max speeds below -tunnel_quiet_fraction\n"
                           "  0.05 of v_ff), -tunnel_snapshot_times t1,t2,... (HDF5 snapshots at these times; needs -rift_output_dir).\n"
                           "Scene options: -rift_tunnel_cave_radius R, -rift_tunnel_thickness D, -rift_tunnel_strength_reduction K, ...\n";

#include <rifttunnel.h> /* the tunnel scene's geometry; it includes rift.h */
#include "tutorial.h"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <string>
#include <vector>

#define NCOL 16
typedef struct {
  RiftTunnelGeometry     geo;
  PetscReal              dp, rhow, g, Hc, vff, drop;
  PetscInt               every, nwater0, nonfinite, nwater_min, nwater_max;
  PetscReal              mwater0, dmass_max;
  std::vector<PetscReal> snap;
  size_t                 nextsnap;
  PetscBool              output;
  std::vector<PetscReal> t, col[NCOL]; /* see the enum below; YTUN: lowest water in the tunnel */
  FILE                  *csv;
} Ctx;

enum { LEVEL, FRAC, VMAX, VTMAX, VTMEAN, NTUN, TENS, SHEAR, PT, VROCK, FIMAX, FIWALL, YTUN, ASLEEP, V99, QCROWN };


/* The water-resistant rock: above the centre of the crown, below the centre of the cave, within the tunnel's width */
static inline bool InWall(const RiftTunnelGeometry *g, PetscReal x, PetscReal y)
{
  return PetscAbsReal(x - g->xc) < g->rc && y > g->yf + g->hw && y < g->ycave && !RiftTunnelInOpening(g, x, y) && !RiftTunnelInCave(g, x, y);
}

static PetscErrorCode Measure(Rift rift, Ctx *c, PetscInt step, PetscReal t, PetscBool csv)
{
  PetscInt          n, bs, xo, vo, ro;
  const PetscReal  *X, *m;
  const PetscInt   *ph;
  std::vector<PetscInt> grp;
  std::vector<PetscReal> fi;

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, &ro));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &m));
  grp.resize(n), fi.resize(n);
  PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
  PetscCall(RiftRockGetFailureIndex(rift, fi.data()));
  PetscCall(RiftGetState(rift, &X));
  /* pass 1: maxima (speed of water, of water in the tunnel, of free rock, highest cave water) and sums */
  PetscReal lmax[7] = {0, 0, 0, -PETSC_MAX_REAL, -PETSC_MAX_REAL, 0, 0}, gmax[7]; /* [4]: minus the lowest tunnel water; [5], [6]: failure index, all free rock and the wall */
  PetscReal lsum[7] = {0, 0, 0, 0, 0, 0, 0}, gsum[7]; /* n water, mass water, n cave, n tunnel, sum speed tunnel, nonfinite, discharge */
  std::vector<double> wspeed; /* every water speed, for the 99th percentile (robust beside the maximum: one splash particle sets that) */
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *p = X + i * bs;
    bool             fin = true;
    for (PetscInt k = 0; k < bs; k++) fin = fin && std::isfinite(p[k]);
    if (!fin) {
      lsum[5] += 1;
      continue;
    }
    const PetscReal x = p[xo], y = p[xo + 1], s = std::sqrt(p[vo] * p[vo] + p[vo + 1] * p[vo + 1]);
    if (ph[i] == RIFT_PHASE_WATER) {
      lsum[0] += 1, lsum[1] += m[i];
      wspeed.push_back(s);
      /* discharge down through the crown line (y = y_crown, |x - x_c| < r_c) per metre of tunnel: the volume of
         the water within dp/2 of the line times its downward speed, over dp (m^2/s) */
      if (PetscAbsReal(y - c->geo.ycrown) < 0.5 * c->dp && PetscAbsReal(x - c->geo.xc) < c->geo.rc && p[ro] > 0) lsum[6] += m[i] / p[ro] * (-p[vo + 1]) / c->dp;
      lmax[0] = PetscMax(lmax[0], s);
      if (RiftTunnelInCave(&c->geo, x, y)) lsum[2] += 1, lmax[3] = PetscMax(lmax[3], y);
      if (RiftTunnelInOpening(&c->geo, x, y)) lsum[3] += 1, lsum[4] += s, lmax[1] = PetscMax(lmax[1], s), lmax[4] = PetscMax(lmax[4], -y);
    } else if (ph[i] == RIFT_PHASE_ROCK && grp[i] == 0) {
      lmax[2] = PetscMax(lmax[2], s), lmax[5] = PetscMax(lmax[5], fi[i]);
      if (InWall(&c->geo, x, y)) lmax[6] = PetscMax(lmax[6], fi[i]);
    }
  }
  PetscCallMPI(MPI_Allreduce(lmax, gmax, 7, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(lsum, gsum, 7, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscReal v99 = 0;
  { /* the 99th percentile of the water speed over all ranks (nearest rank of the sorted speeds: the same on any layout) */
    PetscMPIInt size, rank, nloc = (PetscMPIInt)wspeed.size();
    PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
    PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
    std::vector<PetscMPIInt> cnt(size), displ(size, 0);
    PetscCallMPI(MPI_Gather(&nloc, 1, MPI_INT, cnt.data(), 1, MPI_INT, 0, PETSC_COMM_WORLD));
    for (PetscMPIInt r = 1; r < size; r++) displ[r] = displ[r - 1] + cnt[r - 1];
    std::vector<double> all(rank == 0 ? (size_t)(displ[size - 1] + cnt[size - 1]) : 0);
    PetscCallMPI(MPI_Gatherv(wspeed.data(), nloc, MPI_DOUBLE, all.data(), cnt.data(), displ.data(), MPI_DOUBLE, 0, PETSC_COMM_WORLD));
    if (rank == 0 && !all.empty()) {
      const size_t k = (size_t)std::ceil(0.99 * (double)all.size()) - 1;
      std::nth_element(all.begin(), all.begin() + k, all.end());
      v99 = all[k];
    }
    PetscCallMPI(MPI_Bcast(&v99, 1, MPIU_REAL, 0, PETSC_COMM_WORLD));
  }
  /* pass 2: the top layer of the cave water (within dp of the highest) */
  PetscReal l2[2] = {0, 0}, g2[2];
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *p = X + i * bs;
    if (ph[i] != RIFT_PHASE_WATER || !std::isfinite(p[xo]) || !std::isfinite(p[xo + 1])) continue;
    if (RiftTunnelInCave(&c->geo, p[xo], p[xo + 1]) && p[xo + 1] > gmax[3] - c->dp) l2[0] += p[xo + 1], l2[1] += 1;
  }
  PetscCall(RiftRestoreState(rift, &X));
  PetscCallMPI(MPI_Allreduce(l2, g2, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscInt64 nt, ns;
  PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
  PetscInt64 nsleep;
  PetscCall(RiftRockGetSleepCount(rift, &nsleep));

  const PetscInt  nw = (PetscInt)gsum[0], ntun = (PetscInt)gsum[3];
  const PetscReal mw = gsum[1];
  if (step == 0) c->nwater0 = nw, c->mwater0 = mw, c->nwater_min = nw, c->nwater_max = nw;
  c->nwater_min = PetscMin(c->nwater_min, nw), c->nwater_max = PetscMax(c->nwater_max, nw);
  c->dmass_max  = PetscMax(c->dmass_max, PetscAbsReal(mw - c->mwater0) / c->mwater0);
  c->nonfinite += (PetscInt)gsum[5];
  const PetscReal level = g2[1] > 0 ? g2[0] / g2[1] : c->geo.ycave - c->geo.R; /* empty cave: its bottom */
  const PetscReal vbar  = ntun > 0 ? gsum[4] / ntun : 0;
  const PetscReal Pt    = ntun > 0 ? (c->rhow * c->g * c->Hc + c->rhow * vbar * vbar) / 1000 : 0;
  const PetscReal row[NCOL] = {level, c->nwater0 > 0 ? gsum[2] / c->nwater0 : 0, gmax[0], gmax[1], vbar, (PetscReal)ntun, (PetscReal)nt, (PetscReal)ns, Pt, gmax[2], gmax[5], gmax[6], ntun > 0 ? -gmax[4] : PETSC_MAX_REAL, (PetscReal)nsleep, v99, gsum[6]};
  c->t.push_back(t);
  for (int k = 0; k < NCOL; k++) c->col[k].push_back(row[k]);
  if (c->csv && csv)
    PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->csv, "%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%" PetscInt_FMT ",%lld,%lld,%.6e,%.6e,%.6e,%.6e,%lld,%.6e,%.6e,%.6e,%" PetscInt_FMT ",%.17g\n", (double)t, (double)level, (double)row[FRAC], (double)gmax[0], (double)gmax[1], (double)vbar, ntun, (long long)nt, (long long)ns, (double)Pt, (double)gmax[2], (double)gmax[5], (double)gmax[6], (long long)nsleep, (double)v99, (double)gsum[6], (double)row[YTUN], nw, (double)mw));
  if (c->csv) fflush(c->csv);
  PetscFunctionReturn(0);
}

/* After a restart: the samples up to the checkpoint, from the CSV the interrupted run wrote (RiftCSVContinue kept
   those lines), into the history; the water count and mass at the start are its first line's.  Figures come back
   with the CSV's seven digits (the mass with all of its).  Collective: rank 0 reads, every rank gets the rows. */
static PetscErrorCode ReadHistory(const char file[], Ctx *c)
{
  PetscMPIInt         rank;
  std::vector<double> rows; /* per line: t, the NCOL columns, n_water, water_mass */
  const int           W = NCOL + 3;
  /* the CSV's columns after t, in the order of the enum (YTUN is written after them) */
  const int order[NCOL] = {LEVEL, FRAC, VMAX, VTMAX, VTMEAN, NTUN, TENS, SHEAR, PT, VROCK, FIMAX, FIWALL, ASLEEP, V99, QCROWN, YTUN};

  char msg[4352] = ""; /* rank 0's problem, agreed on below so that no rank waits alone */

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (rank == 0) {
    FILE *in = fopen(file, "r");
    char  line[4096];
    if (!in) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot read %s to continue its history after the restart", file));
    else if (!fgets(line, sizeof(line), in)) PetscCall(PetscSNPrintf(msg, sizeof(msg), "%s is empty: no history to continue", file));
    else
      while (!msg[0] && fgets(line, sizeof(line), in)) {
        double v[NCOL + 3];
        int    k = 0;
        char  *s = line, *e = line;
        while (k < W) { /* W values separated by commas, then the end of the line */
          v[k] = std::strtod(s, &e);
          if (e == s) break;
          k++;
          if (k < W && *e != ',') break;
          s = e + 1;
        }
        while (*e == ' ' || *e == '\r' || *e == '\n') e++;
        if (k != W || *e) PetscCall(PetscSNPrintf(msg, sizeof(msg), "%s: a line that is not %d comma-separated numbers (not written by this version of ex13_tunnel?): %s", file, W, line));
        else rows.insert(rows.end(), v, v + W);
      }
    if (in) fclose(in);
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, PETSC_COMM_WORLD));
  PetscCheck(!msg[0], PETSC_COMM_WORLD, PETSC_ERR_FILE_UNEXPECTED, "%s", msg);
  PetscInt nrow = (PetscInt)(rows.size() / W);
  PetscCallMPI(MPI_Bcast(&nrow, 1, MPIU_INT, 0, PETSC_COMM_WORLD));
  rows.resize((size_t)nrow * W);
  PetscCallMPI(MPI_Bcast(rows.data(), (PetscMPIInt)rows.size(), MPI_DOUBLE, 0, PETSC_COMM_WORLD));
  PetscCheck(nrow > 0, PETSC_COMM_WORLD, PETSC_ERR_FILE_UNEXPECTED, "%s holds no sample up to the restart time: no history to continue", file);
  for (PetscInt r = 0; r < nrow; r++) {
    const double *v = &rows[(size_t)r * W];
    c->t.push_back(v[0]);
    for (int k = 0; k < NCOL; k++) c->col[order[k]].push_back(v[1 + k]);
    const PetscInt nw = (PetscInt)v[NCOL + 1];
    const double   mw = v[NCOL + 2];
    PetscCheck(mw > 0, PETSC_COMM_WORLD, PETSC_ERR_FILE_UNEXPECTED, "%s: a line with a water mass of %g (damaged file?)", file, mw);
    if (r == 0) c->nwater0 = nw, c->mwater0 = mw, c->nwater_min = nw, c->nwater_max = nw;
    c->nwater_min = PetscMin(c->nwater_min, nw), c->nwater_max = PetscMax(c->nwater_max, nw);
    c->dmass_max  = PetscMax(c->dmass_max, PetscAbsReal(mw - c->mwater0) / c->mwater0);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode TunnelMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Ctx *c = (Ctx *)ctx;

  PetscFunctionBegin;
  if (c->output && c->nextsnap < c->snap.size() && t >= c->snap[c->nextsnap] - 1e-12) {
    PetscCall(RiftWriteOutput(rift));
    while (c->nextsnap < c->snap.size() && t >= c->snap[c->nextsnap] - 1e-12) c->nextsnap++;
  }
  if (step % c->every == 0 && (c->t.empty() || t > c->t.back())) PetscCall(Measure(rift, c, step, t, PETSC_TRUE)); /* a restart's first sample is the history's last */
  PetscFunctionReturn(0);
}

/* The stages (docs/physics.md §7, paper §4.3) from the sampled curves; times < 0: not reached.
   I   equilibrium: from 0 to the first crack.
   II  hydraulic fracturing: from the first crack to the start of III.
   III local inrush: from the first sample after the first crack at which the max water speed exceeds fast*v_ff or
       the water level has dropped by more than drop*dp (-tunnel_stage_drop, 2) below its initial value.
   IV  overall inrush: from the peak of the max water speed (the global maximum at or after the start of III).
   V   stable: from the first sample after the peak at which the max speed is below decay*peak and the level stays
       within dp over the following window (the run must extend over the window). */
typedef struct {
  PetscReal t[5]; /* start times of I..V */
} Stages;

static void DetectStages(const Ctx *c, PetscReal fast, PetscReal decay, PetscReal window, Stages *s)
{
  const size_t     N = c->t.size();
  const PetscReal *lv = c->col[LEVEL].data(), *vm = c->col[VMAX].data();
  for (int k = 0; k < 5; k++) s->t[k] = -1;
  s->t[0] = 0;
  size_t k1 = N;
  for (size_t k = 0; k < N; k++)
    if (c->col[TENS][k] + c->col[SHEAR][k] > 0) {
      k1 = k;
      break;
    }
  if (k1 == N) return;
  s->t[1] = c->t[k1];
  size_t k3 = N;
  for (size_t k = k1; k < N; k++)
    if (vm[k] > fast * c->vff || lv[0] - lv[k] > c->drop * c->dp) {
      k3 = k;
      break;
    }
  if (k3 == N) return;
  s->t[2]   = c->t[k3];
  size_t k4 = k3;
  for (size_t k = k3; k < N; k++)
    if (vm[k] > vm[k4]) k4 = k;
  if (k4 == N - 1) return; /* still rising at the end */
  s->t[3] = c->t[k4];
  for (size_t k = k4 + 1; k < N; k++) {
    if (vm[k] >= decay * vm[k4]) continue;
    if (c->t[N - 1] < c->t[k] + window) break;
    bool steady = true;
    for (size_t j = k; j < N && c->t[j] <= c->t[k] + window; j++) steady = steady && PetscAbsReal(lv[j] - lv[k]) <= c->dp;
    if (steady) {
      s->t[4] = c->t[k];
      break;
    }
  }
}

static std::string Tm(PetscReal t)
{
  char b[64];
  if (t < 0) snprintf(b, sizeof(b), "not reached");
  else snprintf(b, sizeof(b), "%.3f s", (double)t);
  return b;
}

int main(int argc, char **argv)
{
  Rift           rift;
  Ctx            c;
  char           prefix[PETSC_MAX_PATH_LEN] = "tunnel", file[PETSC_MAX_PATH_LEN + 32];
  PetscReal      plimit = 100, finrush = 0.01, fast = 0.2, decay = 0.5, window = 0.1, quiet = 0.05, vbound = 5, vrelax = 1e-3, tend, h, gv[2];
  PetscReal      snaps[64];
  PetscInt       nsnap = 64, steps, N;
  PetscBool      stable = PETSC_FALSE, relaxed = PETSC_FALSE, hassnap;
  PetscMPIInt    size;
  PetscLogDouble w0, w1;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  c.every = 10, c.Hc = 3, c.drop = 2, c.nonfinite = 0, c.dmass_max = 0, c.nextsnap = 0, c.csv = NULL, c.nwater0 = 0, c.mwater0 = 0;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-tunnel_prefix", prefix, sizeof(prefix), NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-tunnel_monitor_interval", &c.every, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_channel_width", &c.Hc, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_pt_limit", &plimit, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_inrush_fraction", &finrush, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_stage_fast", &fast, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_stage_decay", &decay, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_stage_drop", &c.drop, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_stage_window", &window, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_quiet_fraction", &quiet, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-tunnel_expect_stable", &stable, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-tunnel_expect_relaxed", &relaxed, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tunnel_speed_bound", &vbound, NULL));
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-tunnel_snapshot_times", snaps, &nsnap, &hassnap));
  PetscCheck(c.every > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_monitor_interval %" PetscInt_FMT " must be positive (steps)", c.every);
  PetscCheck(c.Hc >= 1.5 && c.Hc <= 6, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_channel_width %g must lie in [1.5, 6] m (docs/physics.md §7, Eq. 18)", (double)c.Hc);
  PetscCheck(plimit > 0 && finrush > 0 && finrush < 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_pt_limit %g must be positive (kPa) and -tunnel_inrush_fraction %g in (0, 1)", (double)plimit, (double)finrush);
  PetscCheck(vbound > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_speed_bound %g must be positive (in v_ff)", (double)vbound);
  PetscCheck(c.drop > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_stage_drop %g must be positive (in dp)", (double)c.drop);
  PetscCheck(fast > 0 && decay > 0 && decay < 1 && window >= 0 && quiet > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_stage_fast %g and -tunnel_quiet_fraction %g must be positive, -tunnel_stage_decay %g in (0, 1), -tunnel_stage_window %g non-negative", (double)fast, (double)quiet, (double)decay, (double)window);
  if (hassnap) {
    for (PetscInt k = 0; k < nsnap; k++) {
      PetscCheck(snaps[k] >= 0 && (k == 0 || snaps[k] > snaps[k - 1]), PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-tunnel_snapshot_times: times must be non-negative and increasing (entry %" PetscInt_FMT " is %g)", k, (double)snaps[k]);
      c.snap.push_back(snaps[k]);
    }
  }
  {
    char      dir[PETSC_MAX_PATH_LEN];
    PetscBool flg;
    PetscCall(PetscOptionsGetString(NULL, NULL, "-rift_output_dir", dir, sizeof(dir), &flg));
    c.output = (PetscBool)(flg && dir[0]);
    PetscCheck(!hassnap || c.output, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "-tunnel_snapshot_times needs -rift_output_dir DIR (the snapshots are HDF5 files there)");
  }

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENETUNNEL));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftTunnelGetGeometry(rift, &c.geo));
  PetscCall(RiftGetSpacing(rift, &c.dp, &h));
  PetscCall(RiftWaterGetReference(rift, &c.rhow, NULL));
  PetscCall(RiftGetGravity(rift, gv));
  c.g   = std::sqrt(gv[0] * gv[0] + gv[1] * gv[1]);
  c.vff = std::sqrt(2 * c.g * (c.geo.ycave - c.geo.R - c.geo.yf));
  PetscCall(PetscSNPrintf(file, sizeof(file), "%s_monitor.csv", prefix));
  { /* a restarted run (-rift_restart) continues its CSV and takes its history back from it (the summary needs all of it) */
    PetscBool cont;
    PetscCall(RiftCSVContinue(rift, file, "t,water_level_m,cave_water_fraction,max_speed_water,max_speed_tunnel,mean_speed_tunnel,n_water_tunnel,tensile,shear,Pt_kPa,max_speed_rock,failure_index,failure_index_wall,rock_asleep,p99_speed_water,discharge_crown,lowest_water_tunnel_m,n_water,water_mass", 0, &c.csv, &cont));
    if (cont) {
      PetscCall(ReadHistory(file, &c));
      while (c.nextsnap < c.snap.size() && c.snap[c.nextsnap] <= c.t.back() + 1e-12) c.nextsnap++; /* the interrupted run wrote those */
    }
  }
  PetscCall(RiftMonitorSet(rift, TunnelMonitor, &c, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &tend));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  /* the final state, for the summary; in the CSV only at a sampling step, so that the CSV of a run interrupted by a
     checkpoint and restarted is the uninterrupted run's line for line (ReadHistory) */
  if (c.t.empty() || c.t.back() < tend) PetscCall(Measure(rift, &c, steps, tend, (PetscBool)(steps % c.every == 0)));
  if (c.csv) fclose(c.csv);

  /* ---- hazard summary */
  const size_t K = c.t.size();
  PetscReal    tcrack = -1, tfill = -1, vpk = 0, tvpk = 0, vtpk = 0, tvtpk = 0, ptpk = 0, tptpk = 0, tabove = 0, lvmin = c.col[LEVEL][0], fimax = 0, tfimax = 0, fiwall = 0, tfiwall = 0;
  PetscInt     ntunmax = 0;
  PetscReal    v99pk = 0, tv99 = 0, qpk = 0, tqpk = 0, qvol = 0; /* robust monitors: 99th-percentile water speed, crown discharge */
  for (size_t k = 0; k < K; k++) {
    if (c.col[V99][k] > v99pk) v99pk = c.col[V99][k], tv99 = c.t[k];
    if (c.col[QCROWN][k] > qpk) qpk = c.col[QCROWN][k], tqpk = c.t[k];
    if (k > 0) qvol += 0.5 * (c.col[QCROWN][k] + c.col[QCROWN][k - 1]) * (c.t[k] - c.t[k - 1]);
    if (tcrack < 0 && c.col[TENS][k] + c.col[SHEAR][k] > 0) tcrack = c.t[k];
    if (c.col[VMAX][k] > vpk) vpk = c.col[VMAX][k], tvpk = c.t[k];
    if (c.col[VTMAX][k] > vtpk) vtpk = c.col[VTMAX][k], tvtpk = c.t[k];
    if (c.col[PT][k] > ptpk) ptpk = c.col[PT][k], tptpk = c.t[k];
    if (k > 0 && c.col[PT][k] > plimit) tabove += c.t[k] - c.t[k - 1];
    ntunmax = PetscMax(ntunmax, (PetscInt)c.col[NTUN][k]);
    lvmin = PetscMin(lvmin, c.col[LEVEL][k]);
    if (c.col[FIMAX][k] > fimax) fimax = c.col[FIMAX][k], tfimax = c.t[k];
    if (c.col[FIWALL][k] > fiwall) fiwall = c.col[FIWALL][k], tfiwall = c.t[k];
  }
  /* the tunnel face fills: the first monitor sample with water at the tunnel floor (a particle centre within dp of it) */
  for (size_t k = 0; k < K && tfill < 0; k++)
    if (c.col[YTUN][k] < c.geo.yf + c.dp) tfill = c.t[k];
  Stages st;
  DetectStages(&c, fast, decay, window, &st);
  const PetscBool inrush = (PetscBool)(ntunmax > finrush * c.nwater0);
  PetscReal       tinrush = -1; /* the first sample with more than finrush of the cave water in the tunnel */
  for (size_t k = 0; k < K && tinrush < 0; k++)
    if (c.col[NTUN][k] > finrush * c.nwater0) tinrush = c.t[k];
  const PetscReal lv0 = c.col[LEVEL][0], lvend = c.col[LEVEL][K - 1];
  const long long nt = (long long)c.col[TENS][K - 1], ns = (long long)c.col[SHEAR][K - 1];
  const char     *names[5] = {"I equilibrium", "II hydraulic fracturing", "III local inrush", "IV overall inrush", "V stable"};
  std::string     out;
  char            line[512];
#define ADD(...) (snprintf(line, sizeof(line), __VA_ARGS__), out += line)
  ADD("Karst tunnel: cave R = %g m, thickness D = %g m, strength reduction K = %g, strength scale S = %g, fill %g; dp = %g m, %" PetscInt_FMT " particles (%" PetscInt_FMT " water), t = %.3g s, %d rank%s\n", (double)c.geo.R, (double)c.geo.D, (double)c.geo.K, (double)c.geo.S, (double)c.geo.fill, (double)c.dp, N, c.nwater0, (double)tend, size, size > 1 ? "s" : "");
  ADD("free-fall speed cave bottom -> tunnel floor v_ff = %.3g m/s; channel width H = %g m\n", (double)c.vff, (double)c.Hc);
  { /* how the run started (docs/starts.md) */
    PetscBool rdone, rloaded;
    PetscReal rt, rv;
    PetscInt  rsteps;
    PetscBool hold;
    PetscCall(RiftGetRelaxation(rift, &rdone, &rloaded, &rt, &rsteps, &rv, &hold));
    if (rdone) ADD("start: relaxed (pre-stage of %.3g s in %" PetscInt_FMT " steps, failure off, damped, water %s; largest rock speed at t0 = 0: %.2g m/s)\n", (double)rt, rsteps, hold ? "held (its load on at t0)" : "coupled", (double)rv);
    else if (rloaded) ADD("start: the relaxed state of an earlier run (-rift_relax_file)\n");
    else ADD("start: unrelaxed (the geostatic stress of the uncut ground on the cut section, failure on from t = 0)\n");
  }
  ADD("inrush (water in the tunnel above %g %% of the cave water at some time): %s (at most %" PetscInt_FMT " water particles, %.2f %%, in the tunnel)\n", (double)(100 * finrush), inrush ? "yes" : "no", ntunmax, (double)(c.nwater0 > 0 ? 100.0 * ntunmax / c.nwater0 : 0));
  ADD("inrush starts (that fraction first exceeded): %s\n", Tm(tinrush).c_str());
  ADD("first crack: %s\n", Tm(tcrack).c_str());
  ADD("tunnel face filled (water at the tunnel floor): %s\n", Tm(tfill).c_str());
  ADD("peak max water speed %.3g m/s at %.3f s; peak max speed in the tunnel %.3g m/s at %.3f s\n", (double)vpk, (double)tvpk, (double)vtpk, (double)tvtpk);
  {
    const PetscReal vtop = std::sqrt(2 * c.g * (c.geo.ycave + c.geo.R - c.geo.yf));
    ADD("free fall from the cave top to the tunnel floor: %.3g m/s; the peak water speed is %.2f of it\n", (double)vtop, (double)(vpk / vtop));
  }
  ADD("robust monitors: peak 99th-percentile water speed %.3g m/s at %.3f s; peak discharge down through the crown line %.3g m^2/s at %.3f s, %.3g m^2 through it in all\n", (double)v99pk, (double)tv99, (double)qpk, (double)tqpk, (double)qvol);
  ADD("water level: %.3f m at the start, %.3f m at the end, lowest %.3f m: drop %.3f m; water left in the cave %.1f %%\n", (double)lv0, (double)lvend, (double)lvmin, (double)(lv0 - lvmin), (double)(100 * c.col[FRAC][K - 1]));
  ADD("cracks: %lld tensile, %lld shear\n", nt, ns);
  {
    PetscReal smax = 0, tsmax = 0;
    for (size_t k = 0; k < K; k++)
      if (c.col[ASLEEP][k] > smax) smax = c.col[ASLEEP][k], tsmax = c.t[k];
    if (smax > 0) ADD("sleeping rock (-rift_rock_sleep): at most %.0f particles (%.1f %% of all) at %.3f s, %.0f at the end\n", (double)smax, (double)(100 * smax / N), (double)tsmax, (double)c.col[ASLEEP][K - 1]);
  }
  ADD("closest to failure (failure index, 1 = failure): %.2g at %.3f s in all free rock, %.2g at %.3f s in the wall above the crown\n", (double)fimax, (double)tfimax, (double)fiwall, (double)tfiwall);
  ADD("impact pressure P_t (Eq. 18): peak %.4g kPa at %.3f s; time above %g kPa: %.3f s\n", (double)ptpk, (double)tptpk, (double)plimit, (double)tabove);
  ADD("stages:\n");
  for (int k = 0; k < 5; k++) ADD("  %-24s starts %s\n", names[k], Tm(st.t[k]).c_str());
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s", out.c_str()));

  /* ---- checks */
  std::string chk;
#define CHK(...) (snprintf(line, sizeof(line), __VA_ARGS__), chk += line)
  CHK("finite state (every state component of every particle at every monitor sample): %" PetscInt_FMT " non-finite: %s\n", c.nonfinite, c.nonfinite == 0 ? "PASS" : "FAIL");
  CHK("water conserved: %" PetscInt_FMT " particles at the start, between %" PetscInt_FMT " and %" PetscInt_FMT " later, mass change at most %.1e (tolerance 1e-12): %s\n", c.nwater0, c.nwater_min, c.nwater_max, (double)c.dmass_max, c.nwater_min == c.nwater0 && c.nwater_max == c.nwater0 && c.dmass_max <= 1e-12 ? "PASS" : "FAIL");
  {
    PetscReal vr = 0, vw = 0;
    for (size_t k = 0; k < K; k++) vr = PetscMax(vr, c.col[VROCK][k]), vw = PetscMax(vw, c.col[VMAX][k]);
    CHK("bounded speeds (no blow-up): max water speed %.3g m/s, max free-rock speed %.3g m/s, both below %g v_ff = %.3g m/s: %s\n", (double)vw, (double)vr, (double)vbound, (double)(vbound * c.vff), vw < vbound * c.vff && vr < vbound * c.vff ? "PASS" : "FAIL");
  }
  if (relaxed) {
    PetscBool rdone, rloaded;
    PetscReal rv;
    PetscCall(RiftGetRelaxation(rift, &rdone, &rloaded, NULL, NULL, &rv, NULL));
    CHK("relaxed start: largest rock speed at t0 %.2g m/s below %g m/s: %s\n", (double)rv, (double)vrelax, (rdone || rloaded) && rv < vrelax ? "PASS" : "FAIL");
  }
  if (stable) {
    PetscReal vr = 0, vw = 0;
    for (size_t k = 0; k < K; k++) vr = PetscMax(vr, c.col[VROCK][k]), vw = PetscMax(vw, c.col[VMAX][k]);
    CHK("geostatic: no crack: %lld tensile, %lld shear: %s\n", nt, ns, nt + ns == 0 ? "PASS" : "FAIL");
    CHK("geostatic: max free-rock speed %.3g m/s, max water speed %.3g m/s vs %g v_ff = %.3g m/s: %s\n", (double)vr, (double)vw, (double)quiet, (double)(quiet * c.vff), vr < quiet * c.vff && vw < quiet * c.vff ? "PASS" : "FAIL");
    CHK("geostatic: no water in the tunnel: %" PetscInt_FMT " particles: %s\n", ntunmax, ntunmax == 0 ? "PASS" : "FAIL");
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s", chk.c_str()));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT steps %" PetscInt_FMT " wall %.2f s particle_steps_per_s %.3e\n", steps, (double)(w1 - w0), (double)(N * (double)steps / (w1 - w0))));
  {
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
    if (rank == 0) {
      PetscCall(PetscSNPrintf(file, sizeof(file), "%s_summary.md", prefix));
      FILE *fp = fopen(file, "w");
      PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open %s for writing", file);
      fprintf(fp, "# Karst tunnel water inrush: hazard summary\n\n```\n%s```\n\n## Checks\n\n```\n%s```\n\n", out.c_str(), chk.c_str());
      fprintf(fp, "%" PetscInt_FMT " steps in %.1f s wall time on %d rank%s.\n\n", steps, (double)(w1 - w0), size, size > 1 ? "s" : "");
      fprintf(fp, "Definitions: inrush = water in the tunnel opening above %g %% of the cave water at some monitor sample; tunnel face filled = first sample with a water particle within dp of the tunnel floor; "
                  "P_t = (rho_w g H + rho_w vbar^2)/1000 kPa with vbar the mean speed of the water in the tunnel (0 while none); stages: I to the first crack, II to the first sample with max water speed > %g v_ff or a level drop > %g dp, "
                  "III to the peak of the max water speed, IV to the first sample with max speed < %g of the peak and the level steady (within dp) over %g s, then V.\n",
              (double)(100 * finrush), (double)fast, (double)c.drop, (double)decay, (double)window);
      fclose(fp);
    }
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
