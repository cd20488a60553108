static const char help[] = "Rock stability cases (docs/validation.md): -case rings | blocks | tension.\n"
                           "  rings:   colliding rubber rings bounce and separate, no particle leaves its ring, energy never grows\n"
                           "  blocks:  broken blocks fall on a fixed floor: contact time-step limit binding, energy never grows,\n"
                           "           overlap bounded, everything settles\n"
                           "  tension: a plate pulled apart: no clumping (minimum pair distance, nearest-neighbour distances)\n"
                           "Options: -every N (pair checks every N steps, default 10), -energy_tol, -overlap_tol (dp), -settle_tol,\n"
                           "-clump_tol (dp), -nn_tol, -expect_clumping (tension: assert that clumping happens instead).\n";

#include <rift.h>
#include <algorithm>
#include <cstring>
#include <cmath>
#include <map>
#include <vector>

typedef struct {
  PetscInt64 gid;
  double     x[2], v[2];
  PetscInt   body, group;
} P;

/* every particle on every rank, sorted by global id (small cases only) */
static PetscErrorCode Gather(Rift rift, std::vector<P> &all)
{
  const PetscReal  *x;
  const PetscInt64 *gid;
  PetscInt          n, bs, xo, vo;
  std::vector<double> loc;
  std::vector<PetscInt> body, group;
  PetscMPIInt       size, nl;

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  body.resize(n), group.resize(n);
  PetscCall(RiftRockGetBodies(rift, body.data(), group.data()));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, &vo, NULL));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *xi = x + (size_t)i * bs;
    const double     r[7] = {(double)gid[i], xi[xo], xi[xo + 1], xi[vo], xi[vo + 1], (double)body[i], (double)group[i]};
    loc.insert(loc.end(), r, r + 7);
  }
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  std::vector<PetscMPIInt> cnt(size), dsp(size);
  nl = (PetscMPIInt)loc.size();
  PetscCallMPI(MPI_Allgather(&nl, 1, MPI_INT, cnt.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  PetscMPIInt tot = 0;
  for (PetscMPIInt r = 0; r < size; r++) dsp[r] = tot, tot += cnt[r];
  std::vector<double> glob(tot);
  PetscCallMPI(MPI_Allgatherv(loc.data(), nl, MPI_DOUBLE, glob.data(), cnt.data(), dsp.data(), MPI_DOUBLE, PETSC_COMM_WORLD));
  all.resize(tot / 7);
  for (size_t k = 0; k < all.size(); k++) {
    const double *r = &glob[7 * k];
    all[k]          = {(PetscInt64)r[0], {r[1], r[2]}, {r[3], r[4]}, (PetscInt)r[5], (PetscInt)r[6]};
  }
  std::sort(all.begin(), all.end(), [](const P &a, const P &b) { return a.gid < b.gid; });
  PetscFunctionReturn(0);
}

/* calls f(i, j, r) for every pair i < j closer than rmax (cell list) */
template <class F>
static void Pairs(const std::vector<P> &p, double rmax, F f)
{
  std::map<std::pair<long, long>, std::vector<size_t>> cells;
  for (size_t i = 0; i < p.size(); i++) cells[{(long)std::floor(p[i].x[0] / rmax), (long)std::floor(p[i].x[1] / rmax)}].push_back(i);
  for (const auto &c : cells)
    for (long dx = -1; dx <= 1; dx++)
      for (long dy = -1; dy <= 1; dy++) {
        auto it = cells.find({c.first.first + dx, c.first.second + dy});
        if (it == cells.end()) continue;
        for (size_t i : c.second)
          for (size_t j : it->second) {
            if (j <= i) continue;
            const double ex = p[i].x[0] - p[j].x[0], ey = p[i].x[1] - p[j].x[1], r = std::sqrt(ex * ex + ey * ey);
            if (r < rmax) f(i, j, r);
          }
      }
}

typedef struct {
  PetscInt  kase, every;
  PetscReal dp, E0, Emin, rise, Emax, kemax, ke, dtmin, dtmax;
  /* rings */
  PetscReal rmin[2], rmax[2], nnmax;
  /* blocks */
  PetscReal overlap;
  /* tension */
  PetscReal pairmin, nnratio;
  std::vector<double> nn0;
} Mon;

static PetscErrorCode NearestNeighbour(const std::vector<P> &p, double rmax, PetscBool samebody, std::vector<double> &nn)
{
  PetscFunctionBegin;
  nn.assign(p.size(), rmax);
  Pairs(p, rmax, [&](size_t i, size_t j, double r) {
    if (samebody && p[i].body != p[j].body) return;
    nn[i] = std::min(nn[i], r), nn[j] = std::min(nn[j], r);
  });
  PetscFunctionReturn(0);
}

static PetscErrorCode Monitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Mon      *m = (Mon *)ctx;
  PetscReal ke, pe, el, ct, E, dt;
  TS        ts;

  PetscFunctionBegin;
  (void)t;
  PetscCall(RiftComputeEnergy(rift, &ke, &pe));
  PetscCall(RiftRockComputeEnergy(rift, &el, &ct));
  E = ke + pe + el + ct;
  if (step == 0) m->E0 = m->Emin = m->Emax = E;
  m->rise  = PetscMax(m->rise, E - m->Emin); /* growth above the lowest energy so far */
  m->Emin  = PetscMin(m->Emin, E);
  m->Emax  = PetscMax(m->Emax, E);
  m->kemax = PetscMax(m->kemax, ke);
  m->ke    = ke;
  PetscCall(RiftGetTS(rift, &ts));
  PetscCall(TSGetTimeStep(ts, &dt));
  if (step > 0) m->dtmin = PetscMin(m->dtmin, dt), m->dtmax = PetscMax(m->dtmax, dt);
  if (step % m->every) PetscFunctionReturn(0);
  std::vector<P> p;
  PetscCall(Gather(rift, p));
  if (m->kase == 0) { /* rings: radial distance of every particle from its ring's centre of mass */
    double c[2][3] = {{0}};
    for (const P &q : p) c[q.body][0] += q.x[0], c[q.body][1] += q.x[1], c[q.body][2] += 1;
    for (const P &q : p) {
      const double r = std::hypot(q.x[0] - c[q.body][0] / c[q.body][2], q.x[1] - c[q.body][1] / c[q.body][2]);
      m->rmin[q.body] = PetscMin(m->rmin[q.body], r), m->rmax[q.body] = PetscMax(m->rmax[q.body], r);
    }
    std::vector<double> nn;
    PetscCall(NearestNeighbour(p, 3 * m->dp, PETSC_TRUE, nn));
    for (double d : nn) m->nnmax = PetscMax(m->nnmax, d);
    Pairs(p, 3 * m->dp, [&](size_t i, size_t j, double r) {
      if (p[i].body == p[j].body) m->pairmin = PetscMin(m->pairmin, r); /* clumping inside a ring */
      else m->overlap = PetscMax(m->overlap, m->dp - r);                /* contact overlap between the rings */
    });
  } else if (m->kase == 1) { /* blocks: overlap of contact pairs (different bodies; r_c = dp) */
    Pairs(p, m->dp, [&](size_t i, size_t j, double r) {
      if (p[i].body == p[j].body || (p[i].group && p[j].group)) return;
      m->overlap = PetscMax(m->overlap, m->dp - r);
    });
  } else { /* tension: smallest pair distance and nearest-neighbour distance against the start */
    std::vector<double> nn;
    PetscCall(NearestNeighbour(p, 3 * m->dp, PETSC_FALSE, nn));
    if (m->nn0.empty()) m->nn0 = nn;
    for (size_t i = 0; i < nn.size(); i++) m->pairmin = PetscMin(m->pairmin, nn[i]), m->nnratio = PetscMin(m->nnratio, nn[i] / m->nn0[i]);
  }
  PetscFunctionReturn(0);
}

static void Centres(const std::vector<P> &p, double v[2][2], double x[2][2])
{
  double s[2] = {0, 0};
  for (int b = 0; b < 2; b++) v[b][0] = v[b][1] = x[b][0] = x[b][1] = 0;
  for (const P &q : p) {
    if (q.body > 1) continue;
    for (int d = 0; d < 2; d++) v[q.body][d] += q.v[d], x[q.body][d] += q.x[d];
    s[q.body] += 1;
  }
  for (int b = 0; b < 2; b++)
    for (int d = 0; d < 2; d++) v[b][d] /= s[b], x[b][d] /= s[b];
}

int main(int argc, char **argv)
{
  const char *const cases[] = {"rings", "blocks", "tension"};
  PetscInt          kase    = 0;
  PetscReal         etol = 0.01, otol = 0.2, stol = 1e-3, ctol = 0.5, nntol = 0.8, dp, h, t;
  PetscBool         expect_clump = PETSC_FALSE;
  Rift              rift;
  Mon               m = {};
  PetscInt          N, steps, nfail = 0;
  PetscLogDouble    w0, w1;
  PetscMPIInt       size;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetEList(NULL, NULL, "-case", cases, 3, &kase, NULL));
  m.kase  = kase;
  m.every = 10;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-every", &m.every, NULL));
  PetscCheck(m.every >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-every %" PetscInt_FMT " must be at least 1", m.every);
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-energy_tol", &etol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-overlap_tol", &otol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-settle_tol", &stol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-clump_tol", &ctol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-nn_tol", &nntol, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-expect_clumping", &expect_clump, NULL));

  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, cases[kase]));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetGlobalSize(rift, &N));
  m.dp = dp, m.dtmin = PETSC_MAX_REAL, m.rmin[0] = m.rmin[1] = PETSC_MAX_REAL, m.pairmin = PETSC_MAX_REAL, m.nnratio = PETSC_MAX_REAL;
  std::vector<P> p0;
  PetscCall(Gather(rift, p0));
  PetscCall(RiftMonitorSet(rift, Monitor, &m, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  std::vector<P> p1;
  PetscCall(Gather(rift, p1));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Stability case %s: %" PetscInt_FMT " particles, dp %g, t = %.4g, %" PetscInt_FMT " steps (dt %.3g to %.3g), %d rank%s, wall %.1f s\n", cases[kase], N, (double)dp, (double)t, steps, (double)m.dtmin, (double)m.dtmax, size, size > 1 ? "s" : "", (double)(w1 - w0)));
  auto check = [&](PetscBool ok) {
    if (!ok) nfail++;
    return ok ? "PASS" : "FAIL";
  };

  if (kase == 0) {
    RiftRockMaterial mat;
    PetscReal        rin = 0.03, rout = 0.04;
    PetscCall(RiftRockGetMaterial(rift, &mat));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_rings_rin", &rin, NULL));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_rings_rout", &rout, NULL));
    double v0[2][2], x0[2][2], v1[2][2], x1[2][2];
    Centres(p0, v0, x0);
    Centres(p1, v1, x1);
    const double vr0 = v1[0][0] - v1[1][0], vi = v0[0][0] - v0[1][0];
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "relative velocity %.4g -> %.4g m/s (ratio %.3f), centres %.4f apart at the end: %s\n", vi, vr0, vr0 / vi, x1[1][0] - x1[0][0], check((PetscBool)(vr0 * vi < 0 && x1[1][0] - x1[0][0] > x0[1][0] - x0[0][0] - 1e-3 * rout))));
    const PetscReal w = rout - rin, lo = rin - w, hi = rout + w;
    double          fr[2] = {1e300, 0};
    for (const P &q : p1) {
      const double r = std::hypot(q.x[0] - x1[q.body][0], q.x[1] - x1[q.body][1]);
      fr[0] = PetscMin(fr[0], r), fr[1] = PetscMax(fr[1], r);
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "radial distance from the ring's centre during the run [%.4f, %.4f] (flattened in the impact); at the end [%.4f, %.4f] (ring [%.3f, %.3f], bound [%.3f, %.3f]): %s\n", (double)PetscMin(m.rmin[0], m.rmin[1]), (double)PetscMax(m.rmax[0], m.rmax[1]), fr[0], fr[1], (double)rin, (double)rout, (double)lo, (double)hi, check((PetscBool)(fr[0] >= lo && fr[1] <= hi))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "largest contact overlap between the rings %.3f dp (bound %.2f dp): %s\n", (double)(m.overlap / dp), (double)otol, check((PetscBool)(m.overlap <= otol * dp))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "no fragments: largest distance to the nearest particle of the same ring %.3f dp (bound 1.5 dp): %s\n", (double)(m.nnmax / dp), check((PetscBool)(m.nnmax <= 1.5 * dp))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "no clumping: smallest pair distance %.3f dp (bound %.2f dp): %s\n", (double)(m.pairmin / dp), (double)ctol, check((PetscBool)(m.pairmin >= ctol * dp))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "energy (kinetic + elastic + contact): E0 %.4g, max %+.2e E0 (tolerance %.0e): %s\n", (double)m.E0, (double)((m.Emax - m.E0) / m.E0), (double)etol, check((PetscBool)(m.Emax <= (1 + etol) * m.E0))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  largest rise above the running minimum %.2e E0 (the SPH elastic energy is no exact discrete invariant; bound %.0e): %s; end %.3f E0\n", (double)(m.rise / m.E0), (double)(5 * etol), check((PetscBool)(m.rise <= 5 * etol * m.E0)), (double)(m.Emin / m.E0)));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT case=rings ratio=%.6e overlap=%.6e rise=%.6e rmin=%.6e rmax=%.6e nnmax=%.6e pairmin=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", vr0 / vi, (double)(m.overlap / dp), (double)(m.rise / m.E0), (double)PetscMin(m.rmin[0], m.rmin[1]), (double)PetscMax(m.rmax[0], m.rmax[1]), (double)(m.nnmax / dp), (double)(m.pairmin / dp), N, steps, (double)(w1 - w0)));
  } else if (kase == 1) {
    /* the two time-step limits (docs/physics.md §6), from the scene's defaults and the options */
    RiftRockMaterial mat;
    PetscReal        knf = 5.0, kn = 0, cdt = 0.2, cfl = 0.25;
    PetscCall(RiftRockGetMaterial(rift, &mat));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_blocks_kn", &knf, NULL));
    kn = knf * mat.E / dp;
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_contact_kn", &kn, NULL));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_contact_cdt", &cdt, NULL));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_cfl", &cfl, NULL));
    const PetscReal K = mat.E / (3 * (1 - 2 * mat.nu)), G = mat.E / (2 * (1 + mat.nu)), c = std::sqrt((K + 4 * G / 3) / mat.rho0);
    const PetscReal dtc = cdt * std::sqrt(mat.rho0 * dp * dp / (kn * dp)), dtcfl = cfl * h / c;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "time-step limits: contact %.3g s, CFL (at rest) %.3g s; steps taken %.3g to %.3g s: contact limit binding: %s\n", (double)dtc, (double)dtcfl, (double)m.dtmin, (double)m.dtmax, check((PetscBool)(dtc < dtcfl && m.dtmax <= dtc * (1 + 1e-6) && m.dtmax >= 0.99 * dtc))));
    const PetscReal Escale = m.E0 - m.Emin; /* the energy released by the fall */
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "energy (kinetic + potential + elastic + contact): released %.4g J/m, largest rise above the running minimum %.2e of it (tolerance %.0e): %s\n", (double)Escale, (double)(m.rise / Escale), (double)etol, check((PetscBool)(m.rise <= etol * Escale))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "largest contact overlap r_c - r %.3f dp (bound %.2f dp): %s\n", (double)(m.overlap / dp), (double)otol, check((PetscBool)(m.overlap <= otol * dp))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "settled: kinetic energy at the end %.2e of its peak %.4g J/m (tolerance %.0e): %s\n", (double)(m.ke / m.kemax), (double)m.kemax, (double)stol, check((PetscBool)(m.ke <= stol * m.kemax))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT case=blocks dtc=%.6e dtcfl=%.6e rise=%.6e overlap=%.6e ke=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)dtc, (double)dtcfl, (double)(m.rise / Escale), (double)(m.overlap / dp), (double)(m.ke / m.kemax), N, steps, (double)(w1 - w0)));
  } else {
    double xl[2] = {1e300, -1e300}, xr[2] = {1e300, -1e300};
    for (const P &q : p0) xl[0] = PetscMin(xl[0], q.x[0]), xl[1] = PetscMax(xl[1], q.x[0]);
    for (const P &q : p1) xr[0] = PetscMin(xr[0], q.x[0]), xr[1] = PetscMax(xr[1], q.x[0]);
    const double strain = (xr[1] - xr[0]) / (xl[1] - xl[0]) - 1;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "overall strain %.4f\n", strain));
    const PetscBool clump = (PetscBool)(m.pairmin < ctol * dp || m.nnratio < nntol);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "smallest pair distance %.3f dp (bound %.2f dp), smallest nearest-neighbour distance against the start %.3f (bound %.2f): %s%s\n", (double)(m.pairmin / dp), (double)ctol, (double)m.nnratio, (double)nntol, clump ? "clumping" : "no clumping", expect_clump ? " (expected clumping)" : ""));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "tension: %s\n", check((PetscBool)(clump == expect_clump))));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT case=tension strain=%.6e pairmin=%.6e nnratio=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", strain, (double)(m.pairmin / dp), (double)m.nnratio, N, steps, (double)(w1 - w0)));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "stability %s: %s\n", cases[kase], nfail ? "FAIL" : "PASS"));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
