/* Built-in CSV monitors, switched on by options whose value is a PETSc viewer spec, ascii:FILE[:ascii_csv]
   (a bare FILE means ascii:FILE; ascii alone: the terminal), kept in a PetscViewerAndFormat:
     -rift_monitor_energy FILE   step, t, dt, kinetic, potential, total energy
     -rift_monitor_front FILE    t, largest x and largest y of any water particle
     -rift_monitor_probe FILE with -rift_monitor_probe_points x0,y0[,x1,y1...]   t, pressure at each point
     -rift_monitor_cracks FILE   t, cumulative tensile and shear failures (rock)
     -rift_monitor_reaction FILE t, force on each motion group g > 0 (rock; platens)
   With rock, the energy monitor adds the elastic and contact energies to the total.
   -rift_monitor_every N writes every N-th step (default 1). */
#include <rift/private/riftimpl.h>
#include <cstdio>

typedef struct {
  PetscViewerAndFormat *vf;
  PetscBool             rock; /* the scene has rock (the energy adds its elastic and contact energies) */
  PetscInt              kind, every, npts;
  PetscReal             pts[3 * 16];
} RiftCSVMonitor;

static PetscErrorCode RiftCSVMonitorDestroy(void **ctx)
{
  RiftCSVMonitor *m = (RiftCSVMonitor *)*ctx;

  PetscFunctionBegin;
  PetscCall(PetscViewerAndFormatDestroy(&m->vf));
  PetscCall(PetscFree(m));
  PetscFunctionReturn(0);
}

/* The viewer of a CSV monitor from its option's value: FILE (compatibility: ascii:FILE), ascii:FILE[:ascii_csv], or
   ascii / stdout (the terminal).  A restarted run keeps the lines of FILE up to its restart time and appends;
   otherwise the file is written afresh with its header.  Collective. */
static PetscErrorCode RiftCSVMonitorViewer(Rift rift, const char opt[], const char value[], const char header[], PetscInt tcol, PetscViewerAndFormat **vf)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  char        spec[PETSC_MAX_PATH_LEN], *type = spec, *file = NULL, *fmt = NULL;
  PetscViewer v;
  PetscBool   append = PETSC_FALSE, isascii, isstdout, iscsv, isdefault;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(spec, value, sizeof(spec)));
  PetscCall(PetscStrchr(spec, ':', &file));
  if (file) {
    *file++ = 0;
    PetscCall(PetscStrchr(file, ':', &fmt));
    if (fmt) *fmt++ = 0;
  }
  PetscCall(PetscStrcmp(type, PETSCVIEWERASCII, &isascii));
  PetscCall(PetscStrcmp(type, "stdout", &isstdout));
  if (!file && !isascii && !isstdout) file = type, type = (char *)PETSCVIEWERASCII, isascii = PETSC_TRUE; /* a bare file name */
  PetscCheck(isascii || (isstdout && !file), comm, PETSC_ERR_ARG_WRONG, "%s %s: the CSV monitors write text; give FILE, ascii:FILE, ascii:FILE:ascii_csv, or ascii for the terminal", opt, value);
  PetscCall(PetscStrcmp(fmt ? fmt : "", "", &iscsv));
  if (!iscsv) PetscCall(PetscStrcasecmp(fmt, PetscViewerFormats[PETSC_VIEWER_ASCII_CSV], &iscsv));
  PetscCall(PetscStrcasecmp(fmt ? fmt : "", PetscViewerFormats[PETSC_VIEWER_DEFAULT], &isdefault));
  PetscCheck(iscsv || isdefault, comm, PETSC_ERR_ARG_WRONG, "%s %s: format %s is not one a CSV monitor writes; use ascii_csv (or leave it out)", opt, value, fmt);
  if (!file || !file[0]) { /* the terminal */
    PetscCall(PetscViewerASCIIGetStdout(comm, &v));
    PetscCall(PetscObjectReference((PetscObject)v));
  } else {
    PetscMPIInt rank, ok = 1;
    PetscCall(RiftCSVTrimForRestart(rift, file, tcol, &append));
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    if (rank == 0) { /* a clear message instead of the viewer's, agreed on by all ranks */
      FILE *fp = fopen(file, "a");
      ok       = fp != NULL;
      if (fp) fclose(fp);
    }
    PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm));
    PetscCheck(ok, comm, PETSC_ERR_FILE_OPEN, "Cannot open CSV file %s for writing (%s): check that its folder exists and is writable", file, opt);
    PetscCall(PetscViewerCreate(comm, &v));
    PetscCall(PetscViewerSetType(v, PETSCVIEWERASCII));
    PetscCall(PetscViewerFileSetMode(v, append ? FILE_MODE_APPEND : FILE_MODE_WRITE));
    PetscCall(PetscViewerFileSetName(v, file));
  }
  PetscCall(PetscViewerAndFormatCreate(v, PETSC_VIEWER_ASCII_CSV, vf));
  PetscCall(PetscViewerDestroy(&v));
  if (!append) {
    PetscCall(PetscViewerASCIIPrintf((*vf)->viewer, "%s\n", header));
    PetscCall(PetscViewerFlush((*vf)->viewer));
  }
  PetscFunctionReturn(0);
}

/*@
  RiftComputeWaterExtent - the largest coordinate of any water particle in each direction (collective).
@*/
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

/* One function per built-in monitor: the CSV line of one step (rank 0 writes). */
static PetscErrorCode MonitorEnergy(Rift rift, PetscInt step, PetscReal t, RiftCSVMonitor *m)
{
  PetscViewer v = m->vf->viewer;
  PetscReal   ek, ep, dt = 0, ee = 0, ec = 0;

  PetscFunctionBegin;
  PetscCall(RiftComputeEnergy(rift, &ek, &ep));
  if (rift->ts) PetscCall(TSGetTimeStep(rift->ts, &dt));
  if (m->rock) {
    PetscCall(RiftRockComputeEnergy(rift, &ee, &ec));
    PetscCall(PetscViewerASCIIPrintf(v, "%" PetscInt_FMT ",%.10e,%.6e,%.10e,%.10e,%.10e,%.10e,%.10e\n", step, (double)t, (double)dt, (double)ek, (double)ep, (double)ee, (double)ec, (double)(ek + ep + ee + ec)));
  } else PetscCall(PetscViewerASCIIPrintf(v, "%" PetscInt_FMT ",%.10e,%.6e,%.10e,%.10e,%.10e\n", step, (double)t, (double)dt, (double)ek, (double)ep, (double)(ek + ep)));
  PetscFunctionReturn(0);
}

static PetscErrorCode MonitorFront(Rift rift, PetscInt step, PetscReal t, RiftCSVMonitor *m)
{
  PetscReal e[RIFT_MAX_DIM];

  PetscFunctionBegin;
  PetscCall(RiftComputeWaterExtent(rift, e));
  PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, "%.10e,%.10e,%.10e\n", (double)t, (double)e[0], (double)e[1]));
  PetscFunctionReturn(0);
}

static PetscErrorCode MonitorProbe(Rift rift, PetscInt step, PetscReal t, RiftCSVMonitor *m)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, "%.10e", (double)t));
  for (PetscInt k = 0; k < m->npts; k++) {
    PetscReal p;
    PetscCall(RiftProbePressure(rift, m->pts + k * rift->dim, &p));
    PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, ",%.10e", (double)p));
  }
  PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, "\n"));
  PetscFunctionReturn(0);
}

static PetscErrorCode MonitorCracks(Rift rift, PetscInt step, PetscReal t, RiftCSVMonitor *m)
{
  PetscInt64 nt, ns;

  PetscFunctionBegin;
  PetscCall(RiftRockGetCrackCounts(rift, &nt, &ns));
  PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, "%.10e,%" PetscInt64_FMT ",%" PetscInt64_FMT "\n", (double)t, nt, ns));
  PetscFunctionReturn(0);
}

static PetscErrorCode MonitorReaction(Rift rift, PetscInt step, PetscReal t, RiftCSVMonitor *m)
{
  PetscReal f[RIFT_MAX_GROUPS * RIFT_MAX_DIM];

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, "%.10e", (double)t));
  PetscCall(RiftRockGetReactions_Private(rift, f));
  for (PetscInt g = 1; g < RIFT_MAX_GROUPS; g++)
    for (PetscInt d = 0; d < rift->dim; d++) PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, ",%.10e", (double)f[g * rift->dim + d]));
  PetscCall(PetscViewerASCIIPrintf(m->vf->viewer, "\n"));
  PetscFunctionReturn(0);
}

/* and its CSV header */
static PetscErrorCode HeaderEnergy(Rift rift, const RiftCSVMonitor *m, char h[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(h, m->rock ? "step,t,dt,kinetic,potential,elastic,contact,total" : "step,t,dt,kinetic,potential,total", len));
  PetscFunctionReturn(0);
}

static PetscErrorCode HeaderFront(Rift rift, const RiftCSVMonitor *m, char h[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(h, "t,xmax,ymax", len));
  PetscFunctionReturn(0);
}

static PetscErrorCode HeaderProbe(Rift rift, const RiftCSVMonitor *m, char h[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(h, "t", len));
  for (PetscInt j = 0; j < m->npts; j++) {
    char col[64];
    PetscCall(PetscSNPrintf(col, sizeof(col), ",p%" PetscInt_FMT, j));
    PetscCall(PetscStrlcat(h, col, len));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode HeaderCracks(Rift rift, const RiftCSVMonitor *m, char h[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(h, "t,tensile,shear", len));
  PetscFunctionReturn(0);
}

static PetscErrorCode HeaderReaction(Rift rift, const RiftCSVMonitor *m, char h[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(h, "t", len));
  for (PetscInt g = 1; g < RIFT_MAX_GROUPS; g++)
    for (PetscInt d = 0; d < rift->dim; d++) {
      char col[64];
      PetscCall(PetscSNPrintf(col, sizeof(col), ",f%c_%" PetscInt_FMT, (char)('x' + d), g));
      PetscCall(PetscStrlcat(h, col, len));
    }
  PetscFunctionReturn(0);
}

/* the table of the built-in monitors: option, help, what it needs, its time column (for a restart), its line, its header */
typedef struct {
  const char *name, *help;
  PetscBool   rock, water;
  PetscInt    tcol;
  PetscErrorCode (*line)(Rift, PetscInt, PetscReal, RiftCSVMonitor *);
  PetscErrorCode (*header)(Rift, const RiftCSVMonitor *, char[], size_t);
} RiftCSVMonitorType;
static const RiftCSVMonitorType RiftCSVMonitorTypes[] = {
  {"-rift_monitor_energy", "CSV of kinetic, potential (elastic, contact) and total energy", PETSC_FALSE, PETSC_FALSE, 1, MonitorEnergy, HeaderEnergy},
  {"-rift_monitor_front", "CSV of the water front (largest x, y)", PETSC_FALSE, PETSC_FALSE, 0, MonitorFront, HeaderFront},
  {"-rift_monitor_probe", "CSV of the water pressure at -rift_monitor_probe_points", PETSC_FALSE, PETSC_TRUE, 0, MonitorProbe, HeaderProbe},
  {"-rift_monitor_cracks", "CSV of the cumulative tensile and shear crack counts", PETSC_TRUE, PETSC_FALSE, 0, MonitorCracks, HeaderCracks},
  {"-rift_monitor_reaction", "CSV of the reaction force on each motion group (platens)", PETSC_TRUE, PETSC_FALSE, 0, MonitorReaction, HeaderReaction},
};

static PetscErrorCode RiftCSVMonitorRun(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  RiftCSVMonitor *m = (RiftCSVMonitor *)ctx;

  PetscFunctionBegin;
  if (step % m->every) PetscFunctionReturn(0);
  PetscCall((*RiftCSVMonitorTypes[m->kind].line)(rift, step, t, m));
  PetscCall(PetscViewerFlush(m->vf->viewer)); /* a crash leaves every completed line on disk */
  PetscFunctionReturn(0);
}

PetscErrorCode RiftMonitorSetFromOptions(Rift rift)
{
  char      file[PETSC_MAX_PATH_LEN];
  PetscBool flg, rock, water, hasp;
  PetscInt  every = 1, npts = 3 * 16;
  PetscReal pts[3 * 16];
  MPI_Comm  comm  = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSROCK, &rock));
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &water));
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift monitors", "RiftMonitorSet");
  PetscCall(PetscOptionsInt("-rift_monitor_every", "Write monitors every N steps", "RiftMonitorSet", every, &every, NULL));
  PetscCheck(every >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_monitor_every %" PetscInt_FMT " must be at least 1", every);
  PetscCall(RiftProgressSetFromOptions_Private(rift, PetscOptionsObject));
  PetscCall(PetscOptionsRealArray("-rift_monitor_probe_points", "Probe points x0,y0,x1,y1,... for -rift_monitor_probe", "RiftProbePressure", pts, &npts, &hasp));
  for (PetscInt k = 0; k < (PetscInt)(sizeof(RiftCSVMonitorTypes) / sizeof(RiftCSVMonitorTypes[0])); k++) {
    const RiftCSVMonitorType *type = &RiftCSVMonitorTypes[k];
    char                      h[256], header[1024];
    PetscCall(PetscSNPrintf(h, sizeof(h), "%s: a viewer, ascii:FILE[:ascii_csv] (or just FILE; ascii: the terminal)", type->help));
    PetscCall(PetscOptionsString(type->name, h, "RiftMonitorSet", "", file, sizeof(file), &flg));
    if (!flg) continue;
    PetscCheck(!type->rock || rock, comm, PETSC_ERR_ARG_WRONG, "%s needs rock in the scene", type->name);
    PetscCheck(!type->water || (water && rift->aux_pressure >= 0), comm, PETSC_ERR_ARG_WRONG, "%s needs water in the scene", type->name);
    RiftCSVMonitor *m;
    PetscCall(PetscNew(&m));
    m->kind  = k;
    m->every = every;
    m->rock  = rock;
    if (type->line == MonitorProbe) {
      PetscCheck(hasp && npts > 0 && npts % rift->dim == 0, comm, PETSC_ERR_ARG_WRONG, "-rift_monitor_probe needs -rift_monitor_probe_points with %" PetscInt_FMT " coordinates per point", rift->dim);
      m->npts = npts / rift->dim;
      for (PetscInt j = 0; j < npts; j++) m->pts[j] = pts[j];
    }
    PetscCall((*type->header)(rift, m, header, sizeof(header)));
    PetscCall(RiftCSVMonitorViewer(rift, type->name, file, header, type->tcol, &m->vf));
    PetscCall(RiftMonitorSet(rift, RiftCSVMonitorRun, m, RiftCSVMonitorDestroy));
  }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}
