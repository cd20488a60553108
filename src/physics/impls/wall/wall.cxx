/* Fixed wall particles for water: the generalised wall of Adami, Hu & Adams (2012), docs/physics.md §4.
   Each wall particle takes the pressure extrapolated from its water neighbours,
     P_w = [sum_a P_a W_wa + (g - a_w) . sum_a rho_a x_wa W_wa] / sum_a W_wa,
   its density from the inverse EOS, and (no-slip) the velocity 2 v_w - sum_a v_a W_wa / sum_a W_wa. */
#include <rift/private/riftimpl.h>
#include <cmath>

#include "../water/waterimpl.h"

typedef enum { WALL_FREESLIP, WALL_NOSLIP } WallSlip;
static const char *const WallSlips[] = {"freeslip", "noslip", "WallSlip", "WALL_", NULL};

typedef struct {
  WallSlip    slip;
  PetscBool   clamp; /* walls never pull water: P_w >= 0 */
  PetscInt    aux_state, aux_p; /* [rho_w, v_w(dim), noslip flag]; pressure */
  RiftPhysics water;
} Wall;

static PetscErrorCode SetFromOptions_Wall(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Wall *w = (Wall *)p->data;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift wall options");
  PetscCall(PetscOptionsEnum("-rift_wall_slip", "Wall condition for the viscous term", "RIFTPHYSICSWALL", WallSlips, (PetscEnum)w->slip, (PetscEnum *)&w->slip, NULL));
  PetscCall(PetscOptionsBool("-rift_wall_clamp", "Clamp the wall pressure at zero (walls never pull water)", "RIFTPHYSICSWALL", w->clamp, &w->clamp, NULL));
  PetscOptionsHeadEnd();
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUp_Wall(RiftPhysics p)
{
  Wall *w    = (Wall *)p->data;
  Rift  rift = p->rift;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysics(rift, RIFTPHYSICSWATER, &w->water));
  PetscCheck(w->water, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "The wall module serves water: the scene must also add the water module");
  PetscCall(RiftFieldRegister(rift, "wallstate", rift->dim + 1, 0, &w->aux_state)); /* per-step, packed order */
  PetscCall(RiftFieldRegister(rift, "pressure", 1, RIFT_FIELD_WRITTEN, &w->aux_p));
  rift->mobile[RIFT_PHASE_WALL]                   = PETSC_FALSE;
  PetscCall(RiftWaterGetReference(rift, &rift->phase_rho0[RIFT_PHASE_WALL], NULL)); /* the water's, with its options */
  rift->pairs[RIFT_PHASE_WATER][RIFT_PHASE_WALL]  = PETSC_TRUE;
  rift->pairs[RIFT_PHASE_WALL][RIFT_PHASE_WATER]  = PETSC_TRUE;
  PetscFunctionReturn(0);
}

template <int D, class K>
static PetscErrorCode Prepare2_Wall_Loop(Rift rift, Wall *w)
{
  const PetscInt   nl = rift->nlocal, nall = nl + rift->nghost;
  const PetscInt   HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HR = RIFT_HOT_RHO(D), HP = RIFT_HOT_P(D), HVL = RIFT_HOT_VOL(D), HM = RIFT_HOT_M(D);
  PetscReal       *hot = rift->st->hot.data();
  PetscReal       *P = RiftFieldArray(rift, w->aux_p), *S;
  const PetscInt  *perm = rift->st->perm.data(), *hph = rift->st->hph.data();

  PetscFunctionBegin;
  rift->st->field[w->aux_state].resize((size_t)nall * (D + 1)); /* packed order: [v_w(D), noslip] */
  S = RiftFieldArray(rift, w->aux_state);
  for (PetscInt i = 0; i < nall; i++) {
    PetscReal *yi = hot + i * HS;
    if (hph[i] != RIFT_PHASE_WALL || perm[i] >= nl) continue;
    PetscReal sw, sp, sv[D];
    RiftAdamiSums<D, K>(rift, rift->hph[RIFT_PHASE_WATER], hot, i, NULL, &sw, &sp, sv);
    PetscReal *si = S + i * (D + 1);
    PetscReal  Pw = sw > 0 ? sp / sw : 0.0;
    if (w->clamp) Pw = PetscMax(Pw, 0.0);
    P[perm[i]] = Pw;
    PetscCall(RiftWaterDensityFromPressure(w->water, Pw, &yi[HR]));
    yi[HP]  = Pw / (yi[HR] * yi[HR]);
    yi[HVL] = yi[HM] / yi[HR];
    for (PetscInt d = 0; d < D; d++) si[d] = sw > 0 ? 2.0 * yi[HV + d] - sv[d] / sw : 0.0;
    si[D] = (w->slip == WALL_NOSLIP && sw > 0) ? 1.0 : 0.0;
  }
  /* ghost walls take the pressure, density and wall state their owners computed */
  PetscCall(RiftGhostsUpdatePacked(rift, hot, HS, HR, 3)); /* rho, P/rho^2, m/rho */
  PetscCall(RiftGhostsUpdatePacked(rift, S, D + 1, 0, D + 1));
  PetscFunctionReturn(0);
}

static PetscErrorCode Prepare2_Wall(RiftPhysics p)
{
  PetscFunctionBegin;
  RIFT_DISPATCH(p->rift, Prepare2_Wall_Loop, p->rift, (Wall *)p->data);
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Wall(RiftPhysics p, PetscViewer viewer)
{
  Wall *w = (Wall *)p->data;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "wall: Adami et al. 2012 generalised wall, %s, pressure %s\n", WallSlips[w->slip], w->clamp ? "clamped at 0" : "unclamped"));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_Wall(RiftPhysics p)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(p->data));
  PetscFunctionReturn(0);
}

/**
 * @def RIFTPHYSICSWALL
 * @brief RIFTPHYSICSWALL - "wall": fixed wall particles for the water, the generalised wall of Adami, Hu & Adams 2012
 * (docs/physics.md §4).
 *
 * Each wall particle takes the pressure extrapolated from its water neighbours, P_w = [sum_a P_a W_wa + (g - a_w) .
 * sum_a rho_a x_wa W_wa] / sum_a W_wa, its density from the inverse equation of state of the water, and with no-slip
 * the velocity 2 v_w - sum_a v_a W_wa / sum_a W_wa in the viscous term.  Scenes add the wall particles with
 * RiftAddWallLayers().
 *
 * @par Options Database Keys
 * - `-rift_wall_slip <freeslip>` - the wall condition of the viscous term: freeslip or noslip
 * - `-rift_wall_clamp <true>` - clamp the wall pressure at zero (walls never pull water)
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddWallLayers(), RIFTPHYSICSWATER
 */
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Wall(RiftPhysics p)
{
  Wall *w;

  PetscFunctionBegin;
  PetscCall(PetscNew(&w));
  w->slip                = WALL_FREESLIP;
  w->clamp               = PETSC_TRUE;
  p->data                = w;
  for (RiftPhysicsType before : {RIFTPHYSICSGRAVITY, RIFTPHYSICSWATER}) PetscCall(RiftPhysicsSetRunAfter(p, before)); /* the wall pressure from the water's */
  p->ops->setfromoptions = SetFromOptions_Wall;
  p->ops->setup          = SetUp_Wall;
  p->ops->prepare2       = Prepare2_Wall;
  p->ops->view           = View_Wall;
  p->ops->destroy        = Destroy_Wall;
  PetscFunctionReturn(0);
}
