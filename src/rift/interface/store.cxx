/* The particle store (docs/particles.md): one registry of the per-particle fields, each declared once by the
   core or by the module that owns it with what it is (integrated, migrated, ghosted, checkpointed, written),
   and the sparse per-pair store of the contact springs.

   Which array is the truth:
   - during a step: the TS solution rift->X for the integrated fields (x, v, rho, tau, ...), and
     RiftStore::field[id] (owned rows, local order) for the others; ghost rows of both are copies,
     refreshed before every right-hand side (RiftGhostsUpdateState, RiftGhostsUpdateFields);
   - during a migration: the DMSwarm, which carries every integrated and migrated field (and the KDK
     rates) for the moment of DMSwarmMigrate only; the pair entries travel beside it
     (RiftStoreMigratePairs);
   - in output and checkpoints: the written and checkpointed fields, read from the arrays above. */
#include <rift/private/riftimpl.h>
#include <petscsf.h>
#include <algorithm>
#include <numeric>

/*
  RiftFieldRegister - declares a per-particle field of bs reals (collective, before the particles exist).
  flags: RiftFieldFlag; RIFT_FIELD_INTEGRATED makes it a component of the TS state (it then also migrates,
  checkpoints and is ghosted with the state).  A name registered twice (water and rock both declare
  "density") gives the same field; the flags are merged and the sizes must agree.
*/
/* The names of a field's components (comma-separated, as many as its values per particle): the output writes each as
   a named scalar beside the field (damage_mode, failure_time, ...), so ParaView shows them without guessing. */
PetscErrorCode RiftFieldSetComponents(Rift rift, PetscInt id, const char names[])
{
  PetscInt n = 1;

  PetscFunctionBegin;
  PetscCheck(id >= 0 && id < rift->nfield, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "No field %" PetscInt_FMT, id);
  for (const char *c = names; *c; c++) n += *c == ',';
  PetscCheck(n == rift->field[id].bs, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "Field %s has %" PetscInt_FMT " values per particle, but %" PetscInt_FMT " component names (%s)", rift->field[id].name, rift->field[id].bs, n, names);
  PetscCall(PetscStrncpy(rift->field[id].comps, names, sizeof(rift->field[id].comps)));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftFieldRegister(Rift rift, const char name[], PetscInt bs, PetscInt flags, PetscInt *id)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscCheck(bs > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Field %s: %" PetscInt_FMT " values per particle must be positive", name, bs);
  if (flags & RIFT_FIELD_INTEGRATED) flags |= RIFT_FIELD_MIGRATED | RIFT_FIELD_CHECKPOINTED | RIFT_FIELD_GHOSTED;
  for (PetscInt f = 0; f < rift->nfield; f++) {
    PetscBool same;
    PetscCall(PetscStrcmp(rift->field[f].name, name, &same));
    if (!same) continue;
    PetscCheck(rift->field[f].bs == bs, comm, PETSC_ERR_ARG_INCOMP, "Field %s registered with %" PetscInt_FMT " and %" PetscInt_FMT " values per particle", name, rift->field[f].bs, bs);
    PetscCheck(!(rift->field[f].flags & RIFT_FIELD_INTEGRATED) == !(flags & RIFT_FIELD_INTEGRATED), comm, PETSC_ERR_ARG_INCOMP, "Field %s registered both as integrated and as not integrated", name);
    rift->field[f].flags |= flags;
    *id = f;
    PetscFunctionReturn(0);
  }
  PetscCheck(!rift->swarm, comm, PETSC_ERR_ORDER, "Field %s: fields are registered in the modules' set-up, before the particles exist", name);
  PetscCheck(rift->nfield < RIFT_MAX_FIELDS, comm, PETSC_ERR_ARG_OUTOFRANGE, "More than %d particle fields", RIFT_MAX_FIELDS);
  RiftField *fd = &rift->field[rift->nfield];
  PetscCall(PetscStrncpy(fd->name, name, sizeof(fd->name)));
  fd->bs    = bs;
  fd->flags = flags;
  fd->off   = -1;
  fd->comps[0] = 0;
  if (flags & RIFT_FIELD_INTEGRATED) {
    fd->off = rift->bs;
    rift->bs += bs;
  }
  *id = rift->nfield++;
  PetscFunctionReturn(0);
}

/* A component of the integrated state (written to the output); *off is its offset in the state block */
PetscErrorCode RiftStateAddComponent(Rift rift, const char name[], PetscInt bs, PetscInt *off)
{
  PetscInt id = -1;

  PetscFunctionBegin;
  PetscCall(RiftFieldRegister(rift, name, bs, RIFT_FIELD_INTEGRATED | RIFT_FIELD_WRITTEN, &id));
  *off = rift->field[id].off;
  PetscFunctionReturn(0);
}

/* A module that lets particles sleep asks for the field "asleep" (kept and written; 1: the particle is not
   integrated), which the core honours: rates zeroed after every right-hand side, the load balance weighted
   (RiftParticleWeight).  docs/performance.md, "Sleeping far-field rock". */
PetscErrorCode RiftSleepEnable_Private(Rift rift, PetscInt *fid)
{
  PetscFunctionBegin;
  PetscCall(RiftFieldRegister(rift, "asleep", 1, RIFT_FIELD_KEPT | RIFT_FIELD_WRITTEN, &rift->fid_asleep));
  if (fid) *fid = rift->fid_asleep;
  PetscFunctionReturn(0);
}

/* the id of a registered field, -1 if there is none of that name */
PetscErrorCode RiftFieldFind(Rift rift, const char name[], PetscInt *id)
{
  PetscFunctionBegin;
  *id = -1;
  for (PetscInt f = 0; f < rift->nfield && *id < 0; f++) {
    PetscBool same;
    PetscCall(PetscStrcmp(rift->field[f].name, name, &same));
    if (same) *id = f;
  }
  PetscFunctionReturn(0);
}

/* A sparse per-pair store of nv reals per entry (see RiftPairStore) */
PetscErrorCode RiftPairStoreRegister(Rift rift, const char name[], PetscInt nv, PetscInt *id)
{
  PetscFunctionBegin;
  PetscCheck(rift->npairstore < RIFT_MAX_PAIRSTORES, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "More than %d pair stores", RIFT_MAX_PAIRSTORES);
  PetscCheck(nv > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Pair store %s: %" PetscInt_FMT " values per entry must be positive", name, nv);
  RiftPairStore &ps = rift->st->pairs[rift->npairstore];
  PetscCall(PetscStrncpy(ps.name, name, sizeof(ps.name)));
  ps.nv = nv;
  ps.start.assign((size_t)rift->nlocal + 1, 0);
  ps.partner.clear();
  ps.val.clear();
  *id = rift->npairstore++;
  PetscFunctionReturn(0);
}

/*
  RiftPairStoreUpdate - after a step: keeps the entries e with keep[e] (in place), and adds an entry of zeros
  for each (owned particle, partner gid) in fresh, which must not be present yet.  Entries of a particle stay
  in the order they were made.
*/
PetscErrorCode RiftPairStoreUpdate(Rift rift, PetscInt id, const char keep[], const std::vector<std::pair<PetscInt, PetscInt64>> &fresh)
{
  RiftPairStore &ps = rift->st->pairs[id];
  const PetscInt nl = rift->nlocal, nv = ps.nv;

  PetscFunctionBegin;
  if (fresh.empty() && std::all_of(keep, keep + ps.Size(), [](char k) { return k != 0; })) PetscFunctionReturn(0); /* nothing changes */
  std::vector<PetscInt> nnew((size_t)nl, 0);
  for (const auto &f : fresh) nnew[f.first]++;
  std::vector<PetscInt>   start((size_t)nl + 1, 0);
  std::vector<PetscInt64> partner;
  std::vector<PetscReal>  val;
  for (PetscInt i = 0; i < nl; i++) {
    PetscInt n = nnew[i];
    for (PetscInt e = ps.start[i]; e < ps.start[i + 1]; e++) n += keep[e] ? 1 : 0;
    start[i + 1] = start[i] + n;
  }
  partner.resize(start[nl]);
  val.assign((size_t)start[nl] * nv, 0.0);
  std::vector<PetscInt> pos(start.begin(), start.end() - 1);
  for (PetscInt i = 0; i < nl; i++)
    for (PetscInt e = ps.start[i]; e < ps.start[i + 1]; e++) {
      if (!keep[e]) continue;
      const PetscInt q = pos[i]++;
      partner[q]       = ps.partner[e];
      for (PetscInt c = 0; c < nv; c++) val[(size_t)q * nv + c] = ps.val[(size_t)e * nv + c];
    }
  for (const auto &f : fresh) partner[pos[f.first]++] = f.second;
  ps.start.swap(start);
  ps.partner.swap(partner);
  ps.val.swap(val);
  PetscFunctionReturn(0);
}

/* sizes of the non-integrated fields for nl owned and nall - nl ghost particles (new rows are 0) */
PetscErrorCode RiftStoreResize(Rift rift, PetscInt nl, PetscInt nall)
{
  PetscFunctionBegin;
  for (PetscInt f = 0; f < rift->nfield; f++)
    if (!(rift->field[f].flags & RIFT_FIELD_INTEGRATED)) rift->st->field[f].resize((size_t)nall * rift->field[f].bs, 0.0);
  PetscFunctionReturn(0);
}

/* the owned rows of the migrated and written fields and the pair entries follow the local reordering:
   new place j holds the particle that was at order[j] */
PetscErrorCode RiftStorePermute(Rift rift, const PetscInt order[])
{
  const PetscInt nl = rift->nlocal;

  PetscFunctionBegin;
  for (PetscInt f = 0; f < rift->nfield; f++) {
    const RiftField &fd = rift->field[f];
    if ((fd.flags & RIFT_FIELD_INTEGRATED) || !(fd.flags & (RIFT_FIELD_MIGRATED | RIFT_FIELD_WRITTEN))) continue;
    std::vector<PetscReal> &a = rift->st->field[f];
    if ((PetscInt)a.size() < nl * fd.bs) continue;
    std::vector<PetscReal> t((size_t)nl * fd.bs);
    for (PetscInt j = 0; j < nl; j++)
      for (PetscInt c = 0; c < fd.bs; c++) t[(size_t)j * fd.bs + c] = a[(size_t)order[j] * fd.bs + c];
    std::copy(t.begin(), t.end(), a.begin());
  }
  for (PetscInt p = 0; p < rift->npairstore; p++) {
    RiftPairStore          &ps = rift->st->pairs[p];
    const PetscInt          nv = ps.nv;
    std::vector<PetscInt>   start((size_t)nl + 1, 0);
    std::vector<PetscInt64> partner(ps.partner.size());
    std::vector<PetscReal>  val(ps.val.size());
    for (PetscInt j = 0; j < nl; j++) {
      const PetscInt i = order[j], n = ps.start[i + 1] - ps.start[i];
      start[j + 1]     = start[j] + n;
      for (PetscInt k = 0; k < n; k++) {
        partner[start[j] + k] = ps.partner[ps.start[i] + k];
        for (PetscInt c = 0; c < nv; c++) val[(size_t)(start[j] + k) * nv + c] = ps.val[(size_t)(ps.start[i] + k) * nv + c];
      }
    }
    ps.start.swap(start);
    ps.partner.swap(partner);
    ps.val.swap(val);
  }
  PetscFunctionReturn(0);
}

/*
  RiftStoreMigratePairs - in a migration, after the particles arrived (rift->st->gid holds the new owned
  particles in global-id order): the pair entries of old local particle i (global id oldgid[i]) go to rank
  owner[i], and every rank files what it holds under its owners' new local indices, each particle's entries
  ordered by partner id.  Collective.
*/
PetscErrorCode RiftStoreMigratePairs(Rift rift, const std::vector<PetscMPIInt> &owner, const std::vector<PetscInt64> &oldgid)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  const PetscInt nold = (PetscInt)oldgid.size(), nl = rift->nlocal;
  PetscMPIInt    size, rank;

  PetscFunctionBegin;
  if (!rift->npairstore) PetscFunctionReturn(0);
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const PetscInt64 *gid = rift->st->gid.data();
  for (PetscInt p = 0; p < rift->npairstore; p++) {
    RiftPairStore &ps = rift->st->pairs[p];
    const PetscInt nv = ps.nv, W = 2 + nv; /* a row: owner gid, partner gid, values (ids are exact in a double below 2^53) */
    /* rows by destination rank */
    std::vector<PetscInt> cnt(size, 0);
    for (PetscInt i = 0; i < nold; i++) cnt[owner[i]] += ps.start[i + 1] - ps.start[i];
    std::vector<PetscInt> off(size + 1, 0);
    for (PetscMPIInt r = 0; r < size; r++) off[r + 1] = off[r] + cnt[r];
    std::vector<PetscReal> send((size_t)off[size] * W);
    {
      std::vector<PetscInt> pos(off.begin(), off.end() - 1);
      for (PetscInt i = 0; i < nold; i++)
        for (PetscInt e = ps.start[i]; e < ps.start[i + 1]; e++) {
          PetscReal *row = &send[(size_t)pos[owner[i]]++ * W];
          row[0]         = (PetscReal)oldgid[i];
          row[1]         = (PetscReal)ps.partner[e];
          for (PetscInt c = 0; c < nv; c++) row[2 + c] = ps.val[(size_t)e * nv + c];
        }
    }
    std::vector<PetscMPIInt> toranks, tocounts;
    for (PetscMPIInt r = 0; r < size; r++)
      if (r != rank && cnt[r]) toranks.push_back(r), tocounts.push_back((PetscMPIInt)(cnt[r] * W));
    PetscMPIInt  nfrom, *fromranks = NULL, *fromcounts = NULL;
    PetscCall(PetscCommBuildTwoSided(comm, 1, MPI_INT, (PetscMPIInt)toranks.size(), toranks.data(), tocounts.data(), &nfrom, &fromranks, &fromcounts));
    std::vector<PetscInt> roff(nfrom + 1, 0);
    for (PetscMPIInt k = 0; k < nfrom; k++) roff[k + 1] = roff[k] + fromcounts[k];
    const PetscInt           nself = cnt[rank] * W;
    std::vector<PetscReal>   recv((size_t)roff[nfrom] + nself);
    std::vector<MPI_Request> req;
    PetscMPIInt              tag;
    PetscCall(PetscCommGetNewTag(comm, &tag));
    for (PetscMPIInt k = 0; k < nfrom; k++) {
      req.emplace_back();
      PetscCallMPI(MPI_Irecv(recv.data() + roff[k], fromcounts[k], MPIU_REAL, fromranks[k], tag, comm, &req.back()));
    }
    for (size_t k = 0; k < toranks.size(); k++) {
      req.emplace_back();
      PetscCallMPI(MPI_Isend(send.data() + (size_t)off[toranks[k]] * W, tocounts[k], MPIU_REAL, toranks[k], tag, comm, &req.back()));
    }
    std::copy(send.begin() + (size_t)off[rank] * W, send.begin() + (size_t)off[rank + 1] * W, recv.begin() + roff[nfrom]);
    if (!req.empty()) PetscCallMPI(MPI_Waitall((PetscMPIInt)req.size(), req.data(), MPI_STATUSES_IGNORE));
    PetscCall(PetscFree(fromranks));
    PetscCall(PetscFree(fromcounts));
    /* file the rows under the owners' new local indices */
    const PetscInt nrow = (PetscInt)(recv.size() / W);
    struct Row {
      PetscInt   i;
      PetscInt64 g;
      PetscInt   r;
    };
    std::vector<Row> rows(nrow);
    PetscInt         bad = -1;
    for (PetscInt r = 0; r < nrow; r++) {
      const PetscInt64  g  = (PetscInt64)recv[(size_t)r * W];
      const PetscInt64 *it = std::lower_bound(gid, gid + nl, g);
      if (it == gid + nl || *it != g) bad = r;
      rows[r] = {(PetscInt)(it - gid), (PetscInt64)recv[(size_t)r * W + 1], r};
    }
    PetscCheck(bad < 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Pair store %s: an entry of particle %lld arrived on a rank that does not own it (please report this)", ps.name, (long long)recv[(size_t)bad * W]);
    std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) { return a.i != b.i ? a.i < b.i : a.g < b.g; });
    ps.start.assign((size_t)nl + 1, 0);
    ps.partner.resize(nrow);
    ps.val.resize((size_t)nrow * nv);
    for (PetscInt r = 0; r < nrow; r++) {
      ps.start[rows[r].i + 1]++;
      ps.partner[r] = rows[r].g;
      for (PetscInt c = 0; c < nv; c++) ps.val[(size_t)r * nv + c] = recv[(size_t)rows[r].r * W + 2 + c];
    }
    for (PetscInt i = 0; i < nl; i++) ps.start[i + 1] += ps.start[i];
  }
  PetscFunctionReturn(0);
}

/* ghost rows of the ghosted non-integrated fields from their owners, one message for all of them */
PetscErrorCode RiftGhostsUpdateFields(Rift rift)
{
  const PetscInt nl = rift->nlocal, ng = rift->nghost, W = rift->gfbs;

  PetscFunctionBegin;
  if (!rift->ghostsf || !W) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(RIFT_GhostUpdate, rift, 0, 0, 0));
  std::vector<PetscReal> &bo = rift->st->gfbuf[0], &bg = rift->st->gfbuf[1];
  bo.resize((size_t)nl * W);
  bg.resize((size_t)ng * W);
  PetscInt c0 = 0;
  for (PetscInt f = 0; f < rift->nfield; f++) {
    const RiftField &fd = rift->field[f];
    if ((fd.flags & RIFT_FIELD_INTEGRATED) || !(fd.flags & RIFT_FIELD_GHOSTED)) continue;
    const PetscReal *a = rift->st->field[f].data();
    for (PetscInt i = 0; i < nl; i++)
      for (PetscInt c = 0; c < fd.bs; c++) bo[(size_t)i * W + c0 + c] = a[(size_t)i * fd.bs + c];
    c0 += fd.bs;
  }
  PetscCall(PetscSFBcastBegin(rift->ghostsf, rift->fieldtype, bo.data(), bg.data(), MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(rift->ghostsf, rift->fieldtype, bo.data(), bg.data(), MPI_REPLACE));
  c0 = 0;
  for (PetscInt f = 0; f < rift->nfield; f++) {
    const RiftField &fd = rift->field[f];
    if ((fd.flags & RIFT_FIELD_INTEGRATED) || !(fd.flags & RIFT_FIELD_GHOSTED)) continue;
    PetscReal *a = rift->st->field[f].data() + (size_t)nl * fd.bs;
    for (PetscInt g = 0; g < ng; g++)
      for (PetscInt c = 0; c < fd.bs; c++) a[(size_t)g * fd.bs + c] = bg[(size_t)g * W + c0 + c];
    c0 += fd.bs;
  }
  PetscCall(PetscLogEventEnd(RIFT_GhostUpdate, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/*
  RiftStoreBytes - the memory the particle data take on this rank, in bytes per owned particle, counted from
  the arrays as allocated (capacities): the state and the integrator's copies of it, ghost rows, every field,
  the swarm, the pair entries, the neighbour lists and the pair-loop copy.  *integrated: of that, the bytes of
  one row of the integrated state.
*/
size_t RiftStoreBytes(Rift rift, size_t *integrated)
{
  const RiftStore *st = rift->st;
  const size_t     R = sizeof(PetscReal), I = sizeof(PetscInt), nl = (size_t)PetscMax(rift->nlocal, 1);
  size_t           b = 0;
  PetscBool        kdk = PETSC_FALSE;

  if (rift->ts) (void)PetscObjectTypeCompare((PetscObject)rift->ts, TSRIFTKDK, &kdk);
  b += (size_t)rift->nlocal * rift->bs * R * (kdk ? 4 : 1); /* X, and the KDK's F0, F1, Y */
  b += st->Yall.capacity() * R;
  for (PetscInt f = 0; f < rift->nfield; f++) b += st->field[f].capacity() * R;
  b += (size_t)rift->nlocal * rift->swarmbytes;
  for (PetscInt p = 0; p < rift->npairstore; p++) b += st->pairs[p].start.capacity() * I + st->pairs[p].partner.capacity() * sizeof(PetscInt64) + st->pairs[p].val.capacity() * R;
  b += st->gid.capacity() * sizeof(PetscInt64) + st->phase.capacity() * I + st->mass.capacity() * R;
  b += st->nb.off.capacity() * I + st->nb.nbr.capacity() * I + st->nb.xref.capacity() * R;
  b += st->hot.capacity() * R + (st->perm.capacity() + st->iperm.capacity() + st->hph.capacity()) * I;
  if (integrated) *integrated = (size_t)rift->bs * R;
  return b / nl;
}

/**
 * @brief RiftGetNumFields - the number of per-particle fields of the particle store (docs/particles.md).
 *
 * The scene's modules decide which fields exist: the integrated ones (position, velocity, density, stress, ...) and
 * the others (pressure, damage, body, ...).
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] n    the number of fields, integrated ones included
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetFieldInfo(), RiftGetField(), RiftGetState()
 */
PetscErrorCode RiftGetNumFields(Rift rift, PetscInt *n)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  *n = rift->nfield;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetFieldInfo - what field k of the particle store is.
 *
 * @par Not collective
 *
 * @param[in]  rift  the Rift, after RiftSetUp()
 * @param[in]  k     the field, 0 <= k < RiftGetNumFields()
 * @param[out] name  its name (or NULL)
 * @param[out] bs    values per particle (or NULL)
 * @param[out] flags its RiftFieldFlag bits (or NULL)
 * @param[out] off   for an integrated field its offset in each block of the state (RiftGetState()), else -1 (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetNumFields(), RiftGetField(), RiftFieldFlag
 */
PetscErrorCode RiftGetFieldInfo(Rift rift, PetscInt k, const char **name, PetscInt *bs, PetscInt *flags, PetscInt *off)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(k >= 0 && k < rift->nfield, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Field %" PetscInt_FMT " does not exist: there are %" PetscInt_FMT " (RiftGetNumFields)", k, rift->nfield);
  if (name) *name = rift->field[k].name;
  if (bs) *bs = rift->field[k].bs;
  if (flags) *flags = rift->field[k].flags;
  if (off) *off = rift->field[k].off;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetField - the values of a field that is not integrated: bs per owned particle, in local order (the
 * order of RiftGetGlobalIds()); valid until the next step.
 *
 * Integrated fields are read from RiftGetState() at the offset RiftGetFieldInfo() gives; asking for one here, or for a
 * field the scene's modules do not have, is an error that says so.
 *
 * @par Not collective
 *
 * @param[in]  rift   the Rift, after RiftSetUp()
 * @param[in]  name   the field's name (RiftGetFieldInfo(); e.g. "damage", "body", "pressure")
 * @param[out] bs     values per particle (or NULL)
 * @param[out] values the array, nlocal * bs values (owned by the Rift)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftGetFieldInfo(), RiftGetState()
 */
PetscErrorCode RiftGetField(Rift rift, const char name[], PetscInt *bs, const PetscReal **values)
{
  PetscInt id;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(RiftFieldFind(rift, name, &id));
  PetscCheck(id >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "The particles have no field '%s' (RiftGetFieldInfo lists them; the scene's modules decide which exist)", name);
  PetscCheck(!(rift->field[id].flags & RIFT_FIELD_INTEGRATED), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "Field '%s' is integrated: read it from RiftGetState() at the offset RiftGetFieldInfo() gives", name);
  if (bs) *bs = rift->field[id].bs;
  *values = rift->st->field[id].data();
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetNumPairStores - the number of sparse per-pair stores: history kept on pairs of particles (with
 * contact "contact", the tangential springs; with rock visibility "rock_hidden", the bonds a crack broke).
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] n    the number of pair stores
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see RiftGetPairStore()
 */
PetscErrorCode RiftGetNumPairStores(Rift rift, PetscInt *n)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  *n = rift->npairstore;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPairStore - the entries of pair store k: owned particle i has the entries [start[i], start[i+1]),
 * each with the partner's global id and nv values; valid until the next step.
 *
 * Contact's store "contact" holds the tangential spring F_s and its rate per entry.
 *
 * @par Not collective
 *
 * @param[in]  rift    the Rift, after RiftSetUp()
 * @param[in]  k       the store, 0 <= k < RiftGetNumPairStores()
 * @param[out] name    its name (or NULL)
 * @param[out] nv      values per entry (or NULL)
 * @param[out] start   nlocal + 1 offsets (or NULL)
 * @param[out] partner the partner's global id of each entry (or NULL)
 * @param[out] values  nv values per entry (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see RiftGetNumPairStores(), RiftGetGlobalIds()
 */
PetscErrorCode RiftGetPairStore(Rift rift, PetscInt k, const char **name, PetscInt *nv, const PetscInt **start, const PetscInt64 **partner, const PetscReal **values)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(k >= 0 && k < rift->npairstore, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Pair store %" PetscInt_FMT " does not exist: there are %" PetscInt_FMT, k, rift->npairstore);
  const RiftPairStore &ps = rift->st->pairs[k];
  if (name) *name = ps.name;
  if (nv) *nv = ps.nv;
  if (start) *start = ps.start.data();
  if (partner) *partner = ps.partner.data();
  if (values) *values = ps.val.data();
  PetscFunctionReturn(0);
}

/* RiftPairStoresDrop_Private - the pair entries of the owned particles with gone[i] set, and every entry whose
   partner is in gonegid (sorted), leave the pair stores (particles removed through an open face). */
PetscErrorCode RiftPairStoresDrop_Private(Rift rift, const std::vector<char> &gone, const std::vector<PetscInt64> &gonegid)
{
  const PetscInt nl = rift->nlocal;

  PetscFunctionBegin;
  for (PetscInt p = 0; p < rift->npairstore; p++) {
    RiftPairStore &ps = rift->st->pairs[p];
    const PetscInt nv = ps.nv;
    PetscInt       w  = 0;
    std::vector<PetscInt> start(nl + 1, 0);
    for (PetscInt i = 0; i < nl; i++) {
      for (PetscInt e = ps.start[i]; e < ps.start[i + 1]; e++) {
        if (gone[i] || std::binary_search(gonegid.begin(), gonegid.end(), ps.partner[e])) continue;
        ps.partner[w] = ps.partner[e];
        for (PetscInt c = 0; c < nv; c++) ps.val[(size_t)w * nv + c] = ps.val[(size_t)e * nv + c];
        w++;
      }
      start[i + 1] = w;
    }
    ps.start.swap(start);
    ps.partner.resize(w);
    ps.val.resize((size_t)w * nv);
  }
  PetscFunctionReturn(0);
}
