static const char help[] = "Oscillating cantilever plate (Gray, Monaghan & Swift 2001): the period of the first bending\n"
                           "mode against linear beam theory, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), kL = 1.875\n"
                           "(T = 0.2541 s for the defaults), and the tip against SPHinXsys (VALIDATION.md).\n"
                           "Options: -rift_plate_nh (H/dp), -rift_plate_vf, -plate_tol (relative period error, default 0.03).\n";

#include <rift.h>
#include <cmath>
#include <vector>

/* the tip: the plate particle with the largest x on the mid-plane (found once, followed by id) */
typedef struct {
  PetscInt64             tip;
  PetscReal              y0, ylast, tlast;
  std::vector<PetscReal> cross; /* times of upward zero crossings of the tip displacement */
  PetscReal              ymax;
} Tip;

static PetscErrorCode TipMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Tip              *tp = (Tip *)ctx;
  const PetscReal  *x;
  const PetscInt64 *gid;
  PetscInt          n, bs, xo;
  PetscReal         y = -PETSC_MAX_REAL, yg;

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetGlobalIds(rift, &gid));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++)
    if (gid[i] == tp->tip) y = x[i * bs + xo + 1];
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(&y, &yg, 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD));
  yg -= tp->y0;
  if (step > 0 && tp->ylast < 0 && yg >= 0) tp->cross.push_back(tp->tlast + (t - tp->tlast) * (-tp->ylast) / (yg - tp->ylast));
  if (step > 0 && tp->ylast > 0 && yg <= 0) tp->cross.push_back(tp->tlast + (t - tp->tlast) * tp->ylast / (tp->ylast - yg));
  tp->ymax  = PetscMax(tp->ymax, PetscAbsReal(yg));
  tp->ylast = yg;
  tp->tlast = t;
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift           rift;
  Tip            tp;
  PetscReal      tol = 0.03, L = 0.2, H = 0.02, E = 2e6, nu = 0.3975, rho = 1000, dp, h, t;
  PetscInt       nh = 10, steps, N;
  PetscLogDouble w0, w1;
  PetscMPIInt    size;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-plate_tol", &tol, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_plate_length", &L, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-rift_plate_thickness", &H, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-rift_plate_nh", &nh, NULL));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENEPLATE));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  {
    RiftRockMaterial m;
    PetscCall(RiftRockGetMaterial(rift, &m));
    E = m.E, nu = m.nu, rho = m.rho0;
  }
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  { /* the tip particle: largest x, then the one nearest the mid-plane */
    const PetscReal  *x;
    const PetscInt64 *gid;
    PetscInt          n, bs, xo;
    struct {
      double  key;
      int     rank;
    } loc = {-1e300, 0}, glob;
    PetscInt64 best = -1;
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
    PetscCall(RiftGetLocalSize(rift, &n));
    PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
    PetscCall(RiftGetGlobalIds(rift, &gid));
    PetscCall(RiftGetState(rift, &x));
    for (PetscInt i = 0; i < n; i++) {
      const double key = x[i * bs + xo] - 1e-3 * std::fabs(x[i * bs + xo + 1] - 0.5 * dp); /* the row just above the mid-plane */
      if (key > loc.key) loc.key = key, best = gid[i], tp.y0 = x[i * bs + xo + 1];
    }
    PetscCall(RiftRestoreState(rift, &x));
    loc.rank = rank;
    PetscCallMPI(MPI_Allreduce(&loc, &glob, 1, MPI_DOUBLE_INT, MPI_MAXLOC, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Bcast(&best, 1, MPIU_INT64, glob.rank, PETSC_COMM_WORLD));
    PetscCallMPI(MPI_Bcast(&tp.y0, 1, MPIU_REAL, glob.rank, PETSC_COMM_WORLD));
    tp.tip = best;
  }
  tp.ylast = 0, tp.tlast = 0, tp.ymax = 0;
  PetscCall(RiftMonitorSet(rift, TipMonitor, &tp, NULL));
  PetscCall(PetscTime(&w0));
  PetscCall(RiftSolve(rift));
  PetscCall(PetscTime(&w1));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftGetStepNumber(rift, &steps));
  PetscCall(RiftGetGlobalSize(rift, &N));
  {
    const PetscReal k = 1.875 / L, omega = std::sqrt(E * H * H * k * k * k * k / (12 * rho * (1 - nu * nu))), Tth = 2 * M_PI / omega;
    PetscReal       T = 0;
    const size_t    nc = tp.cross.size();
    if (nc >= 3) T = 2 * (tp.cross[nc - 1] - tp.cross[0]) / (nc - 1); /* mean of the half periods */
    const PetscReal err = T > 0 ? (T - Tth) / Tth : 1.0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Cantilever plate: H/dp = %" PetscInt_FMT ", %" PetscInt_FMT " particles, t = %.3g, %d rank%s\n", nh, N, (double)t, size, size > 1 ? "s" : ""));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "zero crossings of the tip: %d (need 3)\n", (int)nc));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "period %.4f s vs beam theory %.4f s: error %+.1f %% (tolerance %.0f %%): %s\n", (double)T, (double)Tth, (double)(100 * err), (double)(100 * tol), PetscAbsReal(err) <= tol ? "PASS" : "FAIL"));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "RESULT err=%.6e T=%.6e amp=%.6e particles=%" PetscInt_FMT " steps=%" PetscInt_FMT " wall=%.3f\n", (double)err, (double)T, (double)tp.ymax, N, steps, (double)(w1 - w0)));
  }
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
