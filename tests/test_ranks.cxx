static const char help[] = "Same answer on any number of ranks, and restarts that continue bit for bit.\n"
                           "  -test ranks    run the scene on the first k ranks for each k in -sizes and compare\n"
                           "                 every particle's end state (by global id) with the run on -sizes[0] ranks\n"
                           "  -test restart  run 2N steps on a ranks; N steps + checkpoint on a ranks, restart on b\n"
                           "                 ranks for N more; compare (-steps N, -restart_sizes a,b)\n"
                           "  -test variant  run the scene on -sizes[0] ranks with and without the option -variant NAME\n"
                           "                 (no leading dash; e.g. rift_water_scalar_loop, the same sums in another\n"
                           "                 order) and compare within -tol; the two must differ somewhere (else the\n"
                           "                 option changed nothing and the comparison proves nothing)\n"
                           "  -test relaxfile  relax (-rift_relax_time) on -sizes[0] ranks writing the relaxed state to\n"
                           "                 -checkpoint, then read it on -sizes[1] ranks instead of relaxing: the two end\n"
                           "                 states must agree within -tol (0: bitwise)\n"
                           "  -max_imbalance m  also require max/mean particles per rank <= m at the end\n"
                           "  -tol t         largest allowed |difference| / (|value| + 1) (0: bitwise)\n"
                           "  -expect_nonzero f  also require particles with a non-zero field f at the end (e.g. asleep:\n"
                           "                 the comparison then covers what the field switches)\n"
                           "All other options go to Rift (-rift_scene, ...).\n";
#include <rift.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <string>
#include <vector>

/* end state of a run on the first k ranks of the world, gathered on world rank 0 by global id */
struct State {
  std::vector<PetscInt64> gid;
  std::vector<PetscReal>  x; /* bs per particle, in gid order: the state, then every other checkpointed field */
  std::vector<PetscReal>  pairs; /* every pair-store entry [store, owner gid, partner gid, values...], sorted */
  PetscInt                bs = 0, steps = 0, nghost = 0, start = 0;
  PetscBool               relaxed = PETSC_FALSE, relaxloaded = PETSC_FALSE; /* a relaxation pre-stage ran; its state was read */
  PetscReal               t = 0;
  PetscInt64              moved = 0;
  PetscReal               imbalance = 1;
  PetscInt                nrebalance = 0;
  PetscInt64              nnonzero = -1; /* particles with a non-zero -expect_nonzero field */
  std::vector<PetscReal>  removed;       /* per phase: count and mass removed through open faces (RiftGetRemoved) */
};

static PetscErrorCode Gather(Rift rift, MPI_Comm comm, State *s)
{
  PetscMPIInt      rank, size;
  PetscInt         n, bs;
  const PetscReal *x;
  const PetscInt64 *g;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, NULL, NULL, NULL));
  PetscCall(RiftGetState(rift, &x));
  PetscCall(RiftGetGlobalIds(rift, &g));
  /* a row per particle: the state and the fields that make its history (checkpointed, not integrated) */
  PetscInt                      nfield, bsx = bs;
  std::vector<const PetscReal *> fv;
  std::vector<PetscInt>          fb;
  PetscCall(RiftGetNumFields(rift, &nfield));
  for (PetscInt k = 0; k < nfield; k++) {
    const char *name;
    PetscInt    fbs, flags;
    PetscCall(RiftGetFieldInfo(rift, k, &name, &fbs, &flags, NULL));
    if ((flags & RIFT_FIELD_INTEGRATED) || !(flags & RIFT_FIELD_CHECKPOINTED)) continue;
    const PetscReal *v;
    PetscCall(RiftGetField(rift, name, NULL, &v));
    fv.push_back(v), fb.push_back(fbs), bsx += fbs;
  }
  std::vector<PetscReal> rows((size_t)n * bsx);
  for (PetscInt i = 0; i < n; i++) {
    PetscReal *r = &rows[(size_t)i * bsx];
    for (PetscInt c = 0; c < bs; c++) *r++ = x[(size_t)i * bs + c];
    for (size_t k = 0; k < fv.size(); k++)
      for (PetscInt c = 0; c < fb[k]; c++) *r++ = fv[k][(size_t)i * fb[k] + c];
  }
  PetscCall(RiftRestoreState(rift, &x));
  bs = bsx;
  /* the pair entries, as rows [store, owner gid, partner gid, values] padded to the widest store */
  PetscInt               nps, pw = 3;
  std::vector<PetscReal> prow;
  PetscCall(RiftGetNumPairStores(rift, &nps));
  for (PetscInt k = 0; k < nps; k++) {
    PetscInt nv;
    PetscCall(RiftGetPairStore(rift, k, NULL, &nv, NULL, NULL, NULL));
    pw = PetscMax(pw, 3 + nv);
  }
  for (PetscInt k = 0; k < nps; k++) {
    PetscInt          nv;
    const PetscInt   *start;
    const PetscInt64 *partner;
    const PetscReal  *val;
    PetscCall(RiftGetPairStore(rift, k, NULL, &nv, &start, &partner, &val));
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt e = start[i]; e < start[i + 1]; e++) {
        prow.push_back((PetscReal)k), prow.push_back((PetscReal)g[i]), prow.push_back((PetscReal)partner[e]);
        for (PetscInt c = 0; c < pw - 3; c++) prow.push_back(c < nv ? val[(size_t)e * nv + c] : 0.0);
      }
  }
  PetscCall(RiftGetGlobalIds(rift, &g));
  PetscCall(RiftGetTime(rift, &s->t));
  PetscCall(RiftGetStepNumber(rift, &s->steps));
  PetscCall(RiftGetGhostCount(rift, &s->nghost, &s->moved));
  PetscCall(RiftGetLoadBalance(rift, &s->imbalance, &s->nrebalance, NULL));
  std::vector<int> cnt(size), off(size + 1, 0), cntx(size), offx(size + 1, 0);
  int              ni = (int)n;
  PetscCallMPI(MPI_Gather(&ni, 1, MPI_INT, cnt.data(), 1, MPI_INT, 0, comm));
  for (int r = 0; r < size; r++) off[r + 1] = off[r] + cnt[r], cntx[r] = cnt[r] * (int)bs, offx[r + 1] = offx[r] + cntx[r];
  std::vector<PetscInt64> ag(rank ? 0 : off[size]);
  std::vector<PetscReal>  ax(rank ? 0 : offx[size]);
  PetscCallMPI(MPI_Gatherv(g, ni, MPIU_INT64, ag.data(), cnt.data(), off.data(), MPIU_INT64, 0, comm));
  PetscCallMPI(MPI_Gatherv(rows.data(), ni * (int)bs, MPIU_REAL, ax.data(), cntx.data(), offx.data(), MPIU_REAL, 0, comm));
  {
    int              np = (int)prow.size();
    std::vector<int> pc(size), po(size + 1, 0);
    PetscCallMPI(MPI_Gather(&np, 1, MPI_INT, pc.data(), 1, MPI_INT, 0, comm));
    for (int r = 0; r < size; r++) po[r + 1] = po[r] + pc[r];
    std::vector<PetscReal> ap(rank ? 0 : po[size]);
    PetscCallMPI(MPI_Gatherv(prow.data(), np, MPIU_REAL, ap.data(), pc.data(), po.data(), MPIU_REAL, 0, comm));
    if (rank == 0) { /* sorted by (store, owner, partner): independent of where the entries lived */
      const size_t        ne = ap.size() / pw;
      std::vector<size_t> o(ne);
      for (size_t e = 0; e < ne; e++) o[e] = e;
      std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return std::lexicographical_compare(&ap[a * pw], &ap[a * pw + 3], &ap[b * pw], &ap[b * pw + 3]); });
      s->pairs.resize(ap.size());
      for (size_t e = 0; e < ne; e++)
        for (PetscInt c = 0; c < pw; c++) s->pairs[e * pw + c] = ap[o[e] * pw + c];
    }
  }
  PetscInt ghosts = s->nghost;
  PetscCallMPI(MPI_Reduce(&ghosts, &s->nghost, 1, MPIU_INT, MPI_SUM, 0, comm));
  if (rank == 0) {
    std::vector<PetscInt> order(ag.size());
    for (size_t i = 0; i < order.size(); i++) order[i] = (PetscInt)i;
    std::sort(order.begin(), order.end(), [&](PetscInt a, PetscInt b) { return ag[a] < ag[b]; });
    s->bs = bs;
    s->gid.resize(ag.size());
    s->x.resize(ax.size());
    for (size_t i = 0; i < order.size(); i++) {
      s->gid[i] = ag[order[i]];
      for (PetscInt c = 0; c < bs; c++) s->x[i * bs + c] = ax[order[i] * bs + c];
    }
  }
  PetscFunctionReturn(0);
}

/* a barrier that sleeps instead of spinning: the ranks outside a run must not steal the cores of
   the ranks inside it (mpiexec --oversubscribe on a 2-core machine) */
static PetscErrorCode PoliteBarrier(MPI_Comm comm)
{
  MPI_Request req;
  int         done = 0;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Ibarrier(comm, &req));
  while (!done) {
    PetscCallMPI(MPI_Test(&req, &done, MPI_STATUS_IGNORE));
    if (!done) usleep(2000);
  }
  PetscFunctionReturn(0);
}

/* one run on the first k world ranks with extra options; the others wait */
static PetscErrorCode Run(PetscInt k, const std::vector<std::string> &opts, State *s)
{
  PetscMPIInt wrank;
  MPI_Comm    comm;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &wrank));
  PetscCallMPI(MPI_Comm_split(PETSC_COMM_WORLD, wrank < k ? 0 : MPI_UNDEFINED, wrank, &comm));
  for (size_t i = 0; i < opts.size(); i += 2) PetscCall(PetscOptionsSetValue(NULL, opts[i].c_str(), opts[i + 1].empty() ? NULL : opts[i + 1].c_str()));
  if (comm != MPI_COMM_NULL) {
    Rift rift;
    PetscCall(RiftCreate(comm, &rift));
    PetscCall(RiftSetFromOptions(rift));
    PetscCall(RiftSetUp(rift));
    PetscCall(RiftGetStepNumber(rift, &s->start)); /* a restart starts at the checkpoint's step */
    PetscCall(RiftSolve(rift));
    PetscCall(Gather(rift, comm, s));
    s->removed.clear();
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
      PetscInt64 n;
      PetscReal  m;
      PetscCall(RiftGetRemoved(rift, (RiftPhase)p, &n, &m));
      s->removed.push_back((PetscReal)n), s->removed.push_back(m);
    }
    PetscCall(RiftGetRelaxation(rift, &s->relaxed, &s->relaxloaded, NULL, NULL, NULL, NULL));
    {
      char      fname[64];
      PetscBool has;
      PetscCall(PetscOptionsGetString(NULL, NULL, "-expect_nonzero", fname, sizeof(fname), &has));
      if (has) {
        const PetscReal *v;
        PetscInt         n, fbs;
        PetscInt64       c = 0;
        PetscCall(RiftGetLocalSize(rift, &n));
        PetscCall(RiftGetField(rift, fname, &fbs, &v));
        for (PetscInt i = 0; i < n * fbs; i++) c += v[i] != 0;
        PetscCallMPI(MPI_Allreduce(&c, &s->nnonzero, 1, MPIU_INT64, MPI_SUM, comm));
      }
    }
    PetscCall(RiftDestroy(&rift));
    PetscCallMPI(MPI_Comm_free(&comm));
  }
  for (size_t i = 0; i < opts.size(); i += 2) PetscCall(PetscOptionsClearValue(NULL, opts[i].c_str()));
  PetscCall(PoliteBarrier(PETSC_COMM_WORLD));
  PetscFunctionReturn(0);
}

/* world rank 0: largest relative difference and count of differing values */
static PetscBool Compare(const State &a, const State &b, PetscReal tol, const char *what)
{
  if (a.gid != b.gid || a.bs != b.bs) {
    PetscPrintf(PETSC_COMM_SELF, "%s: particle sets differ (%zu vs %zu particles): FAIL\n", what, a.gid.size(), b.gid.size());
    return PETSC_FALSE;
  }
  if (a.removed != b.removed) { /* the books of the open faces, bit for bit (docs/boundaries.md) */
    PetscPrintf(PETSC_COMM_SELF, "%s: particles removed through open faces differ (water %g, %.17g kg vs %g, %.17g kg): FAIL\n", what, (double)a.removed[0], (double)a.removed[1], (double)b.removed[0], (double)b.removed[1]);
    return PETSC_FALSE;
  }
  if (a.pairs.size() != b.pairs.size()) {
    PetscPrintf(PETSC_COMM_SELF, "%s: pair entries differ (%zu vs %zu values): FAIL\n", what, a.pairs.size(), b.pairs.size());
    return PETSC_FALSE;
  }
  PetscReal dmax = 0;
  size_t    ndiff = 0;
  for (size_t i = 0; i < a.pairs.size(); i++) { /* pair entries (contact springs) */
    const PetscReal d = std::fabs(a.pairs[i] - b.pairs[i]) / (std::fabs(a.pairs[i]) + 1.0);
    if (a.pairs[i] != b.pairs[i]) ndiff++;
    if (!(d <= dmax)) dmax = std::isfinite(d) ? d : PETSC_MAX_REAL;
  }
  for (size_t i = 0; i < a.x.size(); i++) {
    const PetscReal d = std::fabs(a.x[i] - b.x[i]) / (std::fabs(a.x[i]) + 1.0);
    if (a.x[i] != b.x[i] && ndiff++ < 8 && getenv("RIFT_TEST_VERBOSE")) PetscPrintf(PETSC_COMM_SELF, "  gid %lld component %d: %.17g vs %.17g\n", (long long)a.gid[i / a.bs], (int)(i % a.bs), (double)a.x[i], (double)b.x[i]);
    if (!(d <= dmax)) dmax = std::isfinite(d) ? d : PETSC_MAX_REAL;
  }
  const PetscBool ok = (PetscBool)(a.steps == b.steps && (tol == 0 ? ndiff == 0 : dmax <= tol));
  PetscPrintf(PETSC_COMM_SELF, "%s: %zu particles, steps %d vs %d, %zu of %zu values differ (state, history fields and %zu pair-entry values), max relative difference %.1e (bound %s): %s\n", what, a.gid.size(), (int)a.steps, (int)b.steps, ndiff, a.x.size() + a.pairs.size(), a.pairs.size(), (double)dmax, tol == 0 ? "bitwise" : "round-off", ok ? "PASS" : "FAIL");
  return ok;
}

int main(int argc, char **argv)
{
  PetscMPIInt wsize, wrank;
  char        test[32] = "ranks";
  PetscInt    sizes[8] = {1, 2, 3, 4}, ns = 8, rs[2] = {1, 1}, nrs = 2, steps = 50;
  PetscReal   tol = 0, maximb = 0;
  PetscBool   ok = PETSC_TRUE, flg;
  char        ckpt[PETSC_MAX_PATH_LEN] = "test_ranks_checkpoint.h5";

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &wsize));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &wrank));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-test", test, sizeof(test), NULL));
  PetscCall(PetscOptionsGetIntArray(NULL, NULL, "-sizes", sizes, &ns, &flg));
  if (!flg) ns = PetscMin(4, wsize);
  PetscCall(PetscOptionsGetIntArray(NULL, NULL, "-restart_sizes", rs, &nrs, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-steps", &steps, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tol", &tol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-max_imbalance", &maximb, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-checkpoint", ckpt, sizeof(ckpt), NULL));
  for (PetscInt i = 0; i < ns; i++) PetscCheck(sizes[i] >= 1 && sizes[i] <= wsize, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-sizes entry %" PetscInt_FMT " must lie in [1, %d]: start mpiexec with enough ranks", sizes[i], wsize);
  for (PetscInt i = 0; i < 2; i++) PetscCheck(rs[i] >= 1 && rs[i] <= wsize, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-restart_sizes entry %" PetscInt_FMT " must lie in [1, %d]", rs[i], wsize);

  if (!std::string(test).compare("ranks")) {
    State ref;
    PetscCall(Run(sizes[0], {}, &ref));
    if (!wrank && ref.nnonzero >= 0) {
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "field values switched on (-expect_nonzero) at the end on %d ranks: %lld: %s\n", (int)sizes[0], (long long)ref.nnonzero, ref.nnonzero > 0 ? "PASS" : "FAIL"));
      ok = (PetscBool)(ok && ref.nnonzero > 0);
    }
    for (PetscInt i = 1; i < ns; i++) {
      State s;
      char  what[128];
      PetscCall(Run(sizes[i], {}, &s));
      PetscCall(PetscSNPrintf(what, sizeof(what), "%d ranks vs %d (%d ghosts, %lld particles migrated)", (int)sizes[i], (int)sizes[0], (int)s.nghost, (long long)s.moved));
      if (!wrank) ok = (PetscBool)(Compare(ref, s, tol, what) && ok);
      if (!wrank && maximb > 0) {
        const PetscBool bal = (PetscBool)(s.imbalance <= maximb);
        PetscCall(PetscPrintf(PETSC_COMM_SELF, "  load balance on %d ranks at the end: max/mean %.3f after %d rebalances (bound %.2f): %s\n", (int)sizes[i], (double)s.imbalance, (int)s.nrebalance, (double)maximb, bal ? "PASS" : "FAIL"));
        ok = (PetscBool)(ok && bal);
      }
    }
  } else if (!std::string(test).compare("restart")) {
    State ref, part, s;
    char  n1[32], n2[32], what[160];
    PetscCall(PetscSNPrintf(n1, sizeof(n1), "%d", (int)steps));
    PetscCall(PetscSNPrintf(n2, sizeof(n2), "%d", (int)(2 * steps)));
    PetscCall(Run(rs[0], {"-ts_max_steps", n2, "-ts_max_time", "1e9"}, &ref));
    PetscCall(Run(rs[0], {"-ts_max_steps", n1, "-ts_max_time", "1e9", "-rift_checkpoint_interval", n1, "-rift_checkpoint_file", ckpt}, &part));
    PetscCall(Run(rs[1], {"-ts_max_steps", n2, "-ts_max_time", "1e9", "-rift_restart", ckpt}, &s));
    PetscCall(PetscSNPrintf(what, sizeof(what), "%d steps on %d ranks vs %d + checkpoint + restart on %d ranks + %d", (int)(2 * steps), (int)rs[0], (int)steps, (int)rs[1], (int)steps));
    if (!wrank) {
      ok = Compare(ref, s, tol, what);
      if (part.nnonzero >= 0) {
        PetscCall(PetscPrintf(PETSC_COMM_SELF, "field values switched on (-expect_nonzero) at the checkpoint: %lld: %s\n", (long long)part.nnonzero, part.nnonzero > 0 ? "PASS" : "FAIL"));
        ok = (PetscBool)(ok && part.nnonzero > 0);
      }
      if (s.start != steps) ok = PETSC_FALSE;
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "restarted run began at step %d (checkpoint step %d): %s\n", (int)s.start, (int)steps, s.start == steps ? "PASS" : "FAIL"));
    }
  } else if (!std::string(test).compare("variant")) {
    State ref, s;
    char  var[128] = "", what[192];
    PetscCall(PetscOptionsGetString(NULL, NULL, "-variant", var, sizeof(var), NULL));
    PetscCheck(var[0] && var[0] != '-', PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "-test variant needs -variant NAME, the option name without its leading dash (e.g. rift_water_scalar_loop)");
    PetscCall(Run(sizes[0], {}, &ref));
    PetscCall(Run(sizes[0], {std::string("-") + var, ""}, &s));
    PetscCall(PetscSNPrintf(what, sizeof(what), "-%s vs without, on %d ranks", var, (int)sizes[0]));
    if (!wrank) {
      const PetscBool differ = (PetscBool)(ref.x != s.x);
      ok = Compare(ref, s, tol, what);
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "the variant changes the arithmetic (some value differs): %s\n", differ ? "PASS" : "FAIL"));
      ok = (PetscBool)(ok && differ);
    }
  } else if (!std::string(test).compare("relaxfile")) {
    State a, b;
    char  what[192];
    PetscCheck(ns >= 2, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "-test relaxfile needs -sizes a,b");
    if (!wrank) unlink(ckpt); /* the first run must relax */
    PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
    PetscCall(Run(sizes[0], {"-rift_relax_file", ckpt}, &a));
    PetscCall(Run(sizes[1], {"-rift_relax_file", ckpt}, &b));
    PetscCall(PetscSNPrintf(what, sizeof(what), "relaxed on %d ranks vs the relaxed state read on %d ranks", (int)sizes[0], (int)sizes[1]));
    if (!wrank) {
      ok = Compare(a, b, tol, what);
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "first run relaxed (%s), second read the relaxed state (%s): %s\n", a.relaxed ? "yes" : "no", b.relaxloaded ? "yes" : "no", a.relaxed && b.relaxloaded && !b.relaxed ? "PASS" : "FAIL"));
      ok = (PetscBool)(ok && a.relaxed && b.relaxloaded && !b.relaxed);
    }
  } else SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown -test %s: use ranks, restart, variant or relaxfile", test);
  PetscCallMPI(MPI_Bcast(&ok, 1, MPIU_BOOL, 0, PETSC_COMM_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", ok ? "PASS" : "FAIL"));
  PetscCall(PetscFinalize());
  return ok ? 0 : 1;
}
