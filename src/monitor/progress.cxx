/* Progress of a long run (-rift_monitor_progress [seconds]): every so many seconds of wall time, one line with the
   simulated time, the step, dt, the particle-steps per second and an estimate of the time left, on standard error,
   so that it reaches the terminal when standard output goes to a log file (the main job).  Rank 0 decides by its
   own clock and prints; nothing is reduced, so it costs nothing on the other ranks and changes no result. */
#include <rift/private/riftimpl.h>
#include <cstdlib>

typedef struct {
  PetscReal      interval;          /* wall seconds between lines */
  PetscLogDouble start, last;       /* wall clock at the first call and at the last line */
  PetscReal      t0;                /* simulated time at the first call */
  PetscInt       step0;             /* step at the first call */
  PetscBool      started;
  char           label[64];         /* -rift_monitor_progress_label: which run (a study runs several at once) */
} RiftProgress;

static PetscErrorCode RiftProgressDestroy(void **ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

/* "1 h 02 min", "3 min 20 s", "12 s" */
static void FormatDuration(PetscReal s, char buf[], size_t len)
{
  if (!(s >= 0) || s > 1e8) {
    PetscSNPrintf(buf, len, "?");
    return;
  }
  const long n = (long)(s + 0.5);
  if (n >= 3600) PetscSNPrintf(buf, len, "%ld h %02ld min", n / 3600, (n % 3600) / 60);
  else if (n >= 60) PetscSNPrintf(buf, len, "%ld min %02ld s", n / 60, n % 60);
  else PetscSNPrintf(buf, len, "%ld s", n);
}

static PetscErrorCode RiftProgressRun(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  RiftProgress  *p = (RiftProgress *)ctx;
  PetscLogDouble now;
  PetscReal      tmax = 0, dt = 0;
  PetscBool      last;

  PetscFunctionBegin;
  PetscCall(PetscTime(&now));
  if (!p->started) {
    p->started = PETSC_TRUE, p->start = p->last = now, p->t0 = t, p->step0 = step;
    PetscFunctionReturn(0);
  }
  if (rift->ts) {
    PetscCall(TSGetMaxTime(rift->ts, &tmax));
    PetscCall(TSGetTimeStep(rift->ts, &dt));
  }
  last = (PetscBool)(tmax > 0 && t >= tmax * (1 - 1e-12));
  if (now - p->last < p->interval && !last) PetscFunctionReturn(0);
  p->last = now;
  {
    const PetscReal el = (PetscReal)(now - p->start), done = t - p->t0, psps = el > 0 ? (PetscReal)rift->nglobal * (step - p->step0) / el : 0;
    char            e[64], r[64];
    FormatDuration(el, e, sizeof(e));
    FormatDuration(done > 0 && tmax > t ? el * (tmax - t) / done : 0, r, sizeof(r));
    if (!last) PetscCall(PetscStrlcat(r, " left", sizeof(r)));
    PetscCall(PetscFPrintf(PetscObjectComm((PetscObject)rift), PETSC_STDERR, "progress%s%s: t %.4g of %.4g s (%.1f %%), step %" PetscInt_FMT ", dt %.3g s, %.3g particle-steps/s, %s elapsed, %s\n", p->label[0] ? " " : "", p->label, (double)t, (double)tmax, tmax > 0 ? (double)(100 * t / tmax) : 0.0, step, (double)dt, (double)psps, e, last ? "done" : r));
  }
  PetscFunctionReturn(0);
}

/* -rift_monitor_progress [seconds] (default 5 s); called from RiftMonitorSetFromOptions() inside its options block */
PetscErrorCode RiftProgressSetFromOptions_Private(Rift rift, PetscOptionItems *PetscOptionsObject)
{
  char      buf[64] = "";
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsString("-rift_monitor_progress", "Print the progress (simulated time, step, dt, particle-steps/s, time left) on standard error every this many wall seconds (no value: 5)", "RiftMonitorSet", buf, buf, sizeof(buf), &set));
  if (!set || RiftOptionValueIsOff(buf)) PetscFunctionReturn(0);
  char     *end = NULL;
  PetscReal s   = buf[0] ? (PetscReal)strtod(buf, &end) : 5.0;
  PetscCheck(!buf[0] || (end && !*end && s > 0), PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "-rift_monitor_progress %s: give the seconds of wall time between lines (a positive number), or no value for 5 s", buf);
  RiftProgress *p;
  PetscCall(PetscNew(&p));
  p->interval = s;
  PetscCall(PetscOptionsString("-rift_monitor_progress_label", "A label at the start of every progress line (which run: a study runs several at once)", "RiftMonitorSet", p->label, p->label, sizeof(p->label), NULL));
  PetscCall(RiftMonitorSet(rift, RiftProgressRun, p, RiftProgressDestroy));
  PetscFunctionReturn(0);
}
