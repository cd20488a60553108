/* Built-in CSV monitors, switched on by options:
     -rift_monitor_energy FILE   step, t, dt, kinetic, potential, total energy
     -rift_monitor_front FILE    t, largest x and largest y of any water particle
     -rift_monitor_probe FILE with -rift_monitor_probe_points x0,y0[,x1,y1...]   t, pressure at each point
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

/*@
  RiftComputeWaterExtent - the largest coordinate of any water particle in each direction (collective).
@*/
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
    PetscReal ek, ep, dt = 0;
    PetscCall(RiftComputeEnergy(rift, &ek, &ep));
    if (rift->ts) PetscCall(TSGetTimeStep(rift->ts, &dt));
    if (m->fp) fprintf(m->fp, "%" PetscInt_FMT ",%.10e,%.6e,%.10e,%.10e,%.10e\n", step, (double)t, (double)dt, (double)ek, (double)ep, (double)(ek + ep));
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
  const char *names[3] = {"-rift_monitor_energy", "-rift_monitor_front", "-rift_monitor_probe"};
  const char *help[3]  = {"CSV of kinetic, potential and total energy", "CSV of the water front (largest x, y)", "CSV of the water pressure at -rift_monitor_probe_points"};
  PetscReal   pts[3 * 16];
  PetscInt    npts = 3 * 16;
  PetscBool   hasp;
  PetscCall(PetscOptionsRealArray("-rift_monitor_probe_points", "Probe points x0,y0,x1,y1,... for -rift_monitor_probe", "", pts, &npts, &hasp));
  for (PetscInt k = 0; k < 3; k++) {
    PetscCall(PetscOptionsString(names[k], help[k], "", "", file, sizeof(file), &flg));
    if (!flg) continue;
    RiftCSVMonitor *m;
    PetscCall(PetscNew(&m));
    m->kind  = k;
    m->every = every;
    if (k == 0) PetscCall(RiftCSVOpenContinue(rift, file, "step,t,dt,kinetic,potential,total", 1, &m->fp));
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
