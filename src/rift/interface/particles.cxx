/* The particles: the swarm and the state vector made from the staged list (RiftParticlesSetUp), the copy to the swarm, and the fused end-of-step pass with its checks. */
#include <rift/private/riftimpl.h>
#include <petsc/private/dmswarmimpl.h>
#include <cmath>
#include <algorithm>

/* The first (lowest gid) offending particle of all ranks: its gid (INT64_MAX: none) and pos[0..2] = its position,
   pos[3] = its phase, on every rank.  bad: this rank's offending local index or -1; x: its position. */
PetscErrorCode RiftParticleLocate_Private(Rift rift, PetscInt bad, const PetscReal *x, PetscInt64 *gid, PetscReal pos[4])
{
  MPI_Comm   comm = PetscObjectComm((PetscObject)rift);
  PetscInt64 g    = bad >= 0 ? rift->st->gid[bad] : INT64_MAX;
  PetscReal  mine[4] = {-PETSC_MAX_REAL, -PETSC_MAX_REAL, -PETSC_MAX_REAL, -PETSC_MAX_REAL};

  PetscFunctionBegin;
  PetscCallMPI(MPI_Allreduce(&g, gid, 1, MPIU_INT64, MPI_MIN, comm));
  if (*gid == INT64_MAX) PetscFunctionReturn(0);
  if (bad >= 0 && g == *gid) {
    for (PetscInt d = 0; d < rift->dim; d++) mine[d] = x[d];
    mine[3] = rift->st->phase[bad];
  }
  PetscCallMPI(MPI_Allreduce(mine, pos, 4, MPIU_REAL, MPI_MAX, comm));
  PetscFunctionReturn(0);
}

/* Stops every rank with the same message about the first (lowest gid) offending particle.
   bad: this rank's offending local index or -1. */
PetscErrorCode RiftParticleError(Rift rift, PetscInt bad, const PetscReal *x, PetscErrorCode code, const char what[], PetscInt step)
{
  MPI_Comm   comm = PetscObjectComm((PetscObject)rift);
  PetscInt64 gmin;
  PetscReal  gpos[4];

  PetscFunctionBegin;
  PetscCall(RiftParticleLocate_Private(rift, bad, x, &gmin, gpos));
  if (gmin == INT64_MAX) PetscFunctionReturn(0);
  if (rift->dim == 3) SETERRQ(comm, code, "Particle %" PetscInt64_FMT " (%s) at (%g, %g, %g) %s at step %" PetscInt_FMT, gmin, RiftPhases[(int)gpos[3]], (double)gpos[0], (double)gpos[1], (double)gpos[2], what, step);
  SETERRQ(comm, code, "Particle %" PetscInt64_FMT " (%s) at (%g, %g) %s at step %" PetscInt_FMT, gmin, RiftPhases[(int)gpos[3]], (double)gpos[0], (double)gpos[1], what, step);
}

PetscErrorCode RiftParticlesSetUp(Rift rift)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)rift);
  const PetscInt dim  = rift->dim;
  RiftStore     *st   = rift->st;
  PetscInt       nl   = (PetscInt)st->staged.size();
  PetscInt       ncell[3] = {1, 1, 1};

  PetscFunctionBegin;
  /* geometry must lie inside the domain */
  {
    PetscInt bad = -1;
    for (PetscInt i = 0; i < nl && bad < 0; i++)
      for (PetscInt d = 0; d < dim; d++)
        if (!(st->staged[i].x[d] >= rift->lo[d] && st->staged[i].x[d] <= rift->hi[d])) bad = i;
    st->gid.resize(nl);
    st->phase.resize(nl);
    for (PetscInt i = 0; i < nl; i++) {
      st->gid[i]   = st->staged[i].gid;
      st->phase[i] = st->staged[i].phase;
    }
    char msg[512];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "lies outside the domain [%g, %g] x [%g, %g]%s: the scene's geometry does not fit; enlarge the domain or shrink the geometry", (double)rift->lo[0], (double)rift->hi[0], (double)rift->lo[1], (double)rift->hi[1], dim == 3 ? " x [...]" : ""));
    PetscCall(RiftParticleError(rift, bad, bad >= 0 ? st->staged[bad].x : NULL, PETSC_ERR_ARG_OUTOFRANGE, msg, 0));
  }

  /* cell DM: a uniform vertex DMDA with cells of one support radius */
  for (PetscInt d = 0; d < dim; d++) ncell[d] = PetscMax(1, (PetscInt)std::ceil((rift->hi[d] - rift->lo[d]) / rift->rc));
  if (dim == 2) {
    PetscCall(DMDACreate2d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, ncell[0] + 1, ncell[1] + 1, PETSC_DECIDE, PETSC_DECIDE, 1, 1, NULL, NULL, &rift->celldm));
  } else {
    PetscCall(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, ncell[0] + 1, ncell[1] + 1, ncell[2] + 1, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, 1, 1, NULL, NULL, NULL, &rift->celldm));
  }
  PetscCall(DMSetUp(rift->celldm));
  PetscCall(DMDASetUniformCoordinates(rift->celldm, rift->lo[0], rift->hi[0], rift->lo[1], rift->hi[1], dim == 3 ? rift->lo[2] : 0, dim == 3 ? rift->hi[2] : 0));

  /* the swarm: only the fields of the active modules (state components other than position) */
  PetscCall(DMCreate(comm, &rift->swarm));
  PetscCall(PetscObjectSetName((PetscObject)rift->swarm, "rift_particles"));
  PetscCall(DMSetType(rift->swarm, DMSWARM));
  PetscCall(DMSetDimension(rift->swarm, dim));
  PetscCall(DMSwarmSetType(rift->swarm, DMSWARM_PIC));
  PetscCall(DMSwarmSetCellDM(rift->swarm, rift->celldm));
  PetscCall(DMSwarmInitializeFieldRegister(rift->swarm));
  PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "phase", 1, PETSC_INT));
  PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "mass", 1, PETSC_REAL));
  for (PetscInt f = 0; f < rift->nfield; f++) { /* what a migration carries: the integrated and the migrated fields */
    const RiftField *fd = &rift->field[f];
    if (fd->off == rift->xoff || !(fd->flags & RIFT_FIELD_MIGRATED)) continue; /* positions live in DMSwarmPIC_coor */
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, fd->name, fd->bs, PETSC_REAL));
  }
  {
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(comm, &size));
    rift->migrate_fields = (PetscBool)(size > 1); /* one rank: a removal through an open face carries them beside (RiftMigrate) */
  }
  if (rift->migrate_fields) { /* what a migration carries besides: positions at build, integrator rates */
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "rift_xref", dim, PETSC_REAL));
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "rift_rates", rift->bs, PETSC_REAL));
    PetscCall(DMSwarmRegisterPetscDatatypeField(rift->swarm, "rift_ratept", rift->bs, PETSC_REAL));
  }
  PetscCall(DMSwarmFinalizeFieldRegister(rift->swarm));
  PetscCall(DMSwarmSetLocalSizes(rift->swarm, nl, 4));
  /* basic migration: we write each particle's destination into DMSwarm_rank (no setter in 3.18;
     DMSetUp would reset it for a PIC swarm, so set up first) */
  PetscCall(DMSetUp(rift->swarm));
  ((DM_Swarm *)rift->swarm->data)->migrate_type = DMSWARM_MIGRATE_BASIC;
  {
    /* what the swarm holds: DMSwarm's own fields plus ours (sizes queried from the swarm) */
    const char *names[RIFT_MAX_FIELDS + 12] = {DMSwarmField_pid, DMSwarmField_rank, DMSwarmPICField_coor, DMSwarmPICField_cellid, "phase", "mass"};
    PetscInt    nf                         = 6;
    for (PetscInt f = 0; f < rift->nfield; f++)
      if (rift->field[f].off != rift->xoff && (rift->field[f].flags & RIFT_FIELD_MIGRATED)) names[nf++] = rift->field[f].name;
    if (rift->migrate_fields) names[nf++] = "rift_xref", names[nf++] = "rift_rates", names[nf++] = "rift_ratept";
    rift->nswarmfields       = nf;
    rift->swarmbytes         = 0;
    rift->swarmfieldnames[0] = 0;
    for (PetscInt f = 0; f < nf; f++) {
      PetscInt     fbs;
      PetscDataType type;
      size_t       sz;
      void        *ptr;
      PetscCall(DMSwarmGetField(rift->swarm, names[f], &fbs, &type, &ptr));
      PetscCall(DMSwarmRestoreField(rift->swarm, names[f], &fbs, &type, &ptr));
      PetscCall(PetscDataTypeGetSize(type, &sz));
      rift->swarmbytes += fbs * sz;
      if (f) PetscCall(PetscStrlcat(rift->swarmfieldnames, " ", sizeof(rift->swarmfieldnames)));
      PetscCall(PetscStrlcat(rift->swarmfieldnames, names[f], sizeof(rift->swarmfieldnames)));
    }
  }

  /* masses: reference density of the phase times dp^dim (per unit thickness in 2D) */
  st->mass.resize(nl);
  for (PetscInt i = 0; i < nl; i++) st->mass[i] = rift->phase_rho0[st->phase[i]] * std::pow(rift->dp, (PetscReal)dim);
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) {
    PetscInt64 c = 0;
    for (PetscInt i = 0; i < nl; i++) c += st->phase[i] == p;
    PetscCallMPI(MPI_Allreduce(&c, &rift->nphase[p], 1, MPIU_INT64, MPI_SUM, comm));
  }
  rift->nlocal  = nl;
  rift->nghost  = 0;
  rift->nglobal = rift->nstaged_global;
  rift->nids    = rift->nglobal;

  /* packed state vector */
  PetscCall(RiftStateCreate(rift, nl, &rift->X));
  {
    PetscReal *x;
    PetscCall(VecGetArray(rift->X, &x));
    for (PetscInt i = 0; i < nl; i++) {
      PetscReal *xi = x + i * rift->bs;
      for (PetscInt c = 0; c < rift->bs; c++) xi[c] = 0;
      for (PetscInt d = 0; d < dim; d++) {
        xi[rift->xoff + d] = st->staged[i].x[d];
        xi[rift->voff + d] = rift->mobile[st->phase[i]] ? st->staged[i].v[d] : 0.0;
      }
    }
    PetscCall(VecRestoreArray(rift->X, &x));
  }
  PetscCall(RiftStoreResize(rift, nl, nl));
  rift->gfbs = 0;
  for (PetscInt f = 0; f < rift->nfield; f++)
    if (!(rift->field[f].flags & RIFT_FIELD_INTEGRATED) && (rift->field[f].flags & RIFT_FIELD_GHOSTED)) rift->gfbs += rift->field[f].bs;
  for (PetscInt p = 0; p < rift->npairstore; p++) st->pairs[p].start.assign((size_t)nl + 1, 0);
  PetscFunctionReturn(0);
}

/* The packed state of n local particles: one block of bs values per particle. */
PetscErrorCode RiftStateCreate(Rift rift, PetscInt n, Vec *X)
{
  PetscFunctionBegin;
  PetscCall(VecCreate(PetscObjectComm((PetscObject)rift), X));
  PetscCall(VecSetSizes(*X, n * rift->bs, PETSC_DETERMINE));
  PetscCall(VecSetBlockSize(*X, rift->bs));
  PetscCall(VecSetType(*X, VECSTANDARD));
  PetscCall(PetscObjectSetName((PetscObject)*X, "rift_state"));
  PetscFunctionReturn(0);
}

/* Copies the integrated and the migrated fields into the swarm (for a migration and RiftGetSwarm). */
PetscErrorCode RiftSyncStateToSwarm(Rift rift)
{
  const PetscReal *x;
  PetscReal       *f;
  PetscInt64      *pid;
  PetscInt        *ph;
  PetscReal       *m;
  const PetscInt   bs = rift->bs, n = rift->nlocal;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt c = 0; c < rift->nfield; c++) {
    const RiftField *fd = &rift->field[c];
    if (!(fd->flags & RIFT_FIELD_MIGRATED)) continue;
    const char *name = fd->off == rift->xoff ? DMSwarmPICField_coor : fd->name;
    PetscCall(DMSwarmGetField(rift->swarm, name, NULL, NULL, (void **)&f));
    if (fd->flags & RIFT_FIELD_INTEGRATED)
      for (PetscInt i = 0; i < n; i++)
        for (PetscInt k = 0; k < fd->bs; k++) f[i * fd->bs + k] = x[i * bs + fd->off + k];
    else
      for (PetscInt i = 0; i < n * fd->bs; i++) f[i] = rift->st->field[c][i];
    PetscCall(DMSwarmRestoreField(rift->swarm, name, NULL, NULL, (void **)&f));
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCall(DMSwarmGetField(rift->swarm, DMSwarmField_pid, NULL, NULL, (void **)&pid));
  PetscCall(DMSwarmGetField(rift->swarm, "phase", NULL, NULL, (void **)&ph));
  PetscCall(DMSwarmGetField(rift->swarm, "mass", NULL, NULL, (void **)&m));
  for (PetscInt i = 0; i < n; i++) {
    pid[i] = rift->st->gid[i];
    ph[i]  = rift->st->phase[i];
    m[i]   = rift->st->mass[i];
  }
  PetscCall(DMSwarmRestoreField(rift->swarm, "mass", NULL, NULL, (void **)&m));
  PetscCall(DMSwarmRestoreField(rift->swarm, "phase", NULL, NULL, (void **)&ph));
  PetscCall(DMSwarmRestoreField(rift->swarm, DMSwarmField_pid, NULL, NULL, (void **)&pid));
  PetscFunctionReturn(0);
}

/*
  RiftKDKFinalKick_Private - the kick that ends a kick-drift-kick step (every integrated entry but the positions:
  x += dt/2 f), fused with the checks of the new state that RiftCheckState() reports and with the measure of the
  Verlet test (RiftNeighborsCheck), so the step streams the state once instead of three times.
*/
PetscErrorCode RiftKDKFinalKick_Private(Rift rift, PetscReal *x, const PetscReal *f, PetscReal hdt, PetscReal dt, PetscInt np)
{
  const PetscInt   bs = rift->bs, D = rift->dim, xo = rift->xoff, vo = rift->voff;
  const PetscReal *xref = rift->st->nb.xref.data();
  PetscInt         badf = -1, badd = -1;
  const PetscInt  *phase = rift->st->phase.data();
  PetscReal        dmax[RIFT_NUM_PHASES] = {0}, vmax[RIFT_NUM_PHASES] = {0}, dvmax[RIFT_NUM_PHASES] = {0}, lo[3], hi[3], olo[3], ohi[3];
  PetscInt         nout = 0;

  PetscFunctionBegin;
  PetscCheck(np == rift->nlocal, PETSC_COMM_SELF, PETSC_ERR_PLIB, "KDK step over %" PetscInt_FMT " particles, Rift has %" PetscInt_FMT, np, rift->nlocal);
  for (PetscInt d = 0; d < D; d++) { /* periodic positions are wrapped at the next list rebuild; beyond a closed face
                                        is an error (lo, hi), beyond an open one a removal at the next rebuild (olo, ohi) */
    lo[d]  = rift->periodic[d] || rift->open[2 * d] ? -PETSC_MAX_REAL : rift->lo[d];
    hi[d]  = rift->periodic[d] || rift->open[2 * d + 1] ? PETSC_MAX_REAL : rift->hi[d];
    olo[d] = rift->open[2 * d] ? rift->lo[d] : -PETSC_MAX_REAL;
    ohi[d] = rift->open[2 * d + 1] ? rift->hi[d] : PETSC_MAX_REAL;
  }
  for (PetscInt i = 0; i < np; i++) {
    PetscReal       *xi = x + (size_t)i * bs;
    const PetscReal *fi = f + (size_t)i * bs;
    bool             fin = true, in = true, out = false;
    if (xo == 0) /* positions first (Rift's layout) */
      for (PetscInt c = D; c < bs; c++) xi[c] += hdt * fi[c];
    else
      for (PetscInt c = 0; c < bs; c++)
        if (c < xo || c >= xo + D) xi[c] += hdt * fi[c];
    for (PetscInt c = 0; c < bs; c++) fin = fin && std::isfinite(xi[c]);
    PetscReal r2 = 0, v2 = 0;
    for (PetscInt d = 0; d < D; d++) {
      const PetscReal dd = xi[xo + d] - xref[(size_t)i * D + d], v = xi[vo + d];
      r2 += dd * dd;
      v2 += v * v;
      in  = in && xi[xo + d] >= lo[d] && xi[xo + d] <= hi[d];
      out = out || xi[xo + d] < olo[d] || xi[xo + d] > ohi[d];
    }
    nout += out;
    if (!fin && badf < 0) badf = i;
    if (!in && badd < 0) badd = i;
    const PetscReal r = std::sqrt(r2), v = std::sqrt(v2);
    const PetscInt  p = phase[i]; /* each phase has its skin (RiftNeighborsCheck) */
    dmax[p]  = PetscMax(dmax[p], r);
    vmax[p]  = PetscMax(vmax[p], v);
    dvmax[p] = PetscMax(dvmax[p], r + 2.0 * dt * v);
  }
  rift->chk.valid     = PETSC_TRUE;
  rift->chk.badfinite = badf;
  rift->chk.baddomain = badd;
  rift->chk.nout      = nout;
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) rift->chk.dmax[p] = dmax[p], rift->chk.vmax[p] = vmax[p], rift->chk.dvmax[p] = dvmax[p];
  rift->chk.dt        = dt;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftCheckState(Rift rift, PetscInt step)
{
  const PetscReal *x;
  PetscInt         bad = -1, badfinite = -1;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(RIFT_Checks, rift, 0, 0, 0));
  PetscCall(VecGetArrayRead(rift->X, &x));
  if (rift->chk.valid) badfinite = rift->chk.badfinite, bad = rift->chk.baddomain; /* found by the end-of-step pass */
  else
    for (PetscInt i = 0; i < rift->nlocal && bad < 0 && badfinite < 0; i++) {
      const PetscReal *xi = x + i * rift->bs;
      for (PetscInt c = 0; c < rift->bs; c++)
        if (!std::isfinite(xi[c])) badfinite = i;
      PetscInt f; /* periodic positions are wrapped at the next list rebuild; an open face removes at the next */
      PetscCall(RiftFaceOf_Private(rift, xi + rift->xoff, &f));
      if (f >= 0 && !rift->open[f]) bad = i;
    }
  if (badfinite >= 0) bad = -1; /* one message: the non-finite value first */
  PetscCall(RiftParticleError(rift, badfinite, badfinite >= 0 ? x + badfinite * rift->bs + rift->xoff : NULL, PETSC_ERR_FP, "has a non-finite state value (the run became unstable: lower -rift_cfl or check the material parameters)", step));
  PetscCall(RiftDomainError_Private(rift, bad, bad >= 0 ? x + bad * rift->bs + rift->xoff : NULL, step)); /* which face, and why */
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCall(PetscLogEventEnd(RIFT_Checks, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}
