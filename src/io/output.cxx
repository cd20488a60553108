/* HDF5 + XDMF output of the written fields (RiftWriteOutput). */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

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
  for (PetscInt k = 0; k < rift->nphys; k++) /* the modules' derived fields (the rock's failure index) */
    if (rift->phys[k]->ops->output) PetscCall((*rift->phys[k]->ops->output)(rift->phys[k]));
  std::vector<PetscReal> speed(rift->nlocal); /* |v|: what ParaView would otherwise compute from velocity_x, _y */
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    PetscReal v2 = 0;
    for (PetscInt d = 0; d < rift->dim; d++) v2 += x[i * rift->bs + rift->voff + d] * x[i * rift->bs + rift->voff + d];
    speed[i] = std::sqrt(v2);
  }
  fields[nf++] = {"gid", 1, RIFT_IO_INT64, rift->st->gid.data(), NULL};
  fields[nf++] = {"phase", 1, RIFT_IO_INT, rift->st->phase.data(), NULL};
  fields[nf++] = {"speed", 1, RIFT_IO_REAL, speed.data(), NULL};
  for (PetscInt c = 0; c < rift->nfield; c++) { /* the written fields (positions are the coordinates) */
    const RiftField *fd = &rift->field[c];
    if (fd->off == rift->xoff || !(fd->flags & RIFT_FIELD_WRITTEN)) continue;
    if (fd->flags & RIFT_FIELD_INTEGRATED) {
      comp[c].resize((size_t)rift->nlocal * fd->bs);
      for (PetscInt i = 0; i < rift->nlocal; i++)
        for (PetscInt k = 0; k < fd->bs; k++) comp[c][i * fd->bs + k] = x[i * rift->bs + fd->off + k];
      fields[nf++] = {fd->name, fd->bs, RIFT_IO_REAL, comp[c].data(), fd->comps[0] ? fd->comps : NULL};
    } else fields[nf++] = {fd->name, fd->bs, RIFT_IO_REAL, RiftFieldArray(rift, c), fd->comps[0] ? fd->comps : NULL};
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &step));
  PetscCall(RiftIOSeriesWrite(rift->series, t, step, rift->dim, rift->nlocal, coords.data(), nf, fields));
  PetscCall(PetscLogEventEnd(RIFT_Output, rift, 0, 0, 0));
  PetscFunctionReturn(0);
}
