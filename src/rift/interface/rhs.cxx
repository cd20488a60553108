/* The TS right-hand side: the kinematics and the rates of every active physics module, in their declared order */
#include <rift/private/riftimpl.h>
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
