/* O(N) cell list and Verlet neighbour lists over owned + ghost particles.

   Lists hold every pair closer than support + skin, grouped by the neighbour's phase; inside a
   group the order is (cell scan order, global id).  Both depend only on positions and ids, not
   on the rank layout, so sums over neighbours are the same bit for bit on any number of ranks. */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <algorithm>
#include <numeric>
#include <utility>

/* Places of the cells on a Morton curve (bits of the cell coordinates interleaved), computed
   once per grid.  Storing particles cell by cell along it keeps the 3^dim cells a pair loop reads
   close together even when the water spreads into a wide, thin layer. */
const PetscInt *RiftCellRanks(Rift rift, const RiftCellGrid *g)
{
  std::vector<PetscInt> &r = rift->st->nb.cellrank;
  if ((PetscInt)r.size() == g->ntot) return r.data();
  std::vector<std::pair<uint64_t, PetscInt>> key(g->ntot);
  for (PetscInt c = 0; c < g->ntot; c++) {
    PetscInt rem = c, ic[3] = {0, 0, 0};
    for (PetscInt d = 0; d < g->dim; d++) ic[d] = rem % g->nc[d], rem /= g->nc[d];
    uint64_t m = 0;
    for (int b = 0; b < 21; b++)
      for (PetscInt d = 0; d < g->dim; d++) m |= (uint64_t)((ic[d] >> b) & 1) << (b * g->dim + d);
    key[c] = {m, c};
  }
  std::sort(key.begin(), key.end());
  r.resize(g->ntot);
  for (PetscInt k = 0; k < g->ntot; k++) r[key[k].second] = k;
  return r.data();
}

/*
  RiftSortByCell - order[k] = the particle at place k when n particles at x are sorted by the Morton
  place of their cell, then by global id inside a cell (a counting sort; cells hold a dozen
  particles, usually already in id order).  cellof[i]: linear cell of particle i; start[r]: first
  place of the cell at Morton place r.
*/
void RiftSortByCell(const RiftCellGrid *grid, const PetscInt *crank, const PetscReal *x, const PetscInt64 *gid, PetscInt n, std::vector<PetscInt> &cellof, std::vector<PetscInt> &start, std::vector<PetscInt> &order)
{
  cellof.resize(n);
  order.resize(n);
  start.assign(grid->ntot + 1, 0);
  for (PetscInt i = 0; i < n; i++) {
    cellof[i] = RiftCellIndex(grid, x + i * grid->dim);
    start[crank[cellof[i]] + 1]++;
  }
  for (PetscInt c = 0; c < grid->ntot; c++) start[c + 1] += start[c];
  std::vector<PetscInt> pos(start.begin(), start.end() - 1);
  for (PetscInt i = 0; i < n; i++) order[pos[crank[cellof[i]]]++] = i;
  for (PetscInt c = 0; c < grid->ntot; c++) {
    PetscInt *b = order.data() + start[c], *e = order.data() + start[c + 1];
    for (PetscInt *p = b + 1; p < e; p++)
      for (PetscInt *q = p; q > b && gid[q[-1]] > gid[q[0]]; q--) std::swap(q[-1], q[0]);
  }
}

PetscErrorCode RiftNeighborsBuild(Rift rift)
{
  RiftStore      *st = rift->st;
  RiftNeighbors  &nb = st->nb;
  const PetscInt  dim = rift->dim, nl = rift->nlocal, nall = rift->nlocal + rift->nghost;
  PetscReal       cs2[RIFT_NUM_PHASES][RIFT_NUM_PHASES]; /* per pair of phases: its support (larger h) + its skin */
  for (PetscInt a = 0; a < RIFT_NUM_PHASES; a++)
    for (PetscInt b = 0; b < RIFT_NUM_PHASES; b++) {
      const PetscReal cs = rift->kernel.f.support * RiftPairH(rift, a, b) + RiftPairSkin(rift, a, b) * rift->dp;
      cs2[a][b]          = cs * cs;
    }

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(RIFT_Neighbors, rift, 0, 0, 0));
  /* everything follows from the positions at build (owned, then ghosts): see RiftRedistribute() */
  const PetscReal *xb = nb.xref.data();
  PetscCheck((PetscInt)nb.xref.size() >= nall * dim, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Neighbour build without build positions");

  RiftCellGrid grid;
  RiftCellGridSetUp(rift, &grid);
  const PetscInt *nc = grid.nc, *crank = RiftCellRanks(rift, &grid);
  std::vector<PetscInt> &perm = st->perm;
  RiftSortByCell(&grid, crank, xb, st->gid.data(), nall, nb.cellof, nb.cellstart, perm);
  /* packed positions and phases for the scan (the rhs refreshes the rest of the hot array) */
  const PetscInt HS = RIFT_HOT(dim);
  st->hot.resize((size_t)(nall + 1) * HS);
  { /* the phantom particle nall pads the vectorised loops' neighbour lists: far away, no mass, no volume */
    PetscReal *ph = st->hot.data() + (size_t)nall * HS;
    for (PetscInt c = 0; c < HS; c++) ph[c] = 0;
    for (PetscInt d = 0; d < dim; d++) ph[d] = 1e30;
    ph[RIFT_HOT_RHO(dim)] = 1;
  }
  st->iperm.resize(nall);
  std::vector<PetscInt> &pph = st->hph;
  pph.resize(nall);
  for (PetscInt k = 0; k < nall; k++) {
    const PetscInt i = perm[k];
    for (PetscInt d = 0; d < dim; d++) st->hot[k * HS + d] = xb[i * dim + d];
    pph[k]      = st->phase[i];
    st->iperm[i] = k;
  }
  const PetscReal *hx = st->hot.data();

  /* lists for owned particles, by packed index */
  nb.off.assign((size_t)nall * RIFT_NUM_PHASES + 1, 0);
  nb.nbr.clear();
  nb.nbr.reserve((size_t)nl * (dim == 2 ? 40 : 150));
  std::vector<PetscInt> tmp[RIFT_NUM_PHASES];
  for (PetscInt k = 0; k < nall; k++) {
    const PetscInt i = perm[k];
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) tmp[p].clear();
    if (i < nl) {
      const PetscInt   pi = pph[k];
      const PetscReal *xi = hx + k * HS;
      PetscInt         ci[3] = {0, 0, 0}, rem = nb.cellof[i];
      for (PetscInt d = 0; d < dim; d++) {
        ci[d] = rem % nc[d];
        rem /= nc[d];
      }
      const PetscInt zlo = dim == 3 ? -1 : 0, zhi = dim == 3 ? 1 : 0;
      for (PetscInt dz = zlo; dz <= zhi; dz++)
        for (PetscInt dy = -1; dy <= 1; dy++)
          for (PetscInt dx = -1; dx <= 1; dx++) {
            const PetscInt cx = ci[0] + dx, cy = ci[1] + dy, cz = ci[2] + dz;
            if (cx < 0 || cx >= nc[0] || cy < 0 || cy >= nc[1] || cz < 0 || cz >= nc[2]) continue;
            const PetscInt c = crank[cx + nc[0] * (cy + nc[1] * cz)];
            for (PetscInt j = nb.cellstart[c]; j < nb.cellstart[c + 1]; j++) {
              if (j == k || !rift->pairs[pi][pph[j]]) continue;
              const PetscReal *xj = hx + j * HS;
              PetscReal        r2 = 0;
              for (PetscInt d = 0; d < dim; d++) r2 += (xi[d] - xj[d]) * (xi[d] - xj[d]);
              if (r2 < cs2[pi][pph[j]]) tmp[pph[j]].push_back(j);
            }
          }
    }
    for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
      nb.off[k * RIFT_NUM_PHASES + p] = (PetscInt)nb.nbr.size();
      nb.nbr.insert(nb.nbr.end(), tmp[p].begin(), tmp[p].end());
    }
  }
  nb.off[(size_t)nall * RIFT_NUM_PHASES] = (PetscInt)nb.nbr.size();
  nb.npairs_water = 0; /* listed pairs of owned water particles, for the flop count of the water module */
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) nb.owned[p].clear();
  nb.wet.clear();
  for (PetscInt k = 0; k < nall; k++) {
    if (perm[k] >= nl) continue;
    nb.owned[pph[k]].push_back(k);
    if (pph[k] == RIFT_PHASE_WATER) nb.npairs_water += nb.off[(k + 1) * RIFT_NUM_PHASES] - nb.off[k * RIFT_NUM_PHASES];
    if (pph[k] == RIFT_PHASE_ROCK && nb.off[k * RIFT_NUM_PHASES + RIFT_PHASE_WATER + 1] > nb.off[k * RIFT_NUM_PHASES + RIFT_PHASE_WATER]) nb.wet.push_back(k);
  }
  nb.nbuilds++;
  PetscCall(PetscLogEventEnd(RIFT_Neighbors, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* A rebuild is due once two particles may close the skin of their pair before the coming step ends.  Each
   phase p is tested against its own skin s_p: 2 max_{i in p} (|x_i - x_i^build| + 2 dt |v_i|) >= s_p.  While
   no phase fails, a pair (a, b) of phases (p, q) outside its list (support + (s_p + s_q)/2 at the build) has
   come closer by less than s_p/2 + s_q/2 and stays outside the support; so fast water with a wide skin no
   longer rebuilds at the pace the still rock's narrow skin would set.  The decision is global (MPI_MAX), so
   every rank layout rebuilds at the same steps. */
PetscErrorCode RiftNeighborsCheck(Rift rift, const PetscReal *x, PetscReal dt, PetscBool *rebuild)
{
  const RiftNeighbors &nb = rift->st->nb;
  const PetscInt       dim = rift->dim, bs = rift->bs, NP = RIFT_NUM_PHASES;
  PetscReal            m[RIFT_NUM_PHASES + 1] = {0}, g[RIFT_NUM_PHASES + 1]; /* + 1: particles beyond an open face */

  PetscFunctionBegin;
  if (rift->chk.valid) { /* the end-of-step pass measured the state: two upper bounds for the coming step dt */
    for (PetscInt p = 0; p < NP; p++) m[p] = PetscMin(rift->chk.dmax[p] + 2.0 * dt * rift->chk.vmax[p], rift->chk.dvmax[p] * PetscMax(1.0, dt / rift->chk.dt));
    m[NP] = rift->chk.nout;
  } else
    for (PetscInt i = 0; i < rift->nlocal; i++) {
      PetscInt f;
      PetscCall(RiftFaceOf_Private(rift, x + (size_t)i * bs + rift->xoff, &f));
      if (f >= 0 && rift->open[f]) m[NP] = 1;
      PetscReal r2 = 0, v2 = 0;
      for (PetscInt d = 0; d < dim; d++) {
        const PetscReal dd = x[i * bs + rift->xoff + d] - nb.xref[i * dim + d], v = x[i * bs + rift->voff + d];
        r2 += dd * dd;
        v2 += v * v;
      }
      const PetscInt p = rift->st->phase[i];
      m[p]             = PetscMax(m[p], std::sqrt(r2) + 2.0 * dt * std::sqrt(v2));
    }
  rift->chk.valid = PETSC_FALSE; /* used once: the next step measures again */
  PetscCallMPI(MPI_Allreduce(m, g, NP + 1, MPIU_REAL, MPI_MAX, PetscObjectComm((PetscObject)rift)));
  *rebuild = (PetscBool)(g[NP] > 0); /* a particle beyond an open face is removed at a rebuild (docs/boundaries.md) */
  for (PetscInt p = 0; p < NP; p++)
    if (2.0 * g[p] >= nb.skinph[p] * rift->dp && g[p] > 0) *rebuild = PETSC_TRUE, rift->st->nb.triggered[p]++;
  PetscFunctionReturn(0);
}
