/* Fluid-solid coupling (docs/physics.md §5), one SPH framework, no second solver: each particle's
   neighbour set is split by phase and each pair type has its own law.
   - Water <-> intact rock: the rock particles near water are a moving, deformable wall
     (Adami et al. 2012): each takes the pressure extrapolated from its water neighbours,
       P_i^f = [sum_a P_a W_ia + g . sum_a rho_a x_ia W_ia] / sum_a W_ia   (clamped at 0 by default,
     and so is the water's own P_a in the pair force: water never pulls on rock), the density
     rho_i^f of the water EOS at P_i^f and the fluid mass m_i^f = rho_i^f V_i; the pair
     force on the water is  f_a = -m_a m_i^f (P_a/rho_a^2 + P_i^f/rho_i^f^2 + Pi_ai) grad_a W_ai
     with the rock's velocity in Pi_ai, and f_i = -f_a.  The water's continuity equation sees the
     rock's velocity.  g in the extrapolation is g - a_i with a_i the rock particle's acceleration at
     the start of the step (the last right-hand side of the previous step, kept in the state).
   - Water <-> broken particles (DP): the repulsive force of Monaghan (1994),
       f_ad = chi [(r0/r)^q1 - (r0/r)^q2] x_ad / r^2 per unit water mass for r < r0,
     on the water and minus m_a f_ad on the DP: water entering a crack pushes the pieces apart.
     With RiftCouplingSetBrokenAsWall the DPs are Adami walls like intact rock instead (the tunnel scene):
     the repulsion switches on the step a particle breaks, with water possibly deep inside r0.
   Both sides of every pair are gathers by their owners (bitwise independent of the rank layout). */
#include "../rock/rockimpl.h"
#include <cmath>

#include "../water/waterimpl.h"

typedef struct {
  PetscReal   chi, r0fac, q1, q2;
  PetscBool   clamp, wallacc, dpwall; /* dpwall: broken particles are Adami walls too (no repulsion) */
  RiftPhysics water;
  Rock       *rock;
  PetscReal   rho0, c0, alpha, beta; /* of the water */
  /* packed, owned + ghosts: rock as wall [P^f/rho^f^2, m^f] */
  std::vector<PetscReal> wall;
  PetscInt    aux_pf;                /* output: the fluid pressure on the rock */
  PetscBool   held;                  /* the pre-stage holds the water (-rift_relax_water held): no coupling */
  PetscInt    userset;               /* settings a program made before the scene (RiftSettingFromScene_Private) */
} Coupling;

/* the coupling module's type-specific settings, composed on the module */
static PetscErrorCode RiftCouplingSetRepulsion_Coupling(RiftPhysics p, PetscReal chi)
{
  Coupling *c = (Coupling *)p->data;

  PetscFunctionBegin;
  PetscCheck(chi >= 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Water-DP repulsion chi %g must be non-negative (0: the water's c0^2)", (double)chi);
  if (!RiftSettingFromScene_Private(p->rift, &c->userset, 1)) c->chi = chi;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftCouplingSetBrokenAsWall_Coupling(RiftPhysics p, PetscBool on)
{
  Coupling *c = (Coupling *)p->data;

  PetscFunctionBegin;
  if (!RiftSettingFromScene_Private(p->rift, &c->userset, 2)) c->dpwall = on;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftCouplingSetRepulsion - the scene's strength chi of the repulsion between water and broken rock
 * particles (DP; Monaghan 1994; docs/physics.md §5).
 *
 * The force per unit water mass is chi [(r0/r)^q1 - (r0/r)^q2] x/r^2 for r < r0: water entering a crack pushes the
 * pieces apart.  Without a call chi = 0, which means the water's c0^2.  The options override it.
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] chi  the strength (m^2/s^2), non-negative; 0: c0^2
 *
 * @par Options Database Keys
 * - `-rift_coupling_chi <the scene's, else 0>` - overrides chi
 * - `-rift_coupling_r0 <1>` - the range r0 in units of dp
 * - `-rift_coupling_q1 <12>`, `-rift_coupling_q2 <4>` - the exponents, q1 > q2 > 0
 *
 * @par Level
 * advanced
 *
 * @see RiftCouplingSetBrokenAsWall(), RIFTPHYSICSCOUPLING
 */
PetscErrorCode RiftCouplingSetRepulsion(Rift rift, PetscReal chi)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSCOUPLING, "RiftCouplingSetRepulsion", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftCouplingSetRepulsion_C", (RiftPhysics, PetscReal), (p, chi));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftCouplingSetBrokenAsWall - whether broken particles (DP) meet the water as moving Adami walls, like
 * intact rock, instead of by Monaghan's repulsion (docs/physics.md §5).
 *
 * The repulsion switches on the step a particle breaks, and water that the wall law let sit at 0.3 dp of it is then
 * thrown off at thousands of m/s (the karst tunnel blew up so); with the wall law nothing changes for the water when
 * the rock breaks.  Default false (the tunnel scene sets true).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] on   PETSC_TRUE: broken particles are walls for the water
 *
 * @par Options Database Keys
 * - `-rift_coupling_broken_wall <the scene's, else false>` - overrides it
 *
 * @par Level
 * advanced
 *
 * @see RiftCouplingSetRepulsion(), RIFTPHYSICSCOUPLING
 */
PetscErrorCode RiftCouplingSetBrokenAsWall(Rift rift, PetscBool on)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSCOUPLING, "RiftCouplingSetBrokenAsWall", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftCouplingSetBrokenAsWall_C", (RiftPhysics, PetscBool), (p, on));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptions_Coupling(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Coupling *c    = (Coupling *)p->data;
  Rift      rift = p->rift;
  MPI_Comm  comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift fluid-solid coupling options");
  char chihelp[160] = "Water-DP repulsion strength chi (m^2/s^2; 0: the water's c0^2)";
  { /* -help shows what 0 stands for; chi stays 0 until SetUp, so that -rift_water_c0 counts however the modules were added */
    RiftPhysics w;
    PetscReal   rho0, c0, alpha, beta;
    PetscCall(RiftGetPhysics(rift, RIFTPHYSICSWATER, &w));
    if (w) PetscCall(RiftWaterGetParameters_Private(w, &rho0, &c0, &alpha, &beta));
    if (w && c->chi == 0) PetscCall(PetscSNPrintf(chihelp, sizeof(chihelp), "Water-DP repulsion strength chi (m^2/s^2; 0: the water's c0^2, %g with its c0 so far)", (double)(c0 * c0)));
  }
  PetscCall(PetscOptionsReal("-rift_coupling_chi", chihelp, "RIFTPHYSICSCOUPLING", c->chi, &c->chi, NULL));
  PetscCall(PetscOptionsReal("-rift_coupling_r0", "Water-DP repulsion range r0 in units of dp", "RIFTPHYSICSCOUPLING", c->r0fac, &c->r0fac, NULL));
  PetscCall(PetscOptionsReal("-rift_coupling_q1", "Water-DP repulsion exponent q1", "RIFTPHYSICSCOUPLING", c->q1, &c->q1, NULL));
  PetscCall(PetscOptionsReal("-rift_coupling_q2", "Water-DP repulsion exponent q2 (< q1)", "RIFTPHYSICSCOUPLING", c->q2, &c->q2, NULL));
  PetscCall(PetscOptionsBool("-rift_coupling_wall_acceleration", "Extrapolate the wall pressure with g - a_i, a_i the rock particle's acceleration of the previous step (false: g)", "RIFTPHYSICSCOUPLING", c->wallacc, &c->wallacc, NULL));
  PetscCall(PetscOptionsBool("-rift_coupling_broken_wall", "Broken particles are moving walls for the water like intact rock (no repulsion; no change of law when a particle breaks)", "RiftCouplingSetBrokenAsWall", c->dpwall, &c->dpwall, NULL));
  PetscCall(PetscOptionsBool("-rift_coupling_clamp", "Clamp the pressures of the water-rock pair force at zero (water never pulls on rock)", "RIFTPHYSICSCOUPLING", c->clamp, &c->clamp, NULL));
  PetscOptionsHeadEnd();
  PetscCheck(c->chi >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_coupling_chi %g must be non-negative (0: the water's c0^2)", (double)c->chi);
  const PetscReal rcp = rift->kernel.f.support * RiftPairH(rift, RIFT_PHASE_WATER, RIFT_PHASE_ROCK);
  PetscCheck(c->r0fac > 0 && c->r0fac * rift->dp <= rcp, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_coupling_r0 %g must be positive and within the water-rock kernel support (%g dp)", (double)c->r0fac, (double)(rcp / rift->dp));
  PetscCheck(c->q1 > c->q2 && c->q2 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_coupling_q1 %g must exceed -rift_coupling_q2 %g > 0", (double)c->q1, (double)c->q2);
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUp_Coupling(RiftPhysics p)
{
  Coupling *c    = (Coupling *)p->data;
  Rift      rift = p->rift;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysics(rift, RIFTPHYSICSWATER, &c->water));
  PetscCheck(c->water, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "The coupling module joins water and rock: the scene must add the water module");
  PetscCall(RiftRockGetData_Private(rift, &c->rock));
  PetscCall(RiftWaterGetParameters_Private(c->water, &c->rho0, &c->c0, &c->alpha, &c->beta));
  if (c->chi == 0) c->chi = c->c0 * c->c0;
  PetscCall(RiftFieldRegister(rift, "fluidpressure", 1, RIFT_FIELD_WRITTEN, &c->aux_pf));
  rift->pairs[RIFT_PHASE_WATER][RIFT_PHASE_ROCK] = PETSC_TRUE;
  rift->pairs[RIFT_PHASE_ROCK][RIFT_PHASE_WATER] = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* the wall pressure of the rock particles next to water (owned), then to their ghosts */
template <int D, class K>
static PetscErrorCode Prepare2_Coupling_Loop(Rift rift, Coupling *c)
{
  const PetscInt   nl = rift->nlocal, nall = nl + rift->nghost, HS = RIFT_HOT(D), HVL = RIFT_HOT_VOL(D);
  const PetscReal *hot  = rift->st->hot.data();
  const PetscInt  *perm = rift->st->perm.data(), *bkey = c->rock->bkey.data();
  PetscReal       *Pf = RiftFieldArray(rift, c->aux_pf);

  PetscFunctionBegin;
  c->wall.resize((size_t)nall * 2); /* read only for rock next to water (the lists are symmetric) */
  std::fill(Pf, Pf + nl, 0.0);
  for (const PetscInt i : rift->st->nb.wet) { /* owned rock with water in its list */
    if (bkey[i] < (c->dpwall ? -1 : 0)) continue; /* intact rock (and broken with dpwall) */
    const PetscReal *yi = hot + i * HS;
    PetscReal        sw, sp;
    RiftAdamiSums<D, K>(rift, RiftPairH(rift, RIFT_PHASE_WATER, RIFT_PHASE_ROCK), hot, i, c->wallacc ? RiftFieldArray(rift, c->rock->fid_acc) + (size_t)perm[i] * D : NULL, &sw, &sp, NULL);
    PetscReal P = sw > 0 ? sp / sw : 0.0, rf;
    if (c->clamp) P = PetscMax(P, 0.0);
    PetscCall(RiftWaterDensityFromPressure(c->water, P, &rf));
    Pf[perm[i]]        = P;
    c->wall[2 * i]     = sw > 0 ? P / (rf * rf) : 0.0;
    c->wall[2 * i + 1] = rf * yi[HVL]; /* m_i^f = rho_i^f V_i */
  }
  PetscCall(RiftGhostsUpdatePacked(rift, c->wall.data(), 2, 0, 2));
  PetscFunctionReturn(0);
}

static PetscErrorCode Prepare2_Coupling(RiftPhysics p)
{
  PetscFunctionBegin;
  RIFT_DISPATCH(p->rift, Prepare2_Coupling_Loop, p->rift, (Coupling *)p->data);
  PetscFunctionReturn(0);
}

/* one water-rock pair seen from the water particle a and the rock particle i (x = x_a - x_i,
   v = v_a - v_i): the acceleration of a into acc and its density rate; both owners evaluate the
   same expression, so the pair forces are equal and opposite */
template <int D, class K>
static inline void PairForce(const Coupling *c, const PetscReal *ya, const PetscReal *yi, PetscInt bi, const PetscReal *wi, PetscReal h, PetscReal ih, PetscReal f1, PetscReal rc2, PetscReal r0, PetscReal acc[D], PetscReal *drho)
{
  const PetscInt HV = RIFT_HOT_V(D), HR = RIFT_HOT_RHO(D), HP = RIFT_HOT_P(D), HVL = RIFT_HOT_VOL(D);
  PetscReal      dx[D], r2 = 0, vdx = 0;
  for (PetscInt d = 0; d < D; d++) {
    dx[d] = ya[d] - yi[d];
    r2 += dx[d] * dx[d];
    vdx += (ya[HV + d] - yi[HV + d]) * dx[d];
  }
  for (PetscInt d = 0; d < D; d++) acc[d] = 0;
  *drho = 0;
  if (r2 <= 0) return;
  if (bi >= 0 || (c->dpwall && bi == -1)) { /* intact rock (and broken with dpwall): a moving wall with P_i^f, rho_i^f = m_i^f / V_i */
    if (r2 >= rc2) return;
    const PetscReal r = std::sqrt(r2), dWr = K::dW(r * ih) * f1 / r, mf = wi[1], rfl = mf / yi[HVL];
    const PetscReal mu   = h * PetscMin(vdx, 0.0) / (r2 + 0.01 * h * h);
    const PetscReal pi   = 2.0 * (-c->alpha * c->c0 * mu + c->beta * mu * mu) / (ya[HR] + rfl);
    const PetscReal Pa   = c->clamp ? PetscMax(ya[HP], 0.0) : ya[HP]; /* with the clamp, water never pulls on rock */
    const PetscReal coef = mf * (Pa + wi[0] + pi) * dWr;
    for (PetscInt d = 0; d < D; d++) acc[d] = -coef * dx[d];
    *drho = mf * vdx * dWr;
  } else if (r2 < r0 * r0) { /* broken particle: Monaghan's repulsion, per unit water mass */
    const PetscReal q = r0 / std::sqrt(r2), f = c->chi * (std::pow(q, c->q1) - std::pow(q, c->q2)) / r2;
    for (PetscInt d = 0; d < D; d++) acc[d] = f * dx[d];
  }
}

template <int D, class K>
static PetscErrorCode RHS_Coupling_Loop(Rift rift, Coupling *c)
{
  const PetscInt   bs = rift->bs, vo = rift->voff, ro = rift->rhooff, NP = RIFT_NUM_PHASES, HS = RIFT_HOT(D), HM = RIFT_HOT_M(D);
  const PetscReal *hot = rift->st->hot.data(), *WL = c->wall.data();
  const PetscInt  *perm = rift->st->perm.data(), *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data(), *hph = rift->st->hph.data(), *bkey = c->rock->bkey.data();
  PetscReal       *F = rift->F;
  const PetscReal  h = RiftPairH(rift, RIFT_PHASE_WATER, RIFT_PHASE_ROCK), ih = 1.0 / h, f1 = 1.0 / std::pow(h, (PetscReal)D + 1), r0 = c->r0fac * rift->dp, rcp = rift->kernel.f.support * h, rc2 = rcp * rcp;

  PetscFunctionBegin;
  for (PetscInt pass = 0; pass < 2; pass++)
  for (const PetscInt a : pass ? rift->st->nb.wet : rift->st->nb.owned[RIFT_PHASE_WATER]) { /* the water, then the rock next to it */
    const PetscInt i = perm[a];
    if (hph[a] == RIFT_PHASE_WATER) { /* water a over its rock neighbours b */
      PetscReal acc[D], drho = 0;
      for (PetscInt d = 0; d < D; d++) acc[d] = 0;
      for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++) {
        const PetscInt b = nbr[k];
        PetscReal      pa[D], pr;
        PairForce<D, K>(c, hot + a * HS, hot + b * HS, bkey[b], WL + 2 * b, h, ih, f1, rc2, r0, pa, &pr);
        for (PetscInt d = 0; d < D; d++) acc[d] += pa[d];
        drho += pr;
      }
      PetscReal *fa = F + (size_t)i * bs;
      for (PetscInt d = 0; d < D; d++) fa[vo + d] += acc[d];
      fa[ro] += drho;
    } else if (hph[a] == RIFT_PHASE_ROCK) { /* rock a over its water neighbours b: minus the force on b */
      PetscReal force[D];
      for (PetscInt d = 0; d < D; d++) force[d] = 0;
      for (PetscInt k = off[a * NP + RIFT_PHASE_WATER]; k < off[a * NP + RIFT_PHASE_WATER + 1]; k++) {
        const PetscInt b = nbr[k];
        PetscReal      pa[D], pr;
        PairForce<D, K>(c, hot + b * HS, hot + a * HS, bkey[a], WL + 2 * a, h, ih, f1, rc2, r0, pa, &pr);
        for (PetscInt d = 0; d < D; d++) force[d] -= hot[b * HS + HM] * pa[d];
      }
      PetscReal *fi = F + (size_t)i * bs;
      for (PetscInt d = 0; d < D; d++) fi[vo + d] += force[d] / hot[a * HS + HM];
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode RHS_Coupling(RiftPhysics p)
{
  PetscFunctionBegin;
  if (((Coupling *)p->data)->held) PetscFunctionReturn(0); /* the held pre-stage: no load either way */
  RIFT_DISPATCH(p->rift, RHS_Coupling_Loop, p->rift, (Coupling *)p->data);
  PetscFunctionReturn(0);
}

/* the relaxation pre-stage (docs/starts.md): with the water held, neither side loads the other until t0 */
static PetscErrorCode PreStage_Coupling(RiftPhysics p, PetscBool on, PetscReal c)
{
  PetscFunctionBegin;
  ((Coupling *)p->data)->held = (PetscBool)(on && p->rift->relax.hold_water);
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Coupling(RiftPhysics p, PetscViewer viewer)
{
  Coupling *c = (Coupling *)p->data;

  PetscFunctionBegin;
  if (c->dpwall) PetscCall(PetscViewerASCIIPrintf(viewer, "coupling: intact and broken rock are Adami walls for the water (pressure %s%s)\n", c->clamp ? "clamped at 0" : "unclamped", c->wallacc ? ", with the wall acceleration" : ""));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "coupling: intact rock is an Adami wall for the water (pressure %s%s); water-DP repulsion chi %g, r0 %g dp, q1 %g, q2 %g\n", c->clamp ? "clamped at 0" : "unclamped", c->wallacc ? ", with the wall acceleration" : "", (double)c->chi, (double)c->r0fac, (double)c->q1, (double)c->q2));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_Coupling(RiftPhysics p)
{
  PetscFunctionBegin;
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftCouplingSetRepulsion_C", NULL));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftCouplingSetBrokenAsWall_C", NULL));
  delete (Coupling *)p->data;
  PetscFunctionReturn(0);
}

/**
 * @def RIFTPHYSICSCOUPLING
 * @brief RIFTPHYSICSCOUPLING - "coupling": fluid-solid coupling of water and rock in one SPH framework
 * (docs/physics.md §5), added by RiftAddPhysics() with the second of water and rock.
 *
 * Intact rock next to water is a moving, deformable Adami wall: each rock particle takes the pressure extrapolated from
 * its water neighbours (with g - a, a the rock's acceleration of the previous step) and the water's equation of state
 * gives it a fluid density and mass; the water's continuity equation sees the rock's velocity.  Water and broken
 * particles (DP) meet by Monaghan's repulsion (RiftCouplingSetRepulsion()), or as walls like intact rock
 * (RiftCouplingSetBrokenAsWall()).  It adds the field "fluidpressure".  In a pre-stage with held water it couples
 * nothing.
 *
 * @par Options Database Keys
 * - `-rift_coupling_chi <the scene's, else 0>` - water-DP repulsion strength (m^2/s^2; 0: c0^2)
 * - `-rift_coupling_r0 <1>` - its range r0 in units of dp
 * - `-rift_coupling_q1 <12>`, `-rift_coupling_q2 <4>` - its exponents, q1 > q2 > 0
 * - `-rift_coupling_wall_acceleration <true>` - extrapolate the wall pressure with g - a (false: g)
 * - `-rift_coupling_broken_wall <the scene's, else false>` - broken particles are walls for the water
 * - `-rift_coupling_clamp <true>` - clamp the pressures of the water-rock pair force at zero
 *
 * @par Level
 * intermediate
 *
 * @see RiftCouplingSetRepulsion(), RiftCouplingSetBrokenAsWall(), RIFTPHYSICSWATER, RIFTPHYSICSROCK
 */
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Coupling(RiftPhysics p)
{
  Coupling *c = new Coupling();

  PetscFunctionBegin;
  c->chi                 = 0;
  c->r0fac               = 1.0;
  c->q1                  = 12;
  c->q2                  = 4;
  c->clamp               = PETSC_TRUE;
  c->wallacc             = PETSC_TRUE;
  c->dpwall              = PETSC_FALSE;
  c->aux_pf              = -1;
  p->data                = c;
  /* after the water and its walls (it reads the water's density rates and pressures) and after contact; before the
     rock's prescribed-motion pass (the rock declares that) */
  for (RiftPhysicsType before : {RIFTPHYSICSGRAVITY, RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSCONTACT}) PetscCall(RiftPhysicsSetRunAfter(p, before));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftCouplingSetRepulsion_C", RiftCouplingSetRepulsion_Coupling));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftCouplingSetBrokenAsWall_C", RiftCouplingSetBrokenAsWall_Coupling));
  p->ops->setfromoptions = SetFromOptions_Coupling;
  p->ops->setup          = SetUp_Coupling;
  p->ops->prepare2       = Prepare2_Coupling;
  p->ops->rhs            = RHS_Coupling;
  p->ops->view           = View_Coupling;
  p->ops->prestage       = PreStage_Coupling;
  p->ops->destroy        = Destroy_Coupling;
  PetscFunctionReturn(0);
}
