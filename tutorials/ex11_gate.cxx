static const char help[] = "Dam break through an elastic rubber gate (Antoci, Gallati & Sibilla 2007; scene gate, fluid-solid coupling,\n"
                           "docs/physics.md §5): a water column held by a rubber gate clamped at its top, released at t = 0.  Follows the\n"
                           "gate's free end (the mean of its lowest row of particles, picked at the start and followed by global id)\n"
                           "and writes t, its horizontal and vertical displacement and the clamp's horizontal reaction to a CSV.\n"
                           "Asserted: no non-finite state value; the water mass (and particle count) is conserved; no water particle\n"
                           "comes within -gate_inside dp of the rubber (none passes through the gate); at release the water pushes\n"
                           "the gate and its clamp with the hydrostatic force rho g H^2/2; the free end moves downstream and up, and\n"
                           "its rise at the largest deflection is the shortening of an inextensible cantilever: between the static\n"
                           "elastica's for a uniform and for a tip load at that deflection (10 percent margin).\n"
                           "Printed as information: the peak displacements and their times.\n"
                           "Options: -rift_gate_* (scene; -rift_gate_nt particles through the gate), -rift_rock_E|nu|rho0 (rubber),\n"
                           "  -gate_csv FILE (default gate_tip.csv, 'none' to skip), -gate_csv_interval 1e-3 (s between CSV lines),\n"
                           "  -gate_check_interval 500 (steps between state checks), -gate_inside 0.5 (dp).\n";
#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <algorithm>
#include <vector>
#include <cstdio>

typedef struct {
  PetscReal               dp, inside, csv_dt, tcsv;
  PetscInt                every, nonfinite, nclose_max, nwater0;
  PetscReal               mwater0, dmin_min;
  std::vector<PetscInt64> tip;                           /* global ids of the free end's row (sorted) */
  PetscReal               x0[2];                         /* its mean position at the start */
  PetscReal               dxmax, tdxmax, dyatdxmax, dymax, tdymax, dxmin, dymin;
  PetscReal               t1, px1, rx1;                  /* first step: time, gate momentum, clamp reaction */
  PetscInt                nstep1;
  FILE                   *csv;
} Ctx;

/* Static elastica of a cantilever of unit length hanging from its clamp, under a horizontal load of
   fixed direction: at its tip (tip = true, P L^2/EI = lam) or uniform over its length (q L^3/EI =
   lam).  theta(s) is the angle from the vertical, theta' = M/EI, solved by damped fixed-point
   iteration on n nodes.  Returns the tip's horizontal deflection d and its rise (shortening) u. */
static void Elastica(PetscBool tip, PetscReal lam, PetscReal *d, PetscReal *u)
{
  const PetscInt         n = 400;
  const PetscReal        ds = 1.0 / (n - 1);
  std::vector<PetscReal> th(n, 0.0), x(n), y(n), M(n), cy(n);
  for (PetscInt it = 0; it < 400; it++) {
    x[0] = y[0] = cy[0] = 0;
    for (PetscInt k = 1; k < n; k++) {
      const PetscReal a = 0.5 * (th[k] + th[k - 1]);
      x[k]  = x[k - 1] + std::sin(a) * ds, y[k] = y[k - 1] + std::cos(a) * ds;
      cy[k] = cy[k - 1] + 0.5 * (y[k] + y[k - 1]) * ds;
    }
    for (PetscInt k = 0; k < n; k++) M[k] = tip ? lam * (y[n - 1] - y[k]) : lam * ((cy[n - 1] - cy[k]) - y[k] * (1 - k * ds));
    PetscReal tk = 0;
    for (PetscInt k = 1; k < n; k++) {
      tk += 0.5 * (M[k] + M[k - 1]) * ds;
      th[k] = 0.5 * th[k] + 0.5 * tk;
    }
  }
  *d = x[n - 1], *u = 1 - y[n - 1];
}

/* the elastica's rise u/l at the tip deflection d/l (bisection on the load); -1 if out of reach */
static PetscReal ElasticaRise(PetscBool tip, PetscReal dl)
{
  PetscReal lo = 0, hi = tip ? 4.0 : 12.0, d, u;
  Elastica(tip, hi, &d, &u);
  if (dl <= 0 || dl > d) return -1;
  for (PetscInt k = 0; k < 40; k++) {
    const PetscReal mid = 0.5 * (lo + hi);
    Elastica(tip, mid, &d, &u);
    if (d < dl) lo = mid;
    else hi = mid;
  }
  Elastica(tip, 0.5 * (lo + hi), &d, &u);
  return u;
}

/* mean position of the tip particles, summed in global-id order (the same on any rank count) */
static PetscErrorCode TipPosition(Rift rift, Ctx *c, PetscReal xm[2])
{
  PetscInt          n, bs, xo;
  const PetscReal  *x;
  const PetscInt64 *gid;
  PetscMPIInt       size;
  std::vector<PetscReal> loc; /* gid, x, y */

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (std::binary_search(c->tip.begin(), c->tip.end(), gid[i])) loc.push_back((PetscReal)gid[i]), loc.push_back(x[(size_t)i * bs + xo]), loc.push_back(x[(size_t)i * bs + xo + 1]);
  PetscCall(RiftRestoreState(rift, &x));
  std::vector<PetscMPIInt> cnt(size), dsp(size);
  PetscMPIInt              mine = (PetscMPIInt)loc.size(), tot = 0;
  PetscCallMPI(MPI_Allgather(&mine, 1, MPI_INT, cnt.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  for (PetscMPIInt r = 0; r < size; r++) dsp[r] = tot, tot += cnt[r];
  std::vector<PetscReal> all((size_t)tot);
  PetscCallMPI(MPI_Allgatherv(loc.data(), mine, MPIU_REAL, all.data(), cnt.data(), dsp.data(), MPIU_REAL, PETSC_COMM_WORLD));
  const PetscInt          k = tot / 3;
  std::vector<PetscInt>   ord((size_t)k);
  for (PetscInt j = 0; j < k; j++) ord[j] = j;
  std::sort(ord.begin(), ord.end(), [&](PetscInt p, PetscInt q) { return all[3 * p] < all[3 * q]; });
  PetscCheck(k == (PetscInt)c->tip.size(), PETSC_COMM_WORLD, PETSC_ERR_PLIB, "Found %" PetscInt_FMT " of the %d particles of the gate's free end", k, (int)c->tip.size());
  xm[0] = xm[1] = 0;
  for (PetscInt j = 0; j < k; j++) xm[0] += all[3 * ord[j] + 1], xm[1] += all[3 * ord[j] + 2];
  xm[0] /= k, xm[1] /= k;
  PetscFunctionReturn(0);
}

/* the lowest row of the free gate (rock of motion group 0): every rank learns every id */
static PetscErrorCode PickTip(Rift rift, Ctx *c)
{
  PetscInt          n, bs, xo;
  const PetscReal  *x;
  const PetscInt   *ph;
  const PetscInt64 *gid;
  PetscMPIInt       size;
  PetscReal         ylo = PETSC_MAX_REAL, ymin;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  std::vector<PetscInt> grp((size_t)n);
  PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_ROCK && grp[i] == 0) ylo = PetscMin(ylo, x[(size_t)i * bs + xo + 1]);
  PetscCallMPI(MPI_Allreduce(&ylo, &ymin, 1, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
  std::vector<PetscInt64> mine;
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_ROCK && grp[i] == 0 && x[(size_t)i * bs + xo + 1] < ymin + 0.5 * c->dp) mine.push_back(gid[i]);
  PetscCall(RiftRestoreState(rift, &x));
  std::vector<PetscMPIInt> cnt(size), dsp(size);
  PetscMPIInt              nm = (PetscMPIInt)mine.size(), tot = 0;
  PetscCallMPI(MPI_Allgather(&nm, 1, MPI_INT, cnt.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  for (PetscMPIInt r = 0; r < size; r++) dsp[r] = tot, tot += cnt[r];
  c->tip.resize((size_t)tot);
  PetscCallMPI(MPI_Allgatherv(mine.data(), nm, MPIU_INT64, c->tip.data(), cnt.data(), dsp.data(), MPIU_INT64, PETSC_COMM_WORLD));
  std::sort(c->tip.begin(), c->tip.end());
  PetscCheck(tot > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "The scene has no free gate particles (rock of motion group 0)");
  PetscFunctionReturn(0);
}

/* horizontal momentum of the free gate (sum over ranks) */
static PetscErrorCode GateMomentum(Rift rift, PetscReal *px)
{
  PetscInt         n, bs, vo;
  const PetscReal *x, *m;
  const PetscInt  *ph;
  PetscReal        l = 0;

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, NULL, &vo, NULL));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &m));
  std::vector<PetscInt> grp((size_t)n);
  PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (ph[i] == RIFT_PHASE_ROCK && grp[i] == 0) l += m[i] * x[(size_t)i * bs + vo];
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(&l, px, 1, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscFunctionReturn(0);
}

/* the state checks: non-finite values, water count and mass, the water particle nearest to the
   rubber (gate and clamp: their positions are gathered on every rank, a few hundred) */
static PetscErrorCode Checks(Rift rift, Ctx *c, PetscInt *nwater, PetscReal *mwater, PetscInt *nclose, PetscReal *dmin, PetscInt *nonfinite)
{
  PetscInt         n, bs, xo;
  const PetscReal *x, *m;
  const PetscInt  *ph;
  PetscMPIInt      size;
  PetscReal        ls[2] = {0, 0}, gs[2];
  PetscInt         nf = 0, lc = 0;
  std::vector<PetscReal> rl;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetPhases(rift, &ph));
  PetscCall(RiftGetMasses(rift, &m));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt k = 0; k < bs; k++)
      if (!std::isfinite(x[(size_t)i * bs + k])) nf++;
    if (ph[i] == RIFT_PHASE_WATER) ls[0] += 1, ls[1] += m[i];
    if (ph[i] == RIFT_PHASE_ROCK) rl.push_back(x[(size_t)i * bs + xo]), rl.push_back(x[(size_t)i * bs + xo + 1]);
  }
  std::vector<PetscMPIInt> cnt(size), dsp(size);
  PetscMPIInt              mine = (PetscMPIInt)rl.size(), tot = 0;
  PetscCallMPI(MPI_Allgather(&mine, 1, MPI_INT, cnt.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  for (PetscMPIInt r = 0; r < size; r++) dsp[r] = tot, tot += cnt[r];
  std::vector<PetscReal> rx((size_t)tot);
  PetscCallMPI(MPI_Allgatherv(rl.data(), mine, MPIU_REAL, rx.data(), cnt.data(), dsp.data(), MPIU_REAL, PETSC_COMM_WORLD));
  PetscReal d2min = PETSC_MAX_REAL, lim2 = c->inside * c->inside * c->dp * c->dp;
  for (PetscInt i = 0; i < n; i++) {
    if (ph[i] != RIFT_PHASE_WATER) continue;
    const PetscReal xi = x[(size_t)i * bs + xo], yi = x[(size_t)i * bs + xo + 1];
    PetscReal       d2 = PETSC_MAX_REAL;
    for (PetscMPIInt k = 0; k < tot / 2; k++) {
      const PetscReal dx = rx[2 * k] - xi, dy = rx[2 * k + 1] - yi;
      d2 = PetscMin(d2, dx * dx + dy * dy);
    }
    if (d2 < lim2) lc++;
    d2min = PetscMin(d2min, d2);
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(ls, gs, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&nf, nonfinite, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&lc, nclose, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&d2min, dmin, 1, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
  *dmin   = std::sqrt(*dmin) / c->dp;
  *nwater = (PetscInt)gs[0], *mwater = gs[1];
  PetscFunctionReturn(0);
}

static PetscErrorCode GateMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Ctx      *c = (Ctx *)ctx;
  PetscReal xm[2], f[2];

  PetscFunctionBegin;
  if (step == 0) {
    PetscCall(PickTip(rift, c));
    PetscCall(TipPosition(rift, c, c->x0));
  }
  PetscCall(TipPosition(rift, c, xm));
  PetscCall(RiftRockGetReaction(rift, 1, f)); /* what the water and the gate push on the clamp */
  const PetscReal dx = xm[0] - c->x0[0], dy = xm[1] - c->x0[1];
  if (dx > c->dxmax) c->dxmax = dx, c->tdxmax = t, c->dyatdxmax = dy;
  if (dy > c->dymax) c->dymax = dy, c->tdymax = t;
  c->dxmin = PetscMin(c->dxmin, dx), c->dymin = PetscMin(c->dymin, dy);
  if (step == 1) { /* the force of the still hydrostatic water: the clamp's reaction and the gate's momentum rate */
    PetscCall(GateMomentum(rift, &c->px1));
    c->t1 = t, c->rx1 = f[0];
  }
  if (c->csv && t >= c->tcsv - 1e-12) {
    PetscCall(PetscFPrintf(PETSC_COMM_WORLD, c->csv, "%.6e,%.6e,%.6e,%.6e\n", (double)t, (double)dx, (double)dy, (double)f[0]));
    c->tcsv += c->csv_dt;
  }
  if (step % c->every == 0) {
    PetscInt  nw, ncl, nf;
    PetscReal mw, dmin;
    PetscCall(Checks(rift, c, &nw, &mw, &ncl, &dmin, &nf));
    if (step == 0) c->nwater0 = nw, c->mwater0 = mw;
    c->nclose_max = PetscMax(c->nclose_max, ncl), c->dmin_min = PetscMin(c->dmin_min, dmin), c->nonfinite += nf;
    PetscCheck(nf == 0, PETSC_COMM_WORLD, PETSC_ERR_FP, "Non-finite state values (%" PetscInt_FMT ") at step %" PetscInt_FMT ", t = %g", nf, step, (double)t);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift             rift;
  Ctx              c;
  PetscReal        dp, h, rho0, c0, g[2], tend;
  PetscInt         steps, N;
  PetscLogDouble   w0, w1;
  PetscMPIInt      size;
  RiftRockMaterial m;
  char             csv[PETSC_MAX_PATH_LEN] = "gate_tip.csv";
  PetscBool        none;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  c.inside = 0.5, c.csv_dt = 1e-3, c.tcsv = 0, c.every = 500, c.nonfinite = 0, c.nclose_max = 0, c.nwater0 = 0, c.mwater0 = 0, c.dmin_min = PETSC_MAX_REAL;
  c.dxmax = c.dymax = -PETSC_MAX_REAL, c.dxmin = c.dymin = PETSC_MAX_REAL, c.tdxmax = c.tdymax = c.dyatdxmax = 0;
  c.t1 = c.px1 = c.rx1 = 0, c.csv = NULL;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-gate_csv", csv, sizeof(csv), NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-gate_csv_interval", &c.csv_dt, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-gate_check_interval", &c.every, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-gate_inside", &c.inside, NULL));
  PetscCheck(c.csv_dt > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-gate_csv_interval %g must be positive (seconds between CSV lines)", (double)c.csv_dt);
  PetscCheck(c.every >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-gate_check_interval %" PetscInt_FMT " must be positive (steps between state checks)", c.every);
  PetscCheck(c.inside > 0 && c.inside < 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-gate_inside %g must lie in (0, 1) (distance in dp below which a water particle is inside the rubber)", (double)c.inside);

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEGATE));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  PetscCall(RiftWaterGetReference(rift, &rho0, &c0));
  PetscCall(RiftGetGravity(rift, g));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  c.dp = dp;

  /* the geometry the scene built, from the particles: water column, gate (free) and clamp */
  PetscInt  cnt[3];
  PetscReal wtop, gbot, gtop, gxl, gxr, mg;
  {
    PetscInt         n, bs, xo, lc[3] = {0, 0, 0};
    const PetscReal *x, *ms;
    const PetscInt  *ph;
    PetscReal        lmax[4] = {-PETSC_MAX_REAL, -PETSC_MAX_REAL, -PETSC_MAX_REAL, -PETSC_MAX_REAL}, lmin[2] = {PETSC_MAX_REAL, PETSC_MAX_REAL}, gmax[4], gmin[2], lm = 0;
    PetscCall(RiftGetLocalSize(rift, &n));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
    PetscCall(RiftGetPhases(rift, &ph));
    PetscCall(RiftGetMasses(rift, &ms));
    std::vector<PetscInt> grp((size_t)n);
    PetscCall(RiftRockGetBodies(rift, NULL, grp.data()));
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < n; i++) {
      const PetscReal xx = x[(size_t)i * bs + xo], yy = x[(size_t)i * bs + xo + 1];
      if (ph[i] == RIFT_PHASE_WATER) lc[0]++, lmax[0] = PetscMax(lmax[0], yy);
      if (ph[i] == RIFT_PHASE_ROCK && grp[i] == 0) lc[1]++, lm += ms[i], lmax[1] = PetscMax(lmax[1], yy), lmax[2] = PetscMax(lmax[2], xx), lmin[0] = PetscMin(lmin[0], yy), lmin[1] = PetscMin(lmin[1], xx);
      if (ph[i] == RIFT_PHASE_ROCK && grp[i] == 1) lc[2]++;
    }
    PetscCall(RiftRestoreState(rift, &x));
    PetscCallMPI(MPI_Allreduce(lc, cnt, 3, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(lmax, gmax, 4, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(lmin, gmin, 2, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Allreduce(&lm, &mg, 1, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
    wtop = gmax[0] + 0.5 * dp, gtop = gmax[1] + 0.5 * dp, gbot = gmin[0] - 0.5 * dp, gxl = gmin[1] - 0.5 * dp, gxr = gmax[2] + 0.5 * dp;
  }
  PetscBool mirror; /* with -rift_rock_clamp_mirror the gate is clamped at the held row, dp/2 inside the clamp (docs/bending.md) */
  PetscCall(RiftRockGetClampMirror(rift, &mirror));
  const PetscReal lfree = gtop - gbot + (mirror ? 0.5 * dp : 0.0), th = gxr - gxl, gg = PetscAbsReal(g[1]);

  PetscCall(PetscStrcmp(csv, "none", &none));
  if (!none) PetscCall(RiftCSVOpen(PETSC_COMM_WORLD, csv, "t,tip_dx,tip_dy,clamp_fx", &c.csv));
  PetscCall(RiftMonitorSet(rift, GateMonitor, &c, NULL));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Elastic gate (Antoci et al. 2007): water %.4g x %.4g m, gate %.4g m free (from %.3g m) x %.4g m, dp %.4g mm (t/dp = %.0f), h/dp %.3g, %d rank%s\n", (double)gxl, (double)wtop, (double)lfree, (double)gbot, (double)th, (double)(1e3 * dp), (double)(th / dp), (double)(h / dp), size, size > 1 ? "s" : ""));
  if (mirror) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mirror clamp: the free length is from the held row, %.4g m\n", (double)lfree));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particles: %" PetscInt_FMT " water, %" PetscInt_FMT " gate (free), %" PetscInt_FMT " clamp; rubber rho %.4g kg/m^3, E %.4g MPa, nu %.3g; water c0 %.4g m/s\n", cnt[0], cnt[1], cnt[2], (double)m.rho0, (double)(m.E / 1e6), (double)m.nu, (double)c0));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &tend));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  {
    PetscInt  nw, ncl, nf;
    PetscReal mw, dmin;
    PetscCall(Checks(rift, &c, &nw, &mw, &ncl, &dmin, &nf));
    c.nclose_max = PetscMax(c.nclose_max, ncl), c.dmin_min = PetscMin(c.dmin_min, dmin), c.nonfinite += nf;
    if (c.csv) fclose(c.csv);

    /* hydrostatic force at release on the gate (gbot..gtop) and on the clamp (gtop..wtop) */
    const PetscReal Ftot = 0.5 * rho0 * gg * (wtop - gbot) * (wtop - gbot), Fcl = 0.5 * rho0 * gg * (wtop - gtop) * (wtop - gtop), Fg = Ftot - Fcl;
    const PetscReal fg1 = c.t1 > 0 ? c.px1 / c.t1 : 0, fcl1 = c.rx1, ftot1 = fg1 + fcl1, eF = (ftot1 - Ftot) / Ftot;
    const PetscReal uuni = ElasticaRise(PETSC_FALSE, c.dxmax / lfree) * lfree, utip = ElasticaRise(PETSC_TRUE, c.dxmax / lfree) * lfree;
    PetscInt64 nrem; /* water that splashed out through the tank's open faces (docs/boundaries.md) counts as kept */
    PetscReal  mrem;
    PetscCall(RiftGetRemoved(rift, RIFT_PHASE_WATER, &nrem, &mrem));
    const PetscBool okf = (PetscBool)(c.nonfinite == 0), okm = (PetscBool)(nw + nrem == c.nwater0 && PetscAbsReal(mw + mrem - c.mwater0) <= 1e-12 * c.mwater0), okin = (PetscBool)(c.nclose_max == 0);
    const PetscBool okF = (PetscBool)(PetscAbsReal(eF) <= 0.03), okdir = (PetscBool)(c.dxmax > 0.1 * lfree && c.dymax > 0 && c.dxmin > -0.5 * dp), okr = (PetscBool)(uuni > 0 && utip > 0 && c.dyatdxmax >= 0.9 * uuni && c.dyatdxmax <= 1.1 * utip);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "run: t = %.3g s, %" PetscInt_FMT " particles\n", (double)tend, N));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: no non-finite state value: %s\n", okf ? "PASS" : "FAIL"));
    char removed[128] = "";
    if (nrem) PetscCall(PetscSNPrintf(removed, sizeof(removed), " plus %.6e kg/m (%" PetscInt64_FMT ") removed through the open faces", (double)mrem, nrem));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: water mass %.6e kg/m (%" PetscInt_FMT " particles) at the start, %.6e kg/m (%" PetscInt_FMT ") at the end%s: %s\n", (double)c.mwater0, c.nwater0, (double)mw, nw, removed, okm ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: no water within %.2g dp of the rubber (closest %.2f dp): %s\n", (double)c.inside, (double)c.dmin_min, okin ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: force of the water at release %.4g N/m (gate %.4g from its momentum after the first step, clamp %.4g) vs rho g H^2/2 = %.4g N/m (gate %.4g, clamp %.4g): error %+.2f %% (tolerance 3 %%): %s\n", (double)ftot1, (double)fg1, (double)fcl1, (double)Ftot, (double)Fg, (double)Fcl, (double)(100 * eF), okF ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: the free end moves downstream and up: largest dx %.4f m (> 0.1 l), dy %.4f m (> 0), never upstream (smallest dx %+.1e m > -dp/2): %s\n", (double)c.dxmax, (double)c.dymax, (double)c.dxmin, okdir ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "check: rise of the free end at its largest deflection d = %.4f m (d/l = %.3f): %.4f m, an inextensible gate: between the static elastica's %.4f m (uniform load) and %.4f m (tip load), 10 %% margin (small deflections: 0.6 d^2/l = %.4f m): %s\n", (double)c.dxmax, (double)(c.dxmax / lfree), (double)c.dyatdxmax, (double)uuni, (double)utip, (double)(0.6 * c.dxmax * c.dxmax / lfree), okr ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "free end (information): peak horizontal displacement %.4f m at t = %.3f s, peak vertical %.4f m at t = %.3f s\n", (double)c.dxmax, (double)c.tdxmax, (double)c.dymax, (double)c.tdymax));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT dxmax=%.6e tdxmax=%.6e dymax=%.6e tdymax=%.6e force_error=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f gate_mass=%.6e\n", (double)c.dxmax, (double)c.tdxmax, (double)c.dymax, (double)c.tdymax, (double)eF, N, steps, (double)(w1 - w0), (double)mg));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
