/* Many ranks, one answer: domain decomposition, migration and ghost particles.

   Every rank owns a box of the domain (recursive coordinate bisection of the particles, or the
   slabs of the cell DMDA).  At every neighbour-list rebuild (the Verlet skin criterion, a global
   decision) the positions are wrapped across periodic faces, each particle's owner is looked up
   from its position, and particles that changed owner migrate through the DMSwarm's basic mode
   (to any rank, not only a neighbour).  Ghosts are the particles within support + skin of
   another rank's box (or of a periodic image); a PetscSF from export lists sends them out and is
   reused until the next rebuild.  The pair loops are gathers over lists in (cell, global id)
   order, so the result on any number of ranks is the result on one, bit for bit. */
#include <rift/private/riftimpl.h>
#include <petsc/private/dmswarmimpl.h>
#include <petscsf.h>
#include <cmath>
#include <algorithm>
#include <numeric>
#include <type_traits>

/* ---- owners */
static inline PetscReal BoxDist2(const PetscReal *b, const PetscReal *x, PetscInt dim)
{
  PetscReal r2 = 0;
  for (PetscInt d = 0; d < dim; d++) {
    const PetscReal e = x[d] < b[d] ? b[d] - x[d] : (x[d] > b[dim + d] ? x[d] - b[dim + d] : 0.0);
    r2 += e * e;
  }
  return r2;
}

/* Ownership is sticky: a particle stays with its rank until it is more than one support + skin
   outside that rank's box, so a particle wandering along a cut does not migrate at every list
   rebuild.  The ghost exchange uses each rank's box grown to cover what it owns. */
static inline PetscReal RiftStickiness(Rift rift)
{
  return rift->rc + RiftMaxSkin(rift) * rift->dp;
}
static inline PetscInt RCBOwner(const std::vector<RiftRCBNode> &t, const PetscReal *x)
{
  PetscInt n = 0;
  while (t[n].r1 - t[n].r0 > 1) n = x[t[n].axis] < t[n].cut ? t[n].left : t[n].right;
  return t[n].r0;
}

static PetscErrorCode RiftOwners(Rift rift, const PetscReal *xr, PetscInt n, std::vector<PetscMPIInt> &owner)
{
  const PetscInt dim = rift->dim;
  RiftStore     *st  = rift->st;

  PetscFunctionBegin;
  owner.resize(n);
  if (rift->parttype == RIFT_PARTITION_RCB) {
    for (PetscInt i = 0; i < n; i++) owner[i] = (PetscMPIInt)RCBOwner(st->rcb, xr + i * dim);
  } else {
    PetscInt M[3], p[3] = {1, 1, 1};
    PetscCall(DMDAGetInfo(rift->celldm, NULL, &M[0], &M[1], &M[2], &p[0], &p[1], &p[2], NULL, NULL, NULL, NULL, NULL, NULL));
    for (PetscInt i = 0; i < n; i++) {
      PetscInt r = 0, stride = 1;
      for (PetscInt d = 0; d < dim; d++) {
        const PetscReal cw = (rift->hi[d] - rift->lo[d]) / (M[d] - 1);
        const PetscInt  c  = (PetscInt)std::floor((xr[i * dim + d] - rift->lo[d]) / cw);
        const auto     &s  = st->slab[d];
        PetscInt        k  = (PetscInt)(std::upper_bound(s.begin(), s.end(), c) - s.begin()) - 1;
        k                  = PetscMin(PetscMax(k, 0), p[d] - 1);
        r += k * stride;
        stride *= p[d];
      }
      owner[i] = (PetscMPIInt)r;
    }
  }
  PetscFunctionReturn(0);
}

/* ---- partitions */

static PetscErrorCode RiftLoad(Rift rift, PetscReal *imbalance)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt size;
  PetscInt64  w = 0, wmax, wsum;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  for (PetscInt i = 0; i < rift->nlocal; i++) w += RiftParticleWeight(rift, i);
  PetscCallMPI(MPI_Allreduce(&w, &wmax, 1, MPIU_INT64, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&w, &wsum, 1, MPIU_INT64, MPI_SUM, comm));
  *imbalance = wsum > 0 ? (PetscReal)wmax * size / (PetscReal)wsum : 1.0;
  PetscFunctionReturn(0);
}

/* Recursive coordinate bisection of the owned positions xr: each node splits its ranks in two
   halves along the longest side of its box, at the cut that gives each half its share of the
   work (particles weighted by phase), placed in the middle of the gap between particles so lattice rows do not straddle it.
   Integer counts, min and max reductions only: the cuts depend on the particles, not on the
   ranks that hold them. */
static PetscErrorCode RiftRCBCompute(Rift rift, const PetscReal *xr, PetscInt nl)
{
  MPI_Comm                 comm = PetscObjectComm((PetscObject)rift);
  const PetscInt           dim  = rift->dim;
  PetscMPIInt              size;
  std::vector<RiftRCBNode> &t = rift->st->rcb;
  std::vector<PetscReal>    box; /* 2*dim per node, domain-bounded */
  std::vector<PetscInt>     nodeof(nl, 0), active;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  t.clear();
  t.push_back({0, size, 0, -1, -1, 0.0});
  for (PetscInt d = 0; d < dim; d++) box.push_back(rift->lo[d]);
  for (PetscInt d = 0; d < dim; d++) box.push_back(rift->hi[d]);
  if (size > 1) active.push_back(0);
  while (!active.empty()) {
    const size_t            na = active.size();
    std::vector<PetscInt64> tot(na), gtot(na), target(na), cnt(na), gcnt(na);
    std::vector<PetscReal>  a(na), b(na), mm(2 * na), gmm(2 * na);
    std::vector<PetscInt>   slot(t.size(), -1);
    for (size_t k = 0; k < na; k++) {
      RiftRCBNode    &nd = t[active[k]];
      const PetscReal *bx = &box[active[k] * 2 * dim];
      PetscInt         ax = 0;
      for (PetscInt d = 1; d < dim; d++)
        if (bx[dim + d] - bx[d] > bx[dim + ax] - bx[ax]) ax = d;
      nd.axis           = ax;
      slot[active[k]]   = (PetscInt)k;
      mm[2 * k]         = PETSC_MAX_REAL; /* min of x[axis] */
      mm[2 * k + 1]     = PETSC_MAX_REAL; /* -max of x[axis] */
      tot[k]            = 0;
    }
    for (PetscInt i = 0; i < nl; i++) {
      const PetscInt k = slot[nodeof[i]];
      if (k < 0) continue;
      const PetscReal x = xr[i * dim + t[active[k]].axis];
      tot[k] += RiftParticleWeight(rift, i);
      mm[2 * k]     = PetscMin(mm[2 * k], x);
      mm[2 * k + 1] = PetscMin(mm[2 * k + 1], -x);
    }
    PetscCallMPI(MPI_Allreduce(tot.data(), gtot.data(), (PetscMPIInt)na, MPIU_INT64, MPI_SUM, comm));
    PetscCallMPI(MPI_Allreduce(mm.data(), gmm.data(), (PetscMPIInt)(2 * na), MPIU_REAL, MPI_MIN, comm));
    for (size_t k = 0; k < na; k++) {
      const RiftRCBNode &nd = t[active[k]];
      const PetscInt     mid = nd.r0 + (nd.r1 - nd.r0) / 2;
      target[k]              = (gtot[k] * (mid - nd.r0) + (nd.r1 - nd.r0) / 2) / (nd.r1 - nd.r0);
      if (gtot[k] > 0) a[k] = gmm[2 * k], b[k] = -gmm[2 * k + 1] * (1 + 1e-14) + 1e-300;
      else a[k] = box[active[k] * 2 * dim + nd.axis], b[k] = box[active[k] * 2 * dim + dim + nd.axis];
    }
    /* bisection for the smallest cut b with count(x < b) >= target */
    for (PetscInt it = 0; it < 64; it++) {
      for (size_t k = 0; k < na; k++) cnt[k] = 0;
      for (PetscInt i = 0; i < nl; i++) {
        const PetscInt k = slot[nodeof[i]];
        if (k < 0) continue;
        if (xr[i * dim + t[active[k]].axis] < 0.5 * (a[k] + b[k])) cnt[k] += RiftParticleWeight(rift, i);
      }
      PetscCallMPI(MPI_Allreduce(cnt.data(), gcnt.data(), (PetscMPIInt)na, MPIU_INT64, MPI_SUM, comm));
      for (size_t k = 0; k < na; k++) {
        const PetscReal c = 0.5 * (a[k] + b[k]);
        if (gcnt[k] >= target[k]) b[k] = c;
        else a[k] = c;
      }
    }
    /* centre the cut in the gap around b: midway between the largest x below and the smallest at or above */
    for (size_t k = 0; k < na; k++) mm[2 * k] = -PETSC_MAX_REAL, mm[2 * k + 1] = -PETSC_MAX_REAL;
    for (PetscInt i = 0; i < nl; i++) {
      const PetscInt k = slot[nodeof[i]];
      if (k < 0) continue;
      const PetscReal x = xr[i * dim + t[active[k]].axis];
      if (x < b[k]) mm[2 * k] = PetscMax(mm[2 * k], x);
      else mm[2 * k + 1] = PetscMax(mm[2 * k + 1], -x);
    }
    PetscCallMPI(MPI_Allreduce(mm.data(), gmm.data(), (PetscMPIInt)(2 * na), MPIU_REAL, MPI_MAX, comm));
    std::vector<PetscInt> next;
    for (size_t k = 0; k < na; k++) {
      const PetscInt  n   = active[k];
      const PetscReal lo  = gmm[2 * k], hi = -gmm[2 * k + 1];
      PetscReal       cut = b[k];
      if (gtot[k] == 0) cut = 0.5 * (a[k] + b[k]);
      else if (lo > -PETSC_MAX_REAL && hi < PETSC_MAX_REAL) cut = 0.5 * (lo + hi);
      const PetscInt mid = t[n].r0 + (t[n].r1 - t[n].r0) / 2, ax = t[n].axis;
      t[n].cut           = cut;
      t[n].left          = (PetscInt)t.size();
      t[n].right         = (PetscInt)t.size() + 1;
      RiftRCBNode l = {t[n].r0, mid, 0, -1, -1, 0.0}, r = {mid, t[n].r1, 0, -1, -1, 0.0};
      t.push_back(l);
      t.push_back(r);
      std::vector<PetscReal> bl(box.begin() + n * 2 * dim, box.begin() + (n + 1) * 2 * dim), br = bl;
      bl[dim + ax] = cut;
      br[ax]       = cut;
      box.insert(box.end(), bl.begin(), bl.end());
      box.insert(box.end(), br.begin(), br.end());
      if (mid - t[n].r0 > 1) next.push_back(t[n].left);
      if (t[n].r1 - mid > 1) next.push_back(t[n].right);
    }
    for (PetscInt i = 0; i < nl; i++) {
      const PetscInt n = nodeof[i];
      if (slot[n] < 0) continue;
      nodeof[i] = xr[i * dim + t[n].axis] < t[n].cut ? t[n].left : t[n].right;
    }
    active.swap(next);
  }
  /* the leaf boxes are the ranks' boxes; outer faces open except across periodic directions */
  rift->st->boxes.assign((size_t)size * 2 * dim, 0);
  for (size_t n = 0; n < t.size(); n++) {
    if (t[n].r1 - t[n].r0 != 1) continue;
    PetscReal *b = &rift->st->boxes[(size_t)t[n].r0 * 2 * dim];
    for (PetscInt d = 0; d < 2 * dim; d++) b[d] = box[n * 2 * dim + d];
  }
  PetscFunctionReturn(0);
}

/* slabs of the cell DMDA's vertex ownership ranges */
static PetscErrorCode RiftDMDAPartition(Rift rift)
{
  const PetscInt  dim = rift->dim;
  PetscInt        M[3], p[3] = {1, 1, 1};
  const PetscInt *l[3] = {NULL, NULL, NULL};
  PetscMPIInt     size;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PetscObjectComm((PetscObject)rift), &size));
  PetscCall(DMDAGetInfo(rift->celldm, NULL, &M[0], &M[1], &M[2], &p[0], &p[1], &p[2], NULL, NULL, NULL, NULL, NULL, NULL));
  PetscCall(DMDAGetOwnershipRanges(rift->celldm, &l[0], &l[1], dim == 3 ? &l[2] : NULL));
  for (PetscInt d = 0; d < dim; d++) {
    rift->st->slab[d].assign(p[d] + 1, 0);
    for (PetscInt k = 0; k < p[d]; k++) rift->st->slab[d][k + 1] = rift->st->slab[d][k] + l[d][k];
  }
  rift->st->boxes.assign((size_t)size * 2 * dim, 0);
  for (PetscMPIInt r = 0; r < size; r++) {
    PetscInt   rem = r;
    PetscReal *b   = &rift->st->boxes[(size_t)r * 2 * dim];
    for (PetscInt d = 0; d < dim; d++) {
      const PetscInt  k  = rem % p[d];
      const PetscReal cw = (rift->hi[d] - rift->lo[d]) / (M[d] - 1);
      rem /= p[d];
      b[d]       = rift->lo[d] + rift->st->slab[d][k] * cw;
      b[dim + d] = k == p[d] - 1 ? rift->hi[d] : rift->lo[d] + rift->st->slab[d][k + 1] * cw;
    }
  }
  PetscFunctionReturn(0);
}

/* open the outer faces of the boxes in non-periodic directions (particles may cross them between
   rebuilds, and the owner lookup already takes anything beyond) */
static void RiftOpenBoxes(Rift rift)
{
  const PetscInt dim = rift->dim, nb = (PetscInt)(rift->st->boxes.size() / (2 * dim));
  for (PetscInt r = 0; r < nb; r++) {
    PetscReal *b = &rift->st->boxes[(size_t)r * 2 * dim];
    for (PetscInt d = 0; d < dim; d++) {
      if (rift->periodic[d]) continue;
      if (b[d] <= rift->lo[d]) b[d] = -PETSC_MAX_REAL;
      if (b[dim + d] >= rift->hi[d]) b[dim + d] = PETSC_MAX_REAL;
    }
  }
}

/* ---- census: every global id exactly once */
PetscErrorCode RiftCensus(Rift rift, const char when[])
{
  MPI_Comm              comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt           rank, size;
  const PetscInt64      N = rift->nids; /* ids 0..nids-1: each once, but those removed through open faces (none) */
  const PetscInt        nl = rift->nlocal;
  PetscSF               sf;
  std::vector<PetscSFNode> rem(nl);
  PetscInt64            s0, s1;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  s0 = N * rank / size;
  s1 = N * (rank + 1) / size;
  PetscInt64 badg = INT64_MAX, bad[2], gbad[2];
  PetscInt   badc = 0;
  for (PetscInt i = 0; i < nl; i++) {
    const PetscInt64 g = rift->st->gid[i];
    if (g < 0 || g >= N) { /* an id that never existed */
      badg = PetscMin(badg, g);
      continue;
    }
    PetscMPIInt r = (PetscMPIInt)((g * size) / N);
    while (r + 1 < size && N * (r + 1) / size <= g) r++;
    while (r > 0 && N * r / size > g) r--;
    rem[i].rank  = r;
    rem[i].index = (PetscInt)(g - N * r / size);
  }
  std::vector<PetscInt>    ones(nl, 1), cnt((size_t)(s1 - s0), 0), leaf;
  std::vector<PetscSFNode> vrem;
  for (PetscInt i = 0; i < nl; i++) /* ids that never existed are reported below, not counted */
    if (rift->st->gid[i] >= 0 && rift->st->gid[i] < N) leaf.push_back(i), vrem.push_back(rem[i]);
  PetscCall(PetscSFCreate(comm, &sf));
  PetscCall(PetscSFSetGraph(sf, (PetscInt)(s1 - s0), (PetscInt)leaf.size(), leaf.data(), PETSC_COPY_VALUES, vrem.data(), PETSC_COPY_VALUES));
  PetscCall(PetscSFSetUp(sf));
  PetscCall(PetscSFReduceBegin(sf, MPIU_INT, ones.data(), cnt.data(), MPI_SUM));
  PetscCall(PetscSFReduceEnd(sf, MPIU_INT, ones.data(), cnt.data(), MPI_SUM));
  PetscCall(PetscSFDestroy(&sf));
  const std::vector<PetscInt64> &gone = rift->st->removed;
  for (PetscInt64 g = s0; g < s1; g++)
    if (cnt[g - s0] != (std::binary_search(gone.begin(), gone.end(), g) ? 0 : 1) && g < badg) {
      badg = g;
      badc = cnt[g - s0];
      break;
    }
  bad[0] = badg;
  PetscCallMPI(MPI_Allreduce(bad, gbad, 1, MPIU_INT64, MPI_MIN, comm));
  if (gbad[0] == INT64_MAX) PetscFunctionReturn(0);
  bad[1] = gbad[0] == badg ? badc : -1;
  PetscCallMPI(MPI_Allreduce(&bad[1], &gbad[1], 1, MPIU_INT64, MPI_MAX, comm));
  if (gbad[0] < 0 || gbad[0] >= N) SETERRQ(comm, PETSC_ERR_PLIB, "Particle id %" PetscInt64_FMT " appeared %s; the particle data are corrupt (please report this)", gbad[0], when);
  if (std::binary_search(gone.begin(), gone.end(), gbad[0])) SETERRQ(comm, PETSC_ERR_PLIB, "Particle %" PetscInt64_FMT ", removed through an open face, came back %s (%" PetscInt64_FMT " copies); the run cannot continue (please report this)", gbad[0], when, gbad[1]);
  SETERRQ(comm, PETSC_ERR_PLIB, "Particle %" PetscInt64_FMT " was %s %s (%" PetscInt64_FMT " copies instead of 1); the run cannot continue (please report this)", gbad[0], gbad[1] == 0 ? "lost" : "duplicated", when, gbad[1]);
}

/* The TS takes rift->X as its solution after a change of local size or order: same time, step
   and dt (3.18 has no TSSetResize: TSReset and set up again). */
static PetscErrorCode RiftTSRestart(Rift rift)
{
  TS        ts = rift->ts;
  PetscReal t, dt;
  PetscInt  s;

  PetscFunctionBegin;
  PetscCall(TSGetTime(ts, &t));
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(TSGetStepNumber(ts, &s));
  PetscCall(TSReset(ts));
  PetscCall(TSSetSolution(ts, rift->X));
  PetscCall(TSSetTime(ts, t));
  PetscCall(TSSetTimeStep(ts, dt));
  PetscCall(TSSetStepNumber(ts, s));
  PetscCall(TSSetUp(ts));
  PetscFunctionReturn(0);
}

/* ---- migration through the swarm (basic mode: the destination rank is written into DMSwarm_rank) */
static PetscErrorCode RiftMigrate(Rift rift, const std::vector<PetscMPIInt> &owner, PetscInt step, PetscInt64 droptest, const std::vector<char> *gone)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  RiftStore     *st   = rift->st;
  const PetscInt dim = rift->dim, bs = rift->bs, nl = rift->nlocal;
  DM             sw = rift->swarm;
  PetscInt      *rk;
  PetscReal     *f, *fr = NULL, *fp = NULL;
  Vec            F0 = NULL, Y = NULL;
  PetscBool      fsal = PETSC_FALSE;
  PetscInt       n;

  PetscFunctionBegin;
  /* inswarm: the swarm carries the positions at build and the rates (more than one rank); one rank has no migration
     fields (a removal through an open face is its only migration, and every particle stays), so it keeps them beside
     the swarm and matches them again by global id below */
  const PetscBool        inswarm = rift->migrate_fields;
  std::vector<PetscReal> keepx, keepr, keepp;
  PetscMPIInt            size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCheck(inswarm || size == 1, comm, PETSC_ERR_PLIB, "Migration on a swarm without the migration fields");
  PetscCall(RiftSyncStateToSwarm(rift));
  if (rift->ts) PetscCall(TSRiftKDKGetRates_Private(rift->ts, &F0, &Y, &fsal));
  else fsal = rift->restart_fsal; /* a restart before the TS exists: the same on every rank */
  PetscCall(DMSwarmGetField(sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  for (PetscInt i = 0; i < nl; i++) rk[i] = owner[i];
  PetscCall(DMSwarmRestoreField(sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  if (!inswarm) {
    keepx.assign(st->nb.xref.begin(), st->nb.xref.begin() + (size_t)nl * dim);
    if (fsal) {
      const PetscReal *a0 = st->rates.data(), *a1 = st->ratept.data();
      if (rift->ts) {
        PetscCall(VecGetArrayRead(F0, &a0));
        PetscCall(VecGetArrayRead(Y, &a1));
      }
      keepr.assign(a0, a0 + (size_t)nl * bs);
      keepp.assign(a1, a1 + (size_t)nl * bs);
      if (rift->ts) {
        PetscCall(VecRestoreArrayRead(F0, &a0));
        PetscCall(VecRestoreArrayRead(Y, &a1));
      }
    }
  } else {
    PetscCall(DMSwarmGetField(sw, "rift_xref", NULL, NULL, (void **)&f));
    for (PetscInt i = 0; i < nl * dim; i++) f[i] = st->nb.xref[i];
    PetscCall(DMSwarmRestoreField(sw, "rift_xref", NULL, NULL, (void **)&f));
  }
  if (fsal && inswarm) {
    const PetscReal *a0 = st->rates.data(), *a1 = st->ratept.data();
    if (rift->ts) {
      PetscCall(VecGetArrayRead(F0, &a0));
      PetscCall(VecGetArrayRead(Y, &a1));
    }
    PetscCall(DMSwarmGetField(sw, "rift_rates", NULL, NULL, (void **)&fr));
    PetscCall(DMSwarmGetField(sw, "rift_ratept", NULL, NULL, (void **)&fp));
    for (PetscInt i = 0; i < nl * bs; i++) fr[i] = a0[i], fp[i] = a1[i];
    PetscCall(DMSwarmRestoreField(sw, "rift_ratept", NULL, NULL, (void **)&fp));
    PetscCall(DMSwarmRestoreField(sw, "rift_rates", NULL, NULL, (void **)&fr));
    if (rift->ts) {
      PetscCall(VecRestoreArrayRead(F0, &a0));
      PetscCall(VecRestoreArrayRead(Y, &a1));
    }
  }
  { /* removed, not sent: what left through an open face (booked by RiftOutflowBook_Private), and the fault
       injection of the census test; from the last index down, since a removal moves the last point into its slot */
    std::vector<char> rm(nl, 0);
    if (gone) rm = *gone;
    for (PetscInt i = 0; i < nl && droptest >= 0; i++)
      if (st->gid[i] == droptest) rm[i] = 1;
    for (PetscInt i = nl - 1; i >= 0; i--)
      if (rm[i]) PetscCall(DMSwarmRemovePointAtIndex(sw, i));
  }
  const std::vector<PetscInt64> oldgid(st->gid.begin(), st->gid.begin() + nl); /* the pair entries follow their owners */
  PetscCall(DMSwarmMigrate(sw, PETSC_TRUE));
  PetscCall(DMSwarmGetLocalSize(sw, &n));

  /* read back in global-id order */
  PetscInt64 *pid;
  PetscInt   *ph;
  PetscReal  *m;
  std::vector<PetscInt> order(n);
  PetscCall(DMSwarmGetField(sw, DMSwarmField_pid, NULL, NULL, (void **)&pid));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](PetscInt a, PetscInt b) { return pid[a] < pid[b]; });
  st->gid.resize(n);
  for (PetscInt i = 0; i < n; i++) st->gid[i] = pid[order[i]];
  PetscCall(DMSwarmRestoreField(sw, DMSwarmField_pid, NULL, NULL, (void **)&pid));
  PetscCall(DMSwarmGetField(sw, "phase", NULL, NULL, (void **)&ph));
  PetscCall(DMSwarmGetField(sw, "mass", NULL, NULL, (void **)&m));
  st->phase.resize(n);
  st->mass.resize(n);
  for (PetscInt i = 0; i < n; i++) st->phase[i] = ph[order[i]], st->mass[i] = m[order[i]];
  PetscCall(DMSwarmRestoreField(sw, "mass", NULL, NULL, (void **)&m));
  PetscCall(DMSwarmRestoreField(sw, "phase", NULL, NULL, (void **)&ph));
  std::vector<PetscInt> src; /* one rank: the old local index of each particle, by global id */
  if (!inswarm) {
    std::vector<std::pair<PetscInt64, PetscInt>> byid(nl);
    for (PetscInt i = 0; i < nl; i++) byid[i] = {oldgid[i], i};
    std::sort(byid.begin(), byid.end());
    src.resize(n);
    for (PetscInt i = 0; i < n; i++) src[i] = std::lower_bound(byid.begin(), byid.end(), std::make_pair(st->gid[i], (PetscInt)-1))->second;
  }
  st->nb.xref.resize((size_t)n * dim);
  if (inswarm) {
    PetscCall(DMSwarmGetField(sw, "rift_xref", NULL, NULL, (void **)&f));
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt d = 0; d < dim; d++) st->nb.xref[i * dim + d] = f[order[i] * dim + d];
    PetscCall(DMSwarmRestoreField(sw, "rift_xref", NULL, NULL, (void **)&f));
  } else
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt d = 0; d < dim; d++) st->nb.xref[i * dim + d] = keepx[(size_t)src[i] * dim + d];
  Vec Xn;
  PetscCall(RiftStateCreate(rift, n, &Xn));
  {
    PetscReal *x;
    PetscCall(VecGetArray(Xn, &x));
    for (PetscInt c = 0; c < rift->nfield; c++) {
      const RiftField *fd = &rift->field[c];
      if (!(fd->flags & RIFT_FIELD_MIGRATED)) continue;
      const char *name = fd->off == rift->xoff ? DMSwarmPICField_coor : fd->name;
      PetscInt    cbs = fd->bs, off = fd->off;
      PetscCall(DMSwarmGetField(sw, name, NULL, NULL, (void **)&f));
      if (fd->flags & RIFT_FIELD_INTEGRATED)
        for (PetscInt i = 0; i < n; i++)
          for (PetscInt k = 0; k < cbs; k++) x[i * bs + off + k] = f[order[i] * cbs + k];
      else {
        st->field[c].resize((size_t)n * cbs);
        for (PetscInt i = 0; i < n; i++)
          for (PetscInt k = 0; k < cbs; k++) st->field[c][(size_t)i * cbs + k] = f[order[i] * cbs + k];
      }
      PetscCall(DMSwarmRestoreField(sw, name, NULL, NULL, (void **)&f));
    }
    PetscCall(VecRestoreArray(Xn, &x));
  }
  if (fsal && !inswarm) {
    st->rates.resize((size_t)n * bs);
    st->ratept.resize((size_t)n * bs);
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt c = 0; c < bs; c++) st->rates[i * bs + c] = keepr[(size_t)src[i] * bs + c], st->ratept[i * bs + c] = keepp[(size_t)src[i] * bs + c];
  } else if (fsal) {
    st->rates.resize((size_t)n * bs);
    st->ratept.resize((size_t)n * bs);
    PetscCall(DMSwarmGetField(sw, "rift_rates", NULL, NULL, (void **)&fr));
    PetscCall(DMSwarmGetField(sw, "rift_ratept", NULL, NULL, (void **)&fp));
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt c = 0; c < bs; c++) st->rates[i * bs + c] = fr[order[i] * bs + c], st->ratept[i * bs + c] = fp[order[i] * bs + c];
    PetscCall(DMSwarmRestoreField(sw, "rift_ratept", NULL, NULL, (void **)&fp));
    PetscCall(DMSwarmRestoreField(sw, "rift_rates", NULL, NULL, (void **)&fr));
  }
  PetscCall(VecDestroy(&rift->X));
  rift->X      = Xn;
  rift->nlocal = n;
  rift->nghost = 0;
  for (PetscInt c = 0; c < rift->nfield; c++) /* per-step fields are recomputed by the next rhs */
    if (!(rift->field[c].flags & RIFT_FIELD_MIGRATED)) st->field[c].assign((size_t)n * rift->field[c].bs, 0.0);
  PetscCall(RiftStoreMigratePairs(rift, owner, oldgid));

  /* the global count after every migration; a census names the culprit */
  {
    PetscInt64 ln = n, gn;
    PetscCallMPI(MPI_Allreduce(&ln, &gn, 1, MPIU_INT64, MPI_SUM, comm));
    char when[128];
    PetscCall(PetscSNPrintf(when, sizeof(when), "in the migration at step %" PetscInt_FMT, step));
    if (gn != rift->nglobal) PetscCall(RiftCensus(rift, when));
    PetscCheck(gn == rift->nglobal, comm, PETSC_ERR_PLIB, "%" PetscInt64_FMT " particles after the migration at step %" PetscInt_FMT " instead of %" PetscInt64_FMT, gn, step, rift->nglobal);
  }

  /* every particle lies in (or within the stickiness tolerance of) the box of its new rank */
  {
    PetscMPIInt      rank;
    PetscInt         bad = -1;
    const PetscReal  tol = RiftStickiness(rift);
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    const PetscReal *mybox = &st->boxes[(size_t)rank * 2 * dim];
    for (PetscInt i = 0; i < n && bad < 0; i++)
      if (BoxDist2(mybox, &st->nb.xref[i * dim], dim) > tol * tol * (1 + 1e-12)) bad = i;
    PetscCall(RiftParticleError(rift, bad, bad >= 0 ? &st->nb.xref[bad * dim] : NULL, PETSC_ERR_PLIB, "arrived on a rank that does not own its position after a migration (please report this)", step));
  }

  /* the TS follows the new local size: same time, step and dt; the KDK keeps its rates */
  if (rift->ts) {
    PetscCall(RiftTSRestart(rift));
    if (fsal) PetscCall(TSRiftKDKSetRates_Private(rift->ts, st->rates.data(), st->ratept.data()));
    std::vector<PetscReal>().swap(st->rates);
    std::vector<PetscReal>().swap(st->ratept);
  }
  PetscFunctionReturn(0);
}

/* ---- local order: owned particles stored in (Morton place of the cell, global id) order, the
   order of the pair loops, so that per-particle reads and writes (state, rates, output) stream through memory
   instead of jumping.  The order of storage never enters a sum: results are unchanged. */
static PetscErrorCode RiftReorderLocal(Rift rift)
{
  RiftStore      *st = rift->st;
  const PetscInt  nl = rift->nlocal, dim = rift->dim, bs = rift->bs;
  RiftCellGrid          grid;
  std::vector<PetscInt> cell, start, order;

  PetscFunctionBegin;
  RiftCellGridSetUp(rift, &grid);
  RiftSortByCell(&grid, RiftCellRanks(rift, &grid), st->nb.xref.data(), st->gid.data(), nl, cell, start, order);
  PetscBool same = PETSC_TRUE, allsame;
  for (PetscInt i = 0; i < nl && same; i++)
    if (order[i] != i) same = PETSC_FALSE;
  /* collective: a TS reset below must happen on every rank or none */
  PetscCallMPI(MPI_Allreduce(&same, &allsame, 1, MPIU_BOOL, MPI_LAND, PetscObjectComm((PetscObject)rift)));
  if (allsame) PetscFunctionReturn(0);
  /* permute every per-particle array of the owned particles */
  auto permute = [&](auto *a, PetscInt n) {
    using T = std::remove_reference_t<decltype(a[0])>;
    std::vector<T> t((size_t)nl * n);
    for (PetscInt j = 0; j < nl; j++)
      for (PetscInt c = 0; c < n; c++) t[(size_t)j * n + c] = a[(size_t)order[j] * n + c];
    std::copy(t.begin(), t.end(), a);
  };
  permute(st->gid.data(), 1);
  permute(st->phase.data(), 1);
  permute(st->mass.data(), 1);
  permute(st->nb.xref.data(), dim);
  PetscCall(RiftStorePermute(rift, order.data()));
  if (!st->rates.empty()) permute(st->rates.data(), bs), permute(st->ratept.data(), bs);
  PetscReal *x;
  PetscCall(VecGetArray(rift->X, &x));
  permute(x, bs);
  PetscCall(VecRestoreArray(rift->X, &x));
  if (rift->ts) {
    Vec       F0, Y;
    PetscBool fsal, kdk;
    PetscCall(PetscObjectTypeCompare((PetscObject)rift->ts, TSRIFTKDK, &kdk));
    PetscCall(TSRiftKDKGetRates_Private(rift->ts, &F0, &Y, &fsal));
    if (fsal) { /* the kick-drift-kick rates follow their particles */
      PetscCall(VecGetArray(F0, &x));
      permute(x, bs);
      PetscCall(VecRestoreArray(F0, &x));
      PetscCall(VecGetArray(Y, &x));
      permute(x, bs);
      PetscCall(VecRestoreArray(Y, &x));
    } else if (!kdk) { /* other integrators may keep rates (FSAL): start them afresh */
      PetscCall(RiftTSRestart(rift));
    }
  }
  PetscFunctionReturn(0);
}

/* ---- ghosts */

/* Export lists from the positions at build: particle i goes to rank r (with periodic shift s)
   when x_i + s lies within support + skin of r's box.  PetscCommBuildTwoSided tells each rank
   who sends to it; the senders' indices make the PetscSF's leaves. */
static PetscErrorCode RiftGhostsBuild(Rift rift)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  RiftStore     *st   = rift->st;
  const PetscInt dim = rift->dim, nl = rift->nlocal;
  const PetscReal cs = rift->rc + RiftMaxSkin(rift) * rift->dp, cs2 = cs * cs;
  PetscMPIInt    rank, size;
  PetscInt       nshift = 1;
  PetscReal      shifts[27][3];

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(RIFT_Ghosts, rift, 0, 0, 0));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(PetscSFDestroy(&rift->ghostsf));
  /* periodic images: shift 0 first */
  for (PetscInt d = 0; d < 3; d++) shifts[0][d] = 0;
  for (PetscInt d = 0; d < dim; d++) {
    if (!rift->periodic[d]) continue;
    const PetscReal L = rift->hi[d] - rift->lo[d];
    const PetscInt  n0 = nshift;
    for (PetscInt s = 0; s < n0; s++)
      for (PetscInt sg = -1; sg <= 1; sg += 2) {
        for (PetscInt e = 0; e < 3; e++) shifts[nshift][e] = shifts[s][e];
        shifts[nshift][d] = sg * L;
        nshift++;
      }
  }
  struct Exp {
    PetscMPIInt r;
    PetscInt    i, s;
  };
  std::vector<Exp> ex;
  const PetscReal *mybox = &st->boxes[(size_t)rank * 2 * dim];
  /* each rank's box grown to cover the particles it owns (sticky ownership), and the largest growth */
  std::vector<PetscReal> ext((size_t)size * 2 * dim), myext(mybox, mybox + 2 * dim);
  for (PetscInt i = 0; i < nl; i++)
    for (PetscInt d = 0; d < dim; d++) {
      myext[d]       = PetscMin(myext[d], st->nb.xref[i * dim + d]);
      myext[dim + d] = PetscMax(myext[dim + d], st->nb.xref[i * dim + d]);
    }
  PetscCallMPI(MPI_Allgather(myext.data(), (PetscMPIInt)(2 * dim), MPIU_REAL, ext.data(), (PetscMPIInt)(2 * dim), MPIU_REAL, comm));
  PetscReal grow = 0;
  for (PetscMPIInt r = 0; r < size; r++)
    for (PetscInt d = 0; d < dim; d++) {
      const PetscReal *b = &st->boxes[(size_t)r * 2 * dim], *e = &ext[(size_t)r * 2 * dim];
      if (b[d] > -PETSC_MAX_REAL) grow = PetscMax(grow, b[d] - e[d]);
      if (b[dim + d] < PETSC_MAX_REAL) grow = PetscMax(grow, e[dim + d] - b[dim + d]);
    }
  const PetscReal inner_margin = cs + grow;
  for (PetscInt i = 0; i < nl; i++) {
    const PetscReal *x = &st->nb.xref[i * dim];
    PetscBool        inner = PETSC_TRUE; /* far inside my box: no other rank's grown box is near */
    for (PetscInt d = 0; d < dim; d++)
      if ((mybox[d] > -PETSC_MAX_REAL && x[d] - mybox[d] < inner_margin) || (mybox[dim + d] < PETSC_MAX_REAL && mybox[dim + d] - x[d] < inner_margin)) inner = PETSC_FALSE;
    if (inner && BoxDist2(mybox, x, dim) == 0) continue;
    for (PetscInt s = 0; s < nshift; s++) {
      PetscReal xs[3];
      for (PetscInt d = 0; d < dim; d++) xs[d] = x[d] + shifts[s][d];
      for (PetscMPIInt r = 0; r < size; r++) {
        if (r == rank && s == 0) continue;
        if (BoxDist2(&ext[(size_t)r * 2 * dim], xs, dim) < cs2) ex.push_back({r, i, s});
      }
    }
  }
  std::sort(ex.begin(), ex.end(), [](const Exp &a, const Exp &b) { return a.r != b.r ? a.r < b.r : (a.i != b.i ? a.i < b.i : a.s < b.s); });
  std::vector<PetscMPIInt> toranks, tocounts;
  for (size_t k = 0; k < ex.size(); k++) {
    if (toranks.empty() || toranks.back() != ex[k].r) toranks.push_back(ex[k].r), tocounts.push_back(0);
    tocounts.back()++;
  }
  PetscMPIInt  nfrom, *fromranks = NULL, *fromcounts = NULL;
  PetscCall(PetscCommBuildTwoSided(comm, 1, MPI_INT, (PetscMPIInt)toranks.size(), toranks.data(), tocounts.data(), &nfrom, &fromranks, &fromcounts));
  /* senders by rank, so ghost slots come in a fixed order */
  std::vector<PetscInt> fo(nfrom);
  std::iota(fo.begin(), fo.end(), 0);
  std::sort(fo.begin(), fo.end(), [&](PetscInt a, PetscInt b) { return fromranks[a] < fromranks[b]; });
  PetscInt ng = 0;
  std::vector<PetscInt> recvoff(nfrom + 1, 0);
  for (PetscInt k = 0; k < nfrom; k++) recvoff[k + 1] = recvoff[k] + fromcounts[fo[k]];
  ng = recvoff[nfrom];
  std::vector<PetscInt>    sendbuf(2 * ex.size()), recvbuf(2 * (size_t)ng);
  std::vector<MPI_Request> req;
  PetscMPIInt              tag;
  PetscCall(PetscCommGetNewTag(comm, &tag));
  for (size_t k = 0; k < ex.size(); k++) sendbuf[2 * k] = ex[k].i, sendbuf[2 * k + 1] = ex[k].s;
  for (PetscInt k = 0; k < nfrom; k++) {
    req.emplace_back();
    PetscCallMPI(MPI_Irecv(recvbuf.data() + 2 * recvoff[k], 2 * fromcounts[fo[k]], MPIU_INT, fromranks[fo[k]], tag, comm, &req.back()));
  }
  for (size_t k = 0, off = 0; k < toranks.size(); off += tocounts[k], k++) {
    req.emplace_back();
    PetscCallMPI(MPI_Isend(sendbuf.data() + 2 * off, 2 * tocounts[k], MPIU_INT, toranks[k], tag, comm, &req.back()));
  }
  if (!req.empty()) PetscCallMPI(MPI_Waitall((PetscMPIInt)req.size(), req.data(), MPI_STATUSES_IGNORE));
  std::vector<PetscSFNode> iremote(ng);
  st->gshift.assign((size_t)ng * dim, 0.0);
  PetscBool anyshift = PETSC_FALSE;
  for (PetscInt k = 0; k < nfrom; k++)
    for (PetscInt g = recvoff[k]; g < recvoff[k + 1]; g++) {
      iremote[g].rank  = fromranks[fo[k]];
      iremote[g].index = recvbuf[2 * g];
      for (PetscInt d = 0; d < dim; d++) st->gshift[g * dim + d] = shifts[recvbuf[2 * g + 1]][d];
      if (recvbuf[2 * g + 1]) anyshift = PETSC_TRUE;
    }
  if (!anyshift) st->gshift.clear();
  PetscCall(PetscFree(fromranks));
  PetscCall(PetscFree(fromcounts));

  PetscCall(PetscSFCreate(comm, &rift->ghostsf));
  PetscCall(PetscSFSetGraph(rift->ghostsf, nl, ng, NULL, PETSC_COPY_VALUES, iremote.data(), PETSC_COPY_VALUES));
  PetscCall(PetscSFSetUp(rift->ghostsf));
  rift->nghost = ng;
  const PetscInt nall = nl + ng;
  st->gid.resize(nall);
  st->phase.resize(nall);
  st->mass.resize(nall);
  st->nb.xref.resize((size_t)nall * dim);
  st->Yall.resize((size_t)nall * rift->bs);
  PetscCall(RiftStoreResize(rift, nl, nall));
  PetscCall(PetscSFBcastBegin(rift->ghostsf, MPIU_INT64, st->gid.data(), st->gid.data() + nl, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, MPIU_INT64, st->gid.data(), st->gid.data() + nl, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(rift->ghostsf, MPIU_INT, st->phase.data(), st->phase.data() + nl, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, MPIU_INT, st->phase.data(), st->phase.data() + nl, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(rift->ghostsf, MPIU_REAL, st->mass.data(), st->mass.data() + nl, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, MPIU_REAL, st->mass.data(), st->mass.data() + nl, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(rift->ghostsf, rift->ptype, st->nb.xref.data(), st->nb.xref.data() + (size_t)nl * dim, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, rift->ptype, st->nb.xref.data(), st->nb.xref.data() + (size_t)nl * dim, MPI_REPLACE));
  if (!st->gshift.empty())
    for (PetscInt g = 0; g < ng; g++)
      for (PetscInt d = 0; d < dim; d++) st->nb.xref[(nl + g) * dim + d] += st->gshift[g * dim + d];
  PetscCall(PetscLogEventEnd(RIFT_Ghosts, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* ghost rows of the state x (owned rows) into yghost; periodic images shifted */
PetscErrorCode RiftGhostsUpdateState(Rift rift, const PetscReal *x, PetscReal *yghost)
{
  const PetscInt dim = rift->dim, bs = rift->bs, xo = rift->xoff;

  PetscFunctionBegin;
  if (!rift->ghostsf) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(RIFT_GhostUpdate, rift, 0, 0, 0));
  PetscCall(PetscSFBcastBegin(rift->ghostsf, rift->rowtype, x, yghost, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, rift->rowtype, x, yghost, MPI_REPLACE));
  const std::vector<PetscReal> &s = rift->st->gshift;
  if (!s.empty())
    for (PetscInt g = 0; g < rift->nghost; g++)
      for (PetscInt d = 0; d < dim; d++) yghost[g * bs + xo + d] += s[g * dim + d];
  PetscCall(PetscLogEventEnd(RIFT_GhostUpdate, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/*
  RiftGhostsUpdatePacked - a module's values computed for owned particles in a packed (cell-order)
  array arr[k*stride + off + c], c < n, copied to the ghost copies of those particles.  Collective.
*/
PetscErrorCode RiftGhostsUpdatePacked(Rift rift, PetscReal *arr, PetscInt stride, PetscInt off, PetscInt n)
{
  const PetscInt   nl = rift->nlocal, ng = rift->nghost;
  const PetscInt  *ip = rift->st->iperm.data();
  MPI_Datatype     t;

  PetscFunctionBegin;
  if (!rift->ghostsf) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(RIFT_GhostUpdate, rift, 0, 0, 0));
  std::vector<PetscReal> &bo = rift->st->gbuf[0], &bg = rift->st->gbuf[1]; /* kept: no allocation per call */
  bo.resize((size_t)nl * n);
  bg.resize((size_t)ng * n);
  for (PetscInt i = 0; i < nl; i++)
    for (PetscInt c = 0; c < n; c++) bo[i * n + c] = arr[ip[i] * stride + off + c];
  PetscCheck(n >= 1 && n <= RIFT_MAX_GHOST_UNIT, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Ghost update of %" PetscInt_FMT " values per particle; at most %d", n, RIFT_MAX_GHOST_UNIT);
  if (rift->unittype[n - 1] == MPI_DATATYPE_NULL) { /* made once per width, freed with the Rift */
    PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)n, MPIU_REAL, &rift->unittype[n - 1]));
    PetscCallMPI(MPI_Type_commit(&rift->unittype[n - 1]));
  }
  t = rift->unittype[n - 1];
  PetscCall(PetscSFBcastBegin(rift->ghostsf, t, bo.data(), bg.data(), MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, t, bo.data(), bg.data(), MPI_REPLACE));
  for (PetscInt g = 0; g < ng; g++)
    for (PetscInt c = 0; c < n; c++) arr[ip[nl + g] * stride + off + c] = bg[g * n + c];
  PetscCall(PetscLogEventEnd(RIFT_GhostUpdate, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/*
  RiftRedistribute - at a neighbour-list rebuild (and at set-up): wrap periodic positions, take
  the positions at build, rebalance if asked, migrate particles to their owners, rebuild the
  ghosts and the lists.  fromxref: the positions at build are already in xref (set-up, restart).
*/
PetscErrorCode RiftRedistribute(Rift rift, PetscBool fromxref)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  RiftStore     *st   = rift->st;
  const PetscInt dim = rift->dim, bs = rift->bs;
  PetscMPIInt    size, rank;
  PetscInt       step = 0;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rift->ts) PetscCall(TSGetStepNumber(rift->ts, &step));
  if (!fromxref) {
    PetscReal *x;
    PetscCall(VecGetArray(rift->X, &x));
    for (PetscInt i = 0; i < rift->nlocal; i++)
      for (PetscInt d = 0; d < dim; d++) {
        if (!rift->periodic[d]) continue;
        const PetscReal L = rift->hi[d] - rift->lo[d];
        PetscReal      &xi = x[i * bs + rift->xoff + d];
        if (xi >= rift->hi[d]) xi -= L;
        else if (xi < rift->lo[d]) xi += L;
      }
    PetscCall(VecRestoreArray(rift->X, &x));
    PetscCall(RiftWallLeakCheck_Private(rift, step)); /* water inside a wall's layers: a leak, not an outflow */
    { /* what left through an open face is removed here, before anything counts it (docs/boundaries.md) */
      std::vector<char> gone;
      PetscInt64        nleave;
      PetscCall(RiftOutflowBook_Private(rift, gone, &nleave));
      if (nleave) { /* every particle stays on its rank (the owners of the last build); only the leavers go */
        std::vector<PetscMPIInt> self(rift->nlocal, rank);
        PetscCall(PetscLogEventBegin(RIFT_Migrate, rift, 0, 0, 0));
        PetscCall(RiftMigrate(rift, self, step, -1, &gone));
        PetscCall(PetscLogEventEnd(RIFT_Migrate, rift, 0, 0, 0));
        rift->nremovals++;
      }
    }
    PetscCall(VecGetArray(rift->X, &x));
    st->nb.xref.resize((size_t)rift->nlocal * dim);
    for (PetscInt i = 0; i < rift->nlocal; i++)
      for (PetscInt d = 0; d < dim; d++) st->nb.xref[i * dim + d] = x[i * bs + rift->xoff + d];
    PetscCall(VecRestoreArray(rift->X, &x));
  }
  PetscBool rebalanced = PETSC_FALSE;
  if (size > 1 || rift->decomp_ready == PETSC_FALSE) {
    /* rebalance: at set-up, and when the imbalance of the work exceeds the threshold (RCB only) */
    PetscReal imb = 1;
    if (rift->decomp_ready) PetscCall(RiftLoad(rift, &imb));
    if (!rift->decomp_ready || (rift->parttype == RIFT_PARTITION_RCB && imb > rift->balance_threshold)) {
      PetscCall(PetscLogEventBegin(RIFT_Balance, rift, 0, 0, 0));
      if (rift->parttype == RIFT_PARTITION_RCB) PetscCall(RiftRCBCompute(rift, st->nb.xref.data(), rift->nlocal));
      else PetscCall(RiftDMDAPartition(rift));
      RiftOpenBoxes(rift);
      if (rift->decomp_ready) rift->nrebalance++;
      rift->decomp_ready = PETSC_TRUE;
      rebalanced         = PETSC_TRUE;
      PetscCall(PetscLogEventEnd(RIFT_Balance, rift, 0, 0, 0));
    }
  }
  if (size > 1) {
    std::vector<PetscMPIInt> owner;
    PetscInt64               nsend = 0, gsend;
    PetscCall(RiftOwners(rift, st->nb.xref.data(), rift->nlocal, owner));
    if (!rebalanced) { /* sticky: stay unless well outside the own box */
      const PetscReal *mybox = &st->boxes[(size_t)rank * 2 * dim], tol = RiftStickiness(rift);
      for (PetscInt i = 0; i < rift->nlocal; i++)
        if (owner[i] != rank && BoxDist2(mybox, &st->nb.xref[i * dim], dim) <= tol * tol) owner[i] = rank;
    }
    for (PetscInt i = 0; i < rift->nlocal; i++) nsend += owner[i] != rank;
    PetscCallMPI(MPI_Allreduce(&nsend, &gsend, 1, MPIU_INT64, MPI_SUM, comm));
    const PetscInt64 drop = rift->nmigrate ? -1 : rift->droptest;
    if (gsend > 0 || drop >= 0) {
      PetscCall(PetscLogEventBegin(RIFT_Migrate, rift, 0, 0, 0));
      PetscCall(RiftMigrate(rift, owner, step, drop, NULL));
      rift->nmigrate++;
      rift->nmoved += gsend;
      PetscCall(PetscLogEventEnd(RIFT_Migrate, rift, 0, 0, 0));
    }
    PetscCall(RiftLoad(rift, &rift->imbalance));
  } else rift->imbalance = 1.0;
  PetscCall(RiftReorderLocal(rift));
  if (size > 1 || rift->periodic[0] || rift->periodic[1] || rift->periodic[2]) PetscCall(RiftGhostsBuild(rift));
  else {
    rift->nghost = 0;
    PetscCall(PetscSFDestroy(&rift->ghostsf));
    PetscCall(RiftStoreResize(rift, rift->nlocal, rift->nlocal));
  }
  rift->nbuildcalls++;
  PetscCall(RiftNeighborsBuild(rift));
  PetscFunctionReturn(0);
}

/* -rift_view: the decomposition and its balance */
PetscErrorCode RiftDecompView(Rift rift, PetscViewer viewer)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt size;
  PetscInt    v[2] = {rift->nlocal, rift->nghost}, mn[2], mx[2];
  PetscInt64  g = rift->nghost, gs;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Allreduce(v, mn, 2, MPIU_INT, MPI_MIN, comm));
  PetscCallMPI(MPI_Allreduce(v, mx, 2, MPIU_INT, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&g, &gs, 1, MPIU_INT64, MPI_SUM, comm));
  const char *per = rift->periodic[0] ? (rift->periodic[1] ? "periodic in x and y" : "periodic in x") : (rift->periodic[1] ? "periodic in y" : "not periodic");
  PetscReal imb;
  PetscCall(RiftLoad(rift, &imb));
  PetscCall(PetscViewerASCIIPrintf(viewer, "ranks: %d, partition %s, %s; particles per rank %" PetscInt_FMT " to %" PetscInt_FMT " (max/mean %.3f); work imbalance max/mean %.3f (phase-weighted; rebalance above %.3f)\n", size, rift->parttype == RIFT_PARTITION_RCB ? "rcb" : "dmda", per, mn[0], mx[0], (double)(mx[0] * (PetscReal)size / (PetscReal)PetscMax(rift->nglobal, 1)), (double)imb, (double)rift->balance_threshold));
  PetscCall(PetscViewerASCIIPrintf(viewer, "ghosts per rank %" PetscInt_FMT " to %" PetscInt_FMT " (%.3f of the particles); %" PetscInt_FMT " rebuilds, %" PetscInt_FMT " migrations moved %" PetscInt64_FMT " particles, %" PetscInt_FMT " rebalances\n", mn[1], mx[1], (double)gs / (double)PetscMax(rift->nglobal, 1), rift->nbuildcalls, rift->nmigrate, rift->nmoved, rift->nrebalance));
  { /* which phase's Verlet test asked for the rebuilds (docs/performance.md: skins per phase) */
    char line[256] = "rebuilds asked for by the Verlet test of:", piece[64];
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++)
      if (rift->nphase[p] && rift->mobile[p]) {
        PetscCall(PetscSNPrintf(piece, sizeof(piece), " %s %" PetscInt_FMT, RiftPhases[p], rift->st->nb.triggered[p]));
        PetscCall(PetscStrlcat(line, piece, sizeof(line)));
      }
    PetscCall(PetscViewerASCIIPrintf(viewer, "%s\n", line));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode RiftParallelDestroy(Rift rift)
{
  PetscFunctionBegin;
  PetscCall(PetscSFDestroy(&rift->ghostsf));
  if (rift->rowtype != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&rift->rowtype));
  if (rift->fieldtype != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&rift->fieldtype));
  if (rift->ptype != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&rift->ptype));
  for (PetscInt k = 0; k < RIFT_MAX_GHOST_UNIT; k++)
    if (rift->unittype[k] != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&rift->unittype[k]));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftAllGatherReals_Private(MPI_Comm comm, const std::vector<PetscReal> &mine, std::vector<PetscReal> &all)
{
  PetscMPIInt size, n;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(PetscMPIIntCast((PetscInt64)mine.size(), &n));
  std::vector<PetscMPIInt> cnt(size), off(size + 1, 0);
  PetscCallMPI(MPI_Allgather(&n, 1, MPI_INT, cnt.data(), 1, MPI_INT, comm));
  for (PetscMPIInt k = 0; k < size; k++) PetscCall(PetscMPIIntCast((PetscInt64)off[k] + cnt[k], &off[k + 1]));
  all.resize((size_t)off[size]);
  PetscCallMPI(MPI_Allgatherv(mine.data(), n, MPIU_REAL, all.data(), cnt.data(), off.data(), MPIU_REAL, comm));
  PetscFunctionReturn(0);
}
