/* TSRIFTKDK: kick-drift-kick leapfrog for SPH with one right-hand side per step (docs/physics.md §6).

   The state is a block per particle; the TS is told which block entries are positions x and
   velocities v.  With F^n = f(X^n) kept from the end of the previous step (first same as last):
     kick   w^{n+1/2} = w^n + dt/2 F_w^n            for every non-position entry w (v, rho, tau, ...)
     drift  x^{n+1}   = x^n + dt (v^{n+1/2} + F_x^n - v^*)   (v^* the velocity F^n was evaluated
                                                            at: the XSPH part of F_x is kept)
     F^{n+1} = f(x^{n+1}, w^{n+1/2} + dt/2 F_w^n)      (rates at the predicted end state)
     kick   w^{n+1}   = w^{n+1/2} + dt/2 F_w^{n+1}
   Second order, symplectic for forces that depend on positions only. */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>

typedef struct {
  Vec       F0, F1, Y;
  PetscBool fsal; /* F0 holds f(vec_sol) */
  PetscInt  bs, dim, xoff, voff;
  PetscInt  nrhs;
} TS_RiftKDK;

static PetscErrorCode TSRiftKDKSetBlockLayout_RiftKDK(TS ts, PetscInt bs, PetscInt dim, PetscInt xoff, PetscInt voff)
{
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;

  PetscFunctionBegin;
  PetscCheck(bs > 0 && dim > 0 && xoff >= 0 && voff >= 0 && xoff + dim <= bs && voff + dim <= bs, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_OUTOFRANGE, "Invalid block layout bs %" PetscInt_FMT " dim %" PetscInt_FMT " x at %" PetscInt_FMT " v at %" PetscInt_FMT, bs, dim, xoff, voff);
  k->bs   = bs;
  k->dim  = dim;
  k->xoff = xoff;
  k->voff = voff;
  k->fsal = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/**
 * @brief TSRiftKDKSetBlockLayout - tells the kick-drift-kick integrator (TSRIFTKDK) which entries of each block of the
 * solution are positions and velocities.
 *
 * RiftSetUp() calls it for the Rift's TS; it matters only for a TSRIFTKDK used without a Rift.  Other TS types ignore
 * it.  The layout must fit in the block: 0 <= xoff, xoff + dim <= bs, and the same for voff.
 *
 * @par Logically collective
 * on the TS: every rank passes the same layout.
 *
 * @param[in] ts   the TS
 * @param[in] bs   entries per block (per particle)
 * @param[in] dim  the number of position (and velocity) components
 * @param[in] xoff offset of the positions in a block
 * @param[in] voff offset of the velocities in a block
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see TSRIFTKDK, RiftGetStateLayout(), RiftGetTS()
 */
PetscErrorCode TSRiftKDKSetBlockLayout(TS ts, PetscInt bs, PetscInt dim, PetscInt xoff, PetscInt voff)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(ts, TS_CLASSID, 1);
  PetscTryMethod(ts, "TSRiftKDKSetBlockLayout_C", (TS, PetscInt, PetscInt, PetscInt, PetscInt), (ts, bs, dim, xoff, voff));
  PetscFunctionReturn(0);
}

/* The rates F0 = f(Y) kept from the last step (first same as last), for a migration or a
   checkpoint to carry them, so that neither changes the next step by a single bit. */
PetscErrorCode TSRiftKDKGetRates_Private(TS ts, Vec *F0, Vec *Y, PetscBool *fsal)
{
  PetscBool is;

  PetscFunctionBegin;
  *F0 = *Y = NULL;
  *fsal    = PETSC_FALSE;
  PetscCall(PetscObjectTypeCompare((PetscObject)ts, TSRIFTKDK, &is));
  if (!is) PetscFunctionReturn(0);
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;
  if (!k->fsal || !k->F0) PetscFunctionReturn(0);
  *F0   = k->F0;
  *Y    = k->Y;
  *fsal = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* after TSSetUp(): rates of the current solution (local rows) */
PetscErrorCode TSRiftKDKSetRates_Private(TS ts, const PetscReal *F0, const PetscReal *Y)
{
  PetscBool  is;
  PetscReal *f, *y;
  PetscInt   n;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)ts, TSRIFTKDK, &is));
  if (!is) PetscFunctionReturn(0);
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;
  PetscCheck(k->F0 && k->Y, PetscObjectComm((PetscObject)ts), PETSC_ERR_ORDER, "TSSetUp() before setting the KDK rates");
  PetscCall(VecGetLocalSize(k->F0, &n));
  PetscCall(VecGetArray(k->F0, &f));
  PetscCall(VecGetArray(k->Y, &y));
  for (PetscInt i = 0; i < n; i++) f[i] = F0[i], y[i] = Y[i];
  PetscCall(VecRestoreArray(k->Y, &y));
  PetscCall(VecRestoreArray(k->F0, &f));
  k->fsal = PETSC_TRUE;
  PetscFunctionReturn(0);
}

static PetscErrorCode TSStep_RiftKDK(TS ts)
{
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;
  const PetscReal t0 = ts->ptime, dt = ts->time_step, hdt = 0.5 * dt;
  PetscReal  *x, *y;
  const PetscReal *f0, *f1;
  PetscInt    n;
  PetscBool   accept = PETSC_TRUE, stageok;
  PetscReal   next_dt = dt;

  PetscFunctionBegin;
  PetscCheck(k->bs > 0, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_WRONGSTATE, "TSRIFTKDK needs TSRiftKDKSetBlockLayout()");
  PetscCall(TSPreStage(ts, t0));
  if (!k->fsal) {
    PetscCall(TSComputeRHSFunction(ts, t0, ts->vec_sol, k->F0));
    PetscCall(VecCopy(ts->vec_sol, k->Y)); /* the point F0 was evaluated at */
    k->nrhs++;
    k->fsal = PETSC_TRUE;
  }
  PetscCall(VecGetLocalSize(ts->vec_sol, &n));
  PetscCheck(n % k->bs == 0, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "Local solution size %" PetscInt_FMT " is not a multiple of the block size %" PetscInt_FMT, n, k->bs);
  PetscCall(VecGetArray(ts->vec_sol, &x));
  PetscCall(VecGetArray(k->Y, &y));
  PetscCall(VecGetArrayRead(k->F0, &f0));
  const PetscInt np = n / k->bs, bs = k->bs, dim = k->dim, xo = k->xoff, vo = k->voff;
  if (xo == 0) /* positions first (Rift's layout): the same operations without a test per component */
    for (PetscInt i = 0; i < np; i++) {
      PetscReal       *xi = x + i * bs, *yi = y + i * bs;
      const PetscReal *fi = f0 + i * bs;
      for (PetscInt c = dim; c < bs; c++) xi[c] += hdt * fi[c];
      for (PetscInt d = 0; d < dim; d++) xi[d] += dt * (fi[d] - yi[vo + d] + xi[vo + d]);
      for (PetscInt d = 0; d < dim; d++) yi[d] = xi[d];
      for (PetscInt c = dim; c < bs; c++) yi[c] = xi[c] + hdt * fi[c];
    }
  else
    for (PetscInt i = 0; i < np; i++) {
      PetscReal       *xi = x + i * bs, *yi = y + i * bs;
      const PetscReal *fi = f0 + i * bs;
      for (PetscInt c = 0; c < bs; c++)
        if (c < xo || c >= xo + dim) xi[c] += hdt * fi[c];
      /* F0 was evaluated at velocity y_v: its position rate minus y_v is the non-inertial part
         (XSPH; zero for walls); the inertial part is the half-step velocity */
      for (PetscInt d = 0; d < dim; d++) xi[xo + d] += dt * (fi[xo + d] - yi[vo + d] + xi[vo + d]);
      for (PetscInt c = 0; c < bs; c++) yi[c] = (c >= xo && c < xo + dim) ? xi[c] : xi[c] + hdt * fi[c];
    }
  PetscCall(VecRestoreArrayRead(k->F0, &f0));
  PetscCall(VecRestoreArray(k->Y, &y));
  PetscCall(VecRestoreArray(ts->vec_sol, &x));
  PetscCall(TSComputeRHSFunction(ts, t0 + dt, k->Y, k->F1));
  k->nrhs++;
  PetscCall(VecGetArray(ts->vec_sol, &x));
  PetscCall(VecGetArrayRead(k->F1, &f1));
  {
    Rift rift = NULL;
    PetscCall(TSGetApplicationContext(ts, &rift));
    if (rift && ((PetscObject)rift)->classid == RIFT_CLASSID) PetscCall(RiftKDKFinalKick_Private(rift, x, f1, hdt, dt, np)); /* with the checks of the new state, one pass */
    else
      for (PetscInt i = 0; i < np; i++) {
        PetscReal       *xi = x + i * bs;
        const PetscReal *fi = f1 + i * bs;
        for (PetscInt c = 0; c < bs; c++)
          if (c < xo || c >= xo + dim) xi[c] += hdt * fi[c];
      }
  }
  PetscCall(VecRestoreArrayRead(k->F1, &f1));
  PetscCall(VecRestoreArray(ts->vec_sol, &x));
  { /* F1 becomes the F0 of the next step */
    Vec t = k->F0;
    k->F0 = k->F1;
    k->F1 = t;
  }
  PetscCall(TSPostStage(ts, t0 + dt, 0, &ts->vec_sol));
  PetscCall(TSAdaptCheckStage(ts->adapt, ts, t0 + dt, ts->vec_sol, &stageok));
  if (!stageok) {
    ts->reason = TS_DIVERGED_STEP_REJECTED;
    PetscFunctionReturn(0);
  }
  PetscCall(TSAdaptChoose(ts->adapt, ts, dt, NULL, &next_dt, &accept));
  PetscCheck(accept, PetscObjectComm((PetscObject)ts), PETSC_ERR_SUP, "TSRIFTKDK cannot reject a step (the adaptor chose a smaller step after the fact): use -ts_adapt_type rift");
  ts->ptime += dt;
  ts->time_step = next_dt;
  PetscFunctionReturn(0);
}

static PetscErrorCode TSSetUp_RiftKDK(TS ts)
{
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;

  PetscFunctionBegin;
  PetscCall(TSCheckImplicitTerm(ts));
  PetscCall(VecDuplicate(ts->vec_sol, &k->F0));
  PetscCall(VecDuplicate(ts->vec_sol, &k->F1));
  PetscCall(VecDuplicate(ts->vec_sol, &k->Y));
  k->fsal = PETSC_FALSE;
  PetscFunctionReturn(0);
}

static PetscErrorCode TSReset_RiftKDK(TS ts)
{
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;

  PetscFunctionBegin;
  PetscCall(VecDestroy(&k->F0));
  PetscCall(VecDestroy(&k->F1));
  PetscCall(VecDestroy(&k->Y));
  k->fsal = PETSC_FALSE;
  PetscFunctionReturn(0);
}

static PetscErrorCode TSDestroy_RiftKDK(TS ts)
{
  PetscFunctionBegin;
  PetscCall(TSReset_RiftKDK(ts));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSRiftKDKSetBlockLayout_C", NULL));
  PetscCall(PetscFree(ts->data));
  PetscFunctionReturn(0);
}

static PetscErrorCode TSView_RiftKDK(TS ts, PetscViewer viewer)
{
  TS_RiftKDK *k = (TS_RiftKDK *)ts->data;
  PetscBool   iascii;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &iascii));
  if (iascii) PetscCall(PetscViewerASCIIPrintf(viewer, "  kick-drift-kick leapfrog, one RHS per step (FSAL); block size %" PetscInt_FMT ", positions at %" PetscInt_FMT ", velocities at %" PetscInt_FMT "; %" PetscInt_FMT " RHS evaluations\n", k->bs, k->xoff, k->voff, k->nrhs));
  PetscFunctionReturn(0);
}

/* one step, no rejection: nothing to roll back to */
static PetscErrorCode TSRollBack_RiftKDK(TS ts)
{
  PetscFunctionBegin;
  SETERRQ(PetscObjectComm((PetscObject)ts), PETSC_ERR_SUP, "TSRIFTKDK cannot roll back a step");
}

/**
 * @def TSRIFTKDK
 * @brief TSRIFTKDK - "riftkdk": kick-drift-kick leapfrog for SPH with one right-hand side per step
 * (docs/physics.md §6), the TS of every Rift.
 *
 * With F^n = f(X^n) kept from the end of the previous step (first same as last): kick w^{n+1/2} = w^n + dt/2 F_w^n for
 * every entry but the positions; drift x^{n+1} = x^n + dt (v^{n+1/2} + F_x^n - v^*) (the XSPH part of F_x kept); F^{n+1}
 * = f(x^{n+1}, w^{n+1/2} + dt/2 F_w^n); kick w^{n+1} = w^{n+1/2} + dt/2 F_w^{n+1}.  Second order, symplectic for forces
 * that depend on positions only.  It needs the block layout (TSRiftKDKSetBlockLayout()), cannot roll back a step, and
 * takes TSADAPTRIFT as its default adaptor.  Other TS types (-ts_type rk, ssp, euler) drive the same right-hand side.
 *
 * @par Options Database Keys
 * - `-ts_type <riftkdk>` - select it (the Rift's default)
 *
 * @par Level
 * advanced
 *
 * @see TSRiftKDKSetBlockLayout(), TSADAPTRIFT, RiftGetTS()
 */
PETSC_INTERN PetscErrorCode TSCreate_RiftKDK(TS ts)
{
  TS_RiftKDK *k;

  PetscFunctionBegin;
  PetscCall(PetscNew(&k));
  ts->data               = k;
  ts->usessnes           = PETSC_FALSE;
  ts->default_adapt_type = TSADAPTRIFT;
  ts->ops->setup         = TSSetUp_RiftKDK;
  ts->ops->step          = TSStep_RiftKDK;
  ts->ops->reset         = TSReset_RiftKDK;
  ts->ops->destroy       = TSDestroy_RiftKDK;
  ts->ops->view          = TSView_RiftKDK;
  ts->ops->rollback      = TSRollBack_RiftKDK;
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSRiftKDKSetBlockLayout_C", TSRiftKDKSetBlockLayout_RiftKDK));
  PetscFunctionReturn(0);
}
