/* Built-in CSV monitors, switched on by options:
     -rift_monitor_energy FILE   step, t, dt, kinetic, potential, total energy
     -rift_monitor_front FILE    t, largest x and largest y of any water particle
     -rift_monitor_probe FILE with -rift_monitor_probe_points x0,y0[,x1,y1...]   t, pressure at each point
     -rift_monitor_cracks FILE   t, cumulative tensile and shear failures (rock)
     -rift_monitor_reaction FILE t, force on each motion group g > 0 (rock; platens)
   With rock, the energy monitor adds the elastic and contact energies to the total.
   -rift_monitor_every N writes every N-th step (default 1). */
#include <riftimpl.h>
#include <cstdio>

typedef struct {
  FILE     *fp;
  PetscInt  kind, every, npts;
  PetscReal pts[3 * 16];
} RiftCSVMonitor;

static PetscErrorCode RiftCSVMonitorDestroy(void **ctx)
{
  RiftCSVMonitor *m = (RiftCSVMonitor *)*ctx;

  PetscFunctionBegin;
  if (m->fp) fclose(m->fp);
  PetscCall(PetscFree(m));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftComputeWaterExtent - the largest coordinate of any water particle in each direction (m): the water
 * front; -PETSC_MAX_REAL without water.
 *
 * @par Collective
 * on the Rift's communicator: a reduction.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] xmax dim entries
 *
 * @par Options Database Keys
 * - `-rift_monitor_front <file>` - a CSV of t, xmax, ymax at every step
 *
 * @par Level
 * intermediate
 *
 * @see RiftProbePressure(), RiftMonitorSet()
 */
PetscErrorCode RiftComputeWaterExtent(Rift rift, PetscReal xmax[])
{
  const PetscReal *x;
  PetscReal        l[RIFT_MAX_DIM];

  PetscFunctionBegin;
  for (PetscInt d = 0; d < rift->dim; d++) l[d] = -PETSC_MAX_REAL;
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++)
    if (rift->st->phase[i] == RIFT_PHASE_WATER)
      for (PetscInt d = 0; d < rift->dim; d++) l[d] = PetscMax(l[d], x[i * rift->bs + rift->xoff + d]);
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCallMPI(MPI_Allreduce(l, xmax, (PetscMPIInt)rift->dim, MPIU_REAL, MPI_MAX, PetscObjectComm((PetscObject)rift)));
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftCSVMonitorRun(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  RiftCSVMonitor *m = (RiftCSVMonitor *)ctx;

  PetscFunctionBegin;
  if (step % m->every) PetscFunctionReturn(0);
  if (m->kind == 0) {
    PetscReal ek, ep, dt = 0, ee = 0, ec = 0;
    PetscBool rock;
    PetscCall(RiftComputeEnergy(rift, &ek, &ep));
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSROCK, &rock));
    if (rift->ts) PetscCall(TSGetTimeStep(rift->ts, &dt));
    if (rock) {
      PetscCall(RiftRockComputeEnergy(rift, &ee, &ec));
      if (m->fp) fprintf(m->fp, "%" PetscInt_FMT ",%.10e,%.6e,%.10e,%.10e,%.10e,%.10e,%.10e\n", step, (double)t, (double)dt, (double)ek, (double)ep, (double)ee, (double)ec, (double)(ek + ep + ee + ec));
    } else if (m->fp) fprintf(m->fp, "%" PetscInt_FMT ",%.10e,%.6e,%.10e,%.10e,%.10e\n", step, (double)t, (double)dt, (double)ek, (double)ep, (double)(ek + ep));
  } else if (m->kind == 3) {
    PetscInt64 nt, ns;
    PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
    if (m->fp) fprintf(m->fp, "%.10e,%" PetscInt64_FMT ",%" PetscInt64_FMT "\n", (double)t, nt, ns);
  } else if (m->kind == 4) {
    if (m->fp) fprintf(m->fp, "%.10e", (double)t);
    PetscReal f[RIFT_MAX_GROUPS * RIFT_MAX_DIM];
    PetscCall(RiftRockGetReactions_Private(rift, f));
    for (PetscInt g = 1; g < RIFT_MAX_GROUPS; g++)
      for (PetscInt d = 0; d < rift->dim; d++)
        if (m->fp) fprintf(m->fp, ",%.10e", (double)f[g * rift->dim + d]);
    if (m->fp) fprintf(m->fp, "\n");
  } else if (m->kind == 1) {
    PetscReal e[RIFT_MAX_DIM];
    PetscCall(RiftComputeWaterExtent(rift, e));
    if (m->fp) fprintf(m->fp, "%.10e,%.10e,%.10e\n", (double)t, (double)e[0], (double)e[1]);
  } else {
    if (m->fp) fprintf(m->fp, "%.10e", (double)t);
    for (PetscInt k = 0; k < m->npts; k++) {
      PetscReal p;
      PetscCall(RiftProbePressure(rift, m->pts + k * rift->dim, &p));
      if (m->fp) fprintf(m->fp, ",%.10e", (double)p);
    }
    if (m->fp) fprintf(m->fp, "\n");
  }
  if (m->fp) fflush(m->fp);
  PetscFunctionReturn(0);
}

PetscErrorCode RiftMonitorSetFromOptions(Rift rift)
{
  char      file[PETSC_MAX_PATH_LEN];
  PetscBool flg;
  PetscInt  every = 1;
  MPI_Comm  comm  = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift monitors", "RiftMonitorSet");
  PetscCall(PetscOptionsInt("-rift_monitor_every", "Write monitors every N steps", "", every, &every, NULL));
  PetscCheck(every >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_monitor_every %" PetscInt_FMT " must be at least 1", every);
  const char *names[5] = {"-rift_monitor_energy", "-rift_monitor_front", "-rift_monitor_probe", "-rift_monitor_cracks", "-rift_monitor_reaction"};
  const char *help[5]  = {"CSV of kinetic, potential (elastic, contact) and total energy", "CSV of the water front (largest x, y)", "CSV of the water pressure at -rift_monitor_probe_points", "CSV of the cumulative tensile and shear crack counts", "CSV of the reaction force on each motion group (platens)"};
  PetscBool   rock;
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSROCK, &rock));
  PetscReal   pts[3 * 16];
  PetscInt    npts = 3 * 16;
  PetscBool   hasp;
  PetscCall(PetscOptionsRealArray("-rift_monitor_probe_points", "Probe points x0,y0,x1,y1,... for -rift_monitor_probe", "", pts, &npts, &hasp));
  for (PetscInt k = 0; k < 5; k++) {
    PetscCall(PetscOptionsString(names[k], help[k], "", "", file, sizeof(file), &flg));
    if (!flg) continue;
    RiftCSVMonitor *m;
    PetscCall(PetscNew(&m));
    m->kind  = k;
    m->every = every;
    if (k >= 3) PetscCheck(rock, comm, PETSC_ERR_ARG_WRONG, "%s needs rock in the scene", names[k]);
    if (k == 0) PetscCall(RiftCSVOpenContinue(rift, file, rock ? "step,t,dt,kinetic,potential,elastic,contact,total" : "step,t,dt,kinetic,potential,total", 1, &m->fp));
    if (k == 3) PetscCall(RiftCSVOpenContinue(rift, file, "t,tensile,shear", 0, &m->fp));
    if (k == 4) {
      char header[1024] = "t";
      for (PetscInt g = 1; g < RIFT_MAX_GROUPS; g++)
        for (PetscInt d = 0; d < rift->dim; d++) {
          char col[64];
          PetscCall(PetscSNPrintf(col, sizeof(col), ",f%c_%" PetscInt_FMT, (char)('x' + d), g));
          PetscCall(PetscStrlcat(header, col, sizeof(header)));
        }
      PetscCall(RiftCSVOpenContinue(rift, file, header, 0, &m->fp));
    }
    if (k == 1) PetscCall(RiftCSVOpenContinue(rift, file, "t,xmax,ymax", 0, &m->fp));
    if (k == 2) {
      char header[1024] = "t";
      PetscCheck(hasp && npts > 0 && npts % rift->dim == 0, comm, PETSC_ERR_ARG_WRONG, "-rift_monitor_probe needs -rift_monitor_probe_points with %" PetscInt_FMT " coordinates per point", rift->dim);
      PetscCheck(rift->aux_pressure >= 0, comm, PETSC_ERR_ARG_WRONG, "-rift_monitor_probe needs water in the scene");
      m->npts = npts / rift->dim;
      for (PetscInt j = 0; j < npts; j++) m->pts[j] = pts[j];
      for (PetscInt j = 0; j < m->npts; j++) {
        char col[64];
        PetscCall(PetscSNPrintf(col, sizeof(col), ",p%" PetscInt_FMT, j));
        PetscCall(PetscStrlcat(header, col, sizeof(header)));
      }
      PetscCall(RiftCSVOpenContinue(rift, file, header, 0, &m->fp));
    }
    PetscCall(RiftMonitorSet(rift, RiftCSVMonitorRun, m, RiftCSVMonitorDestroy));
  }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}
