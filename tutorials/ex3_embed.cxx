static const char help[] = "Embedding Rift: a user program registers its own scene and its own monitor and drives Rift\n"
                           "from its own main().  The scene is a square blob of water in free fall (water and gravity\n"
                           "only: no walls, so no wall module is set up).  Pair forces are equal and opposite, so the\n"
                           "centroid must fall as y0 - g t^2/2: the monitor checks it every step.\n"
                           "Options: -blob_n (particles per side), -blob_tol (relative centroid error), -blob_lift (raise the blob).\n";

#include <rift.h>
#include "tutorial.h"
#include <cmath>
#include <vector>

/* The user's scene: declares dimension, spacing, physics and adds the particles. */
static PetscErrorCode SceneBlob(Rift rift)
{
  PetscInt  n = 20;
  PetscReal lo[2] = {-1, -5}, hi[2] = {1, 1.5}, g[2] = {0, -9.81}, lift = 0;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-blob_n", &n, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-blob_lift", &lift, NULL)); /* moves the blob up (2: outside the domain) */
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, 1.0 / n, 1.5));
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetGravity(rift, g));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 20.0));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftSetDefaultFinalTime(rift, 0.5));
  {
    const PetscReal blo[2] = {-0.5, lift}, bhi[2] = {0.5, 1 + lift};
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_WATER, blo, bhi, NULL));
  }
  PetscFunctionReturn(0);
}

typedef struct {
  PetscReal y0, maxerr;
} Centroid;

static PetscErrorCode CentroidHeight(Rift rift, PetscReal *yc)
{
  const PetscReal *x, *m;
  PetscInt         n, bs, xo;
  PetscReal        s[2] = {0, 0}, gs[2];

  PetscFunctionBegin;
  PetscCall(RiftGetLocalSize(rift, &n));
  PetscCall(RiftGetStateLayout(rift, &bs, &xo, NULL, NULL));
  PetscCall(RiftGetMasses(rift, &m));
  PetscCall(RiftGetState(rift, &x));
  for (PetscInt i = 0; i < n; i++) s[0] += m[i] * x[i * bs + xo + 1], s[1] += m[i];
  PetscCall(RiftRestoreState(rift, &x));
  PetscCallMPI(MPI_Allreduce(s, gs, 2, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD));
  *yc = gs[0] / gs[1];
  PetscFunctionReturn(0);
}

/* The user's monitor: centroid against free fall */
static PetscErrorCode CentroidMonitor(Rift rift, PetscInt step, PetscReal t, void *ctx)
{
  Centroid *c = (Centroid *)ctx;
  PetscReal yc;

  PetscFunctionBegin;
  PetscCall(CentroidHeight(rift, &yc));
  if (step == 0) c->y0 = yc;
  c->maxerr = PetscMax(c->maxerr, PetscAbsReal(yc - (c->y0 - 0.5 * 9.81 * t * t)));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift      rift;
  TS        ts;
  Centroid  c   = {0, 0};
  PetscReal tol = 1e-9, t;
  PetscBool haswall;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-blob_tol", &tol, NULL));
  PetscCall(RiftSceneRegister("blob", SceneBlob));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "blob"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftMonitorSet(rift, CentroidMonitor, &c, NULL));
  PetscCall(RiftGetTS(rift, &ts)); /* the TS is the user's to adjust, e.g. -ts_max_time or TSSetMaxSteps */
  PetscCall(RiftSolve(rift));
  PetscCall(RiftGetTime(rift, &t));
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWALL, &haswall));
  const PetscReal drop = 0.5 * 9.81 * t * t, rel = c.maxerr / drop;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "User scene 'blob': t = %.3g, wall module %s\n", (double)t, haswall ? "present (FAIL)" : "absent"));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "centroid vs free fall: max error %.2e of the drop (tolerance %.0e): %s\n", (double)rel, (double)tol, rel <= tol ? "PASS" : "FAIL"));
  PetscCall(RiftDestroy(&rift));
  PetscCall(TutorialFinalize());
  return 0;
}
