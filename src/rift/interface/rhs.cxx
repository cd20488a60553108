/* The TS right-hand side: kinematics plus the rates of every active physics module;
   the stable time step (docs/physics.md §6); output. */
#include <riftimpl.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

/*
  RiftRHSFunction - F = dX/dt for the packed state X (positions are read from X, never from the
  swarm, so any TS stage works).  Modules run in their declared order (RiftPhysicsSetRunAfter): prepare (per particle), prepare2
  (needs every prepare: wall pressure), rhs (pair loops).
*/
PetscErrorCode RiftRHSFunction(TS ts, PetscReal t, Vec X, Vec F, void *ctx)
{
  Rift             rift = (Rift)ctx;
  const PetscReal *x;
  PetscReal       *f;
  const PetscInt   bs = rift->bs, dim = rift->dim, nl = rift->nlocal;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(RIFT_RHS, rift, 0, 0, 0));
  if (rift->gfun) PetscCall((*rift->gfun)(t, rift->g, rift->gctx)); /* g(t) for every module of this evaluation */
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(F, &f));
  if (rift->ghostsf) { /* owned rows, then the ghosts' rows from their owners */
    PetscReal *Y = rift->st->Yall.data();
    for (PetscInt k = 0; k < nl * bs; k++) Y[k] = x[k];
    PetscCall(RiftGhostsUpdateState(rift, x, Y + (size_t)nl * bs));
    PetscCall(RiftGhostsUpdateFields(rift));
    rift->Y = Y;
  } else rift->Y = x;
  rift->F         = f;
  rift->tnow      = t;
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) rift->maxsignal[p] = rift->maxvisc[p] = 0;
  for (PetscInt i = 0; i < nl; i++) {
    PetscReal *fi = f + i * bs;
    for (PetscInt c = 0; c < bs; c++) fi[c] = 0;
    if (rift->mobile[rift->st->phase[i]])
      for (PetscInt d = 0; d < dim; d++) fi[rift->xoff + d] = x[i * bs + rift->voff + d];
  }
  { /* refresh the pair-loop copy in cell order */
    const PetscInt   HS = RIFT_HOT(dim), nall = nl + rift->nghost;
    const PetscInt  *perm = rift->st->perm.data();
    const PetscReal *Y = rift->Y, *m = rift->st->mass.data();
    PetscReal       *hot = rift->st->hot.data();
    const PetscInt   ro  = rift->rhooff;
    for (PetscInt k = 0; k < nall; k++) {
      const PetscInt   i  = perm[k];
      const PetscReal *yi = Y + i * bs;
      PetscReal       *hk = hot + k * HS;
      for (PetscInt d = 0; d < dim; d++) hk[d] = yi[rift->xoff + d], hk[dim + d] = yi[rift->voff + d];
      hk[RIFT_HOT_RHO(dim)] = ro >= 0 ? yi[ro] : 0.0;
      hk[RIFT_HOT_P(dim)]   = 0.0;
      hk[RIFT_HOT_VOL(dim)] = ro >= 0 ? m[i] / yi[ro] : 0.0;
      hk[RIFT_HOT_M(dim)]   = m[i];
    }
  }
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->prepare) {
      PetscCall(PetscLogEventBegin(rift->phys[k]->event, rift, 0, 0, 0));
      PetscCall((*rift->phys[k]->ops->prepare)(rift->phys[k]));
      PetscCall(PetscLogEventEnd(rift->phys[k]->event, rift, 0, 0, 0));
    }
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->prepare2) {
      PetscCall(PetscLogEventBegin(rift->phys[k]->event, rift, 0, 0, 0));
      PetscCall((*rift->phys[k]->ops->prepare2)(rift->phys[k]));
      PetscCall(PetscLogEventEnd(rift->phys[k]->event, rift, 0, 0, 0));
    }
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->rhs) {
      PetscCall(PetscLogEventBegin(rift->phys[k]->event, rift, 0, 0, 0));
      PetscCall((*rift->phys[k]->ops->rhs)(rift->phys[k]));
      PetscCall(PetscLogEventEnd(rift->phys[k]->event, rift, 0, 0, 0));
    }
  { /* particles not integrated, whatever a module added: sleeping rock, and the water of the "held" pre-stage (docs/starts.md) */
    const PetscReal *sl   = rift->fid_asleep >= 0 ? RiftFieldArray(rift, rift->fid_asleep) : NULL;
    const PetscBool  held = (PetscBool)(rift->relax.on && rift->relax.hold_water);
    if (sl || held)
      for (PetscInt i = 0; i < nl; i++)
        if ((sl && sl[i] != 0) || (held && rift->st->phase[i] == RIFT_PHASE_WATER))
          for (PetscInt c = 0; c < bs; c++) f[(size_t)i * bs + c] = 0;
  }
  {
    PetscReal amax = 0;
    for (PetscInt i = 0; i < nl; i++) {
      const PetscReal *a  = f + i * bs + rift->voff;
      PetscReal        a2 = 0;
      for (PetscInt d = 0; d < dim; d++) a2 += a[d] * a[d];
      amax = PetscMax(amax, a2);
    }
    rift->maxacc = std::sqrt(amax);
  }
  rift->Y = NULL;
  rift->F = NULL;
  PetscCall(VecRestoreArray(F, &f));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(PetscLogEventEnd(RIFT_RHS, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftComputeStableTimeStep - the largest stable time step of the current state (docs/physics.md §6).
 *
 * The minimum over the phases of the CFL limit cfl h_p / max(c + |v|) (the rock with its own CFL number,
 * RiftSetRockCFL()) and of the viscous limit cvisc h_p^2 / nu, of the force limit cforce sqrt(h / max|a|) with the
 * smaller h of water and rock, and of each module's own limit (contact: cdt sqrt(m / (k_n A))), from the rates of the
 * last right-hand side.  TSADAPTRIFT takes it as the next step; with another TSAdapt a larger step is clipped to it
 * (with a warning), and with -ts_adapt_type none a fixed -ts_dt above it is an error.
 *
 * @par Collective
 * on the Rift's communicator: a reduction.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] dt   the stable step (s)
 *
 * @par Options Database Keys
 * - `-rift_cfl <0.25>` - CFL number of the water and the walls
 * - `-rift_cfl_rock <0.35>` - CFL number of the rock
 * - `-rift_cforce <0.25>` - force number
 * - `-rift_cvisc <0.125>` - viscous number
 * - `-rift_contact_cdt <0.2>` - contact number (RIFTPHYSICSCONTACT)
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRockCFL(), RiftSetFromOptions(), TSADAPTRIFT
 */
PetscErrorCode RiftComputeStableTimeStep(Rift rift, PetscReal *dt)
{
  PetscReal l = PETSC_MAX_REAL, g;

  PetscFunctionBegin;
  const PetscReal h = PetscMin(rift->hph[RIFT_PHASE_WATER], rift->hph[RIFT_PHASE_ROCK]); /* the smaller h of the phases binds */
  for (PetscInt p = 0; p < RIFT_NUM_PHASES; p++) { /* each phase at its own h, signal speed and CFL number */
    const PetscReal cfl = p == RIFT_PHASE_ROCK && rift->cfl_rock > 0 ? rift->cfl_rock : rift->cfl, hp = rift->hph[p];
    if (rift->maxsignal[p] > 0) l = PetscMin(l, cfl * hp / rift->maxsignal[p]);
    if (rift->maxvisc[p] > 0) l = PetscMin(l, rift->cvisc * hp * hp / rift->maxvisc[p]);
  }
  if (rift->maxacc > 0) l = PetscMin(l, rift->cforce * std::sqrt(h / rift->maxacc));
  for (PetscInt k = 0; k < rift->nphys; k++)
    if (rift->phys[k]->ops->stabledt) {
      PetscReal m = PETSC_MAX_REAL;
      PetscCall((*rift->phys[k]->ops->stabledt)(rift->phys[k], &m));
      l = PetscMin(l, m);
    }
  PetscCallMPI(MPI_Allreduce(&l, &g, 1, MPIU_REAL, MPI_MIN, PetscObjectComm((PetscObject)rift)));
  PetscCheck(g < PETSC_MAX_REAL, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "No physics module limits the time step (no mobile particles?): give -ts_dt with -ts_adapt_type none");
  *dt = g;
  PetscFunctionReturn(0);
}

/* ---- output */
PetscErrorCode RiftOutputSetUp(Rift rift)
{
  PetscFunctionBegin;
  rift->output = (PetscBool)(rift->outdir[0] != 0);
  if (!rift->output) PetscFunctionReturn(0);
  PetscCall(RiftIOSeriesCreate(PetscObjectComm((PetscObject)rift), rift->outdir, rift->scenetype, &rift->series));
  if (rift->restarted && !rift->relax.loaded) PetscCall(RiftIOSeriesSetIndex(rift->series, rift->restart_oidx)); /* nextout came with the checkpoint */
  else rift->nextout = 0;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftWriteOutput - writes the owned particles of every rank to the next HDF5 file of the series and updates
 * the XDMF index (for ParaView).
 *
 * The file holds the coordinates, the global id, the phase and every field flagged RIFT_FIELD_WRITTEN (the state
 * components and the modules' output fields, RiftGetFieldInfo()), and the time and step; it is written to a temporary name and renamed when complete, and a
 * non-finite value is refused with an error naming the field and the particle.  RiftSolve() calls it at the output
 * times of -rift_output_interval; call it from a monitor for more.  An error without -rift_output_dir.
 *
 * @par Collective
 * on the Rift's communicator: a parallel HDF5 write.
 *
 * @param[in] rift the Rift, after RiftSetUp() with -rift_output_dir
 *
 * @par Options Database Keys
 * - `-rift_output_dir <dir>` - the folder of the series (default none: no output); files `<dir>/<scene>_NNNNN.h5` and
 *   `<dir>/<scene>.xmf`
 * - `-rift_output_interval <0>` - physical time between outputs (0: the initial and the final state only)
 *
 * @par Level
 * intermediate
 *
 * @see RiftCheckpointWrite(), RiftMonitorSet(), RiftGetFieldInfo()
 */
PetscErrorCode RiftWriteOutput(Rift rift)
{
  const PetscReal       *x;
  std::vector<PetscReal> coords((size_t)rift->nlocal * rift->dim);
  std::vector<std::vector<PetscReal>> comp(rift->nfield);
  RiftIOField            fields[64];
  PetscInt               nf = 0, step;
  PetscReal              t;

  PetscFunctionBegin;
  PetscCheck(rift->series, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "No output folder: give -rift_output_dir");
  PetscCall(PetscLogEventBegin(RIFT_Output, rift, 0, 0, 0));
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++)
    for (PetscInt d = 0; d < rift->dim; d++) coords[i * rift->dim + d] = x[i * rift->bs + rift->xoff + d];
  fields[nf++] = {"gid", 1, RIFT_IO_INT64, rift->st->gid.data()};
  fields[nf++] = {"phase", 1, RIFT_IO_INT, rift->st->phase.data()};
  for (PetscInt c = 0; c < rift->nfield; c++) { /* the written fields (positions are the coordinates) */
    const RiftField *fd = &rift->field[c];
    if (fd->off == rift->xoff || !(fd->flags & RIFT_FIELD_WRITTEN)) continue;
    if (fd->flags & RIFT_FIELD_INTEGRATED) {
      comp[c].resize((size_t)rift->nlocal * fd->bs);
      for (PetscInt i = 0; i < rift->nlocal; i++)
        for (PetscInt k = 0; k < fd->bs; k++) comp[c][i * fd->bs + k] = x[i * rift->bs + fd->off + k];
      fields[nf++] = {fd->name, fd->bs, RIFT_IO_REAL, comp[c].data()};
    } else fields[nf++] = {fd->name, fd->bs, RIFT_IO_REAL, RiftFieldArray(rift, c)};
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &step));
  PetscCall(RiftIOSeriesWrite(rift->series, t, step, rift->dim, rift->nlocal, coords.data(), nf, fields));
  PetscCall(PetscLogEventEnd(RIFT_Output, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftCSVOpen - opens a CSV file for a monitor on rank 0 of comm and writes its header line.
 *
 * The other ranks get NULL, so a monitor writes `if (fp) fprintf(fp, ...)`; flush after every line (the built-in
 * monitors do) and a crash leaves every completed line on disk.  Close the file with fclose() on rank 0, e.g. in the
 * monitor's destroy function.  A file that cannot be opened is an error on rank 0.
 *
 * @par Not collective
 * every rank of comm may call it; only rank 0 opens the file.
 *
 * @param[in]  comm   the communicator whose rank 0 writes
 * @param[in]  file   the file name (its folder must exist)
 * @param[in]  header the header line, without the newline
 * @param[out] fp     the file on rank 0, NULL on the other ranks
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftMonitorSet()
 */
PetscErrorCode RiftCSVOpen(MPI_Comm comm, const char file[], const char header[], FILE **fp)
{
  PetscMPIInt rank;

  PetscFunctionBegin;
  *fp = NULL;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    *fp = fopen(file, "w");
    PetscCheck(*fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open CSV file %s for writing: check that its folder exists and is writable", file);
    fprintf(*fp, "%s\n", header);
    fflush(*fp);
  }
  PetscFunctionReturn(0);
}

/* A restarted run continues its CSV files: the lines up to the restart time (column tcol) are kept, later ones
   (written by the interrupted run after its checkpoint) dropped.  *append: the file was trimmed and is to be
   appended to; otherwise it is to be written afresh (with its header).  Collective. */
PetscErrorCode RiftCSVTrimForRestart(Rift rift, const char file[], PetscInt tcol, PetscBool *append)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt rank, exists = 0;

  PetscFunctionBegin;
  *append = PETSC_FALSE;
  if (!rift->restarted || rift->relax.loaded) PetscFunctionReturn(0); /* a run from a relaxed state starts its event afresh */
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) exists = access(file, R_OK) == 0;
  PetscCallMPI(MPI_Bcast(&exists, 1, MPI_INT, 0, comm));
  if (!exists) PetscFunctionReturn(0); /* nothing to continue */
  char msg[PETSC_MAX_PATH_LEN + 256] = "";
  if (rank == 0) { /* problems are agreed on below, so no rank runs on alone */
    FILE *in = fopen(file, "r");
    if (!in) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot read the CSV file %s to continue it after the restart", file));
    else {
      std::string tmp = std::string(file) + ".tmp";
      FILE       *out = fopen(tmp.c_str(), "w");
      if (!out) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot write %s to continue the CSV file %s after the restart", tmp.c_str(), file));
      else {
        char line[8192];
        bool first = true;
        while (fgets(line, sizeof(line), in)) {
          if (first) { /* the header */
            fputs(line, out);
            first = false;
            continue;
          }
          const char *c = line;
          for (PetscInt k = 0; k < tcol && c; k++) {
            c = strchr(c, ',');
            if (c) c++;
          }
          if (!c) continue;
          if (atof(c) <= rift->restart_t * (1 + 1e-12) + 1e-300) fputs(line, out);
        }
        fclose(out);
        if (rename(tmp.c_str(), file)) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot rename %s to %s", tmp.c_str(), file));
      }
      fclose(in);
    }
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], comm, PETSC_ERR_FILE_OPEN, "%s", msg);
  *append = PETSC_TRUE;
  PetscFunctionReturn(0);
}
