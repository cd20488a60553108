/* Elastic-brittle SPH rock (docs/physics.md §2): EOS P = K (rho/rho0 - 1), Jaumann rate of the
   deviatoric stress with the out-of-plane component kept, Monaghan artificial viscosity, the
   artificial stress of Monaghan (2000) / Gray, Monaghan & Swift (2001), and Mohr-Coulomb failure
   with a tension cut-off that breaks every kernel bond of the failed particle ("kernel broken").

   Kernel bonds psi_ij = 1 iff both particles are intact, belong to the same body, the pair does
   not cross a pre-cut (RiftRockAddCut, a fixed segment) and no broken rock lies between them
   (visibility, -rift_rock_visibility: a crack one particle wide cuts the bonds across it even where
   the support reaches over it; RiftRockHidden), so the bond state follows from per-particle data
   (damage, body) that migrate and restart with the particles and from the positions: nothing is
   keyed by local index.  One predicate, RiftRockBonded (rockimpl.h), decides it for every loop.
   Broken particles (DP) keep no stress; the contact module moves them.  Particles of a motion
   group g > 0 keep their velocity (fixed rock, platens) and carry stress; the force the rest
   exerts on them is the group's reaction. */
#include "rockimpl.h"
#include <Eigen/Dense>
#include <cmath>
#include <type_traits>
#include <rift/private/riftsimd.h>

const char *const RiftRockContinuities[] = {"kernel", "corrected", "RiftRockContinuity", "RIFT_ROCK_CONTINUITY_", NULL};
const char *const RiftRockCorrections[] = {"none", "velocity", "full", "RiftRockCorrection", "RIFT_ROCK_CORRECTION_", NULL};

static PetscErrorCode RockMaterialCheck(MPI_Comm comm, const RiftRockMaterial *m)
{
  PetscFunctionBegin;
  PetscCheck(m->rho0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Rock density %g must be positive (-rift_rock_rho0, kg/m^3)", (double)m->rho0);
  PetscCheck(m->E > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Young's modulus %g must be positive (-rift_rock_E, Pa)", (double)m->E);
  PetscCheck(m->nu > -1 && m->nu < 0.5, comm, PETSC_ERR_ARG_OUTOFRANGE, "Poisson's ratio %g must lie in (-1, 0.5) (-rift_rock_nu)", (double)m->nu);
  PetscCheck(m->cohesion >= 0 && m->tensile >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Cohesion %g and tensile strength %g must be non-negative (-rift_rock_cohesion, -rift_rock_tensile, Pa)", (double)m->cohesion, (double)m->tensile);
  PetscCheck(m->friction >= 0 && m->friction < 90, comm, PETSC_ERR_ARG_OUTOFRANGE, "Friction angle %g must lie in [0, 90) degrees (-rift_rock_friction)", (double)m->friction);
  PetscCheck(m->strength_reduction > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Strength-reduction factor %g must be positive (-rift_rock_strength_reduction)", (double)m->strength_reduction);
  PetscFunctionReturn(0);
}

/* the fields of RiftRockMaterial (include/rift.h) */
/** @var RiftRockMaterial::rho0
 *  density (kg/m^3; -rift_rock_rho0) */
/** @var RiftRockMaterial::E
 *  Young's modulus (Pa; -rift_rock_E) */
/** @var RiftRockMaterial::nu
 *  Poisson's ratio (-rift_rock_nu) */
/** @var RiftRockMaterial::cohesion
 *  cohesion c of the Mohr-Coulomb criterion (Pa; -rift_rock_cohesion) */
/** @var RiftRockMaterial::tensile
 *  tensile strength R_t of the tension cut-off (Pa; -rift_rock_tensile) */
/** @var RiftRockMaterial::friction
 *  internal friction angle phi (degrees; -rift_rock_friction) */

/**
 * @brief RiftRockSetMaterial - the scene's rock material (docs/physics.md §2): density, elasticity and the strengths of
 * the Mohr-Coulomb criterion with tension cut-off.
 *
 * The -rift_rock_* options, read by the rock module in RiftSetUp(), override each field; without a call the module
 * uses rho0 2650 kg/m^3, E 6 GPa, nu 0.2, c 10 MPa, R_t 3 MPa, phi 35 degrees, K 1.  The values are checked here:
 * rho0, E, K positive, nu in (-1, 0.5), c and R_t non-negative, phi in [0, 90); with failure on (RiftRockSetFailure())
 * c and R_t must be positive.
 *
 * @par Logically collective
 * every rank passes the same material.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] m    the material (copied)
 *
 * @par Options Database Keys
 * - `-rift_rock_rho0 <the scene's, else 2650>` - density (kg/m^3)
 * - `-rift_rock_E <the scene's, else 6e9>` - Young's modulus (Pa)
 * - `-rift_rock_nu <the scene's, else 0.2>` - Poisson's ratio
 * - `-rift_rock_cohesion <the scene's, else 1e7>` - cohesion c (Pa)
 * - `-rift_rock_tensile <the scene's, else 3e6>` - tensile strength R_t (Pa)
 * - `-rift_rock_friction <the scene's, else 35>` - internal friction angle phi (degrees)
 * - `-rift_rock_strength_reduction <the scene's, else 1>` - strength-reduction factor K (c/K, R_t/K)
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetMaterial(), RiftRockSetFailure(), RiftRockMaterial, RIFTPHYSICSROCK
 */
PetscErrorCode RiftRockSetMaterial(Rift rift, const RiftRockMaterial *m)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetMaterial", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockSetMaterial_C", (RiftPhysics, const RiftRockMaterial *), (p, m));
  PetscFunctionReturn(0);
}

/* the rock module's type-specific settings (composed on the module: RiftRockSetMaterial &c. reach them by type) */
enum { ROCK_SET_MAT = 1, ROCK_SET_FAILURE = 2, ROCK_SET_SLEEP = 4, ROCK_SET_VISC = 8, ROCK_SET_AS = 16, ROCK_SET_DAMPING = 32, ROCK_SET_SIGMA0 = 64 };

static PetscErrorCode RiftRockSetMaterial_Rock(RiftPhysics p, const RiftRockMaterial *m)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  PetscCall(RockMaterialCheck(PetscObjectComm((PetscObject)p), m));
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_MAT)) r->mat = *m;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockSetFailure_Rock(RiftPhysics p, PetscBool on)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_FAILURE)) r->failure = on;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockSetSleep_Rock(RiftPhysics p, PetscBool on)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_SLEEP)) r->sleep = on;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockSetViscosity_Rock(RiftPhysics p, PetscReal alpha, PetscReal beta)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  PetscCheck(alpha >= 0 && beta >= 0, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Artificial viscosity alpha %g and beta %g must be non-negative", (double)alpha, (double)beta);
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_VISC)) r->alpha = alpha, r->beta = beta;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockSetArtificialStress_Rock(RiftPhysics p, PetscReal eps)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  PetscCheck(eps >= 0 && eps < 1, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Artificial stress epsilon %g must lie in [0, 1)", (double)eps);
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_AS)) r->as_eps = eps;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockSetDamping_Rock(RiftPhysics p, PetscReal c)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  PetscCheck(c >= 0 && std::isfinite(c), PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "Rock damping %g must be finite and non-negative (1/s)", (double)c);
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_DAMPING)) r->damping = c;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockSetInitialStress_Rock(RiftPhysics p, PetscErrorCode (*fn)(const PetscReal[], PetscReal[], void *), void *ctx)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  if (!RiftSettingFromScene_Private(p->rift, &r->userset, ROCK_SET_SIGMA0)) r->sigma0 = fn, r->sigma0ctx = ctx;
  PetscFunctionReturn(0);
}

static PetscErrorCode RiftRockGetMaterial_Rock(RiftPhysics p, RiftRockMaterial *m)
{
  PetscFunctionBegin;
  *m = ((Rock *)p->data)->mat;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockSetFailure - failure and cracking of the rock on (the default) or off (elastic rock).
 *
 * With failure on, an intact free rock particle whose stress reaches the tension cut-off sigma1 >= R_t/K, or else the
 * Mohr-Coulomb criterion with c/K, breaks after the step (in tension or in shear): it drops its deviatoric stress and
 * every kernel bond, and moves by contact from then on (docs/physics.md §2).  Particles of a motion group g > 0 never
 * fail.
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] on   PETSC_TRUE: failure on
 *
 * @par Options Database Keys
 * - `-rift_rock_failure <the scene's, else true>` - overrides it
 * - `-rift_relax_failure <false>` - failure in the relaxation pre-stage (RiftSetRelaxationFailure())
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockSetMaterial(), RiftRockGetCrackCounts(), RiftRockGetDamage(), RiftRockGetFailureIndex()
 */
PetscErrorCode RiftRockSetFailure(Rift rift, PetscBool on)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetFailure", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockSetFailure_C", (RiftPhysics, PetscBool), (p, on));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockSetSleep - whether far-field rock may sleep (docs/performance.md).
 *
 * Intact rock far from water, cracks, free surfaces and moving rock, and quiet for a while, is not integrated (it
 * keeps its stress and is a fixed neighbour) and wakes as soon as activity comes near.  Off by default.
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift
 * @param[in] on   PETSC_TRUE to let rock sleep
 *
 * @par Options Database Keys
 * - `-rift_rock_sleep <the scene's, else false>` - overrides on
 * - `-rift_rock_sleep_stress <0.01>` - quiet below v = f R_t/(rho0 c), f in (0, 1)
 * - `-rift_rock_sleep_distance <12>` - asleep only beyond this distance from activity, in dp (at least 4)
 * - `-rift_rock_sleep_interval <5>` - steps between decisions
 * - `-rift_rock_sleep_quiet <4>` - quiet decisions in a row before sleeping
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetSleepCount(), RiftRockSetMaterial()
 */
PetscErrorCode RiftRockSetSleep(Rift rift, PetscBool on)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetSleep", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockSetSleep_C", (RiftPhysics, PetscBool), (p, on));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockSetViscosity - the scene's artificial viscosity of the rock (Monaghan: alpha, beta).
 *
 * Without a call the rock module uses alpha = beta = 1.  The options override it.
 *
 * @par Logically collective
 * every rank passes the same values.
 *
 * @param[in] rift  the Rift, in the scene
 * @param[in] alpha the linear coefficient, non-negative
 * @param[in] beta  the quadratic coefficient, non-negative
 *
 * @par Options Database Keys
 * - `-rift_rock_alpha <the scene's, else 1>` - overrides alpha
 * - `-rift_rock_beta <the scene's, else 1>` - overrides beta
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockSetArtificialStress(), RiftRockSetDamping()
 */
PetscErrorCode RiftRockSetViscosity(Rift rift, PetscReal alpha, PetscReal beta)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetViscosity", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockSetViscosity_C", (RiftPhysics, PetscReal, PetscReal), (p, alpha, beta));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockSetArtificialStress - the scene's epsilon of the artificial stress (Monaghan 2000; Gray, Monaghan &
 * Swift 2001) against the tensile instability of SPH solids (docs/physics.md §2).
 *
 * Without a call epsilon is 0.3; 0 switches it off (the validation scenes that measure a stress field do, as it
 * biases loaded stress fields).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] eps  epsilon, in [0, 1)
 *
 * @par Options Database Keys
 * - `-rift_rock_artificial_stress <the scene's, else 0.3>` - overrides eps
 * - `-rift_rock_artificial_stress_exponent <4>` - the exponent n, positive
 *
 * @par Level
 * advanced
 *
 * @see RiftRockSetViscosity()
 */
PetscErrorCode RiftRockSetArtificialStress(Rift rift, PetscReal eps)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetArtificialStress", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockSetArtificialStress_C", (RiftPhysics, PetscReal), (p, eps));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockAddCut - a pre-existing crack of zero aperture from x0 to x1 (2D: a flaw, a slit): no kernel bond
 * crosses it, contact acts across it instead.
 *
 * With pressure p > 0 its faces carry a uniform pressure, as of a fluid at p filling it: each free rock particle
 * within dp of the segment (the first row on each side) is pushed away from it by p dp (per unit thickness).  Call it
 * in the scene, any number of times, before RiftSetUp() completes.
 *
 * @par Logically collective
 * every rank adds the same cuts.
 *
 * @param[in] rift     the Rift, in the scene (2D)
 * @param[in] x0       one end, 2 entries (m)
 * @param[in] x1       the other end, distinct from x0 (m)
 * @param[in] pressure the pressure on the faces (Pa), non-negative
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetCuts(), RIFTSCENESLIT
 */
PetscErrorCode RiftRockAddCut(Rift rift, const PetscReal x0[], const PetscReal x1[], PetscReal pressure)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscCheck(!rift->setupcalled, comm, PETSC_ERR_ORDER, "Add cuts before RiftSetUp() completes (in the scene)");
  PetscCheck(rift->dim != 3, comm, PETSC_ERR_SUP, "Pre-cuts are segments: 2D only");
  PetscCheck(pressure >= 0 && std::isfinite(pressure), comm, PETSC_ERR_ARG_OUTOFRANGE, "Cut pressure %g must be finite and non-negative (Pa)", (double)pressure);
  PetscCheck(std::isfinite(x0[0]) && std::isfinite(x0[1]) && std::isfinite(x1[0]) && std::isfinite(x1[1]) && (x0[0] != x1[0] || x0[1] != x1[1]), comm, PETSC_ERR_ARG_OUTOFRANGE, "A cut needs two distinct finite end points, not (%g, %g) and (%g, %g)", (double)x0[0], (double)x0[1], (double)x1[0], (double)x1[1]);
  for (PetscReal v : {x0[0], x0[1], x1[0], x1[1], pressure}) rift->st->cuts.push_back(v);
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetCuts - the pre-cuts of the scene (RiftRockAddCut()).
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] n    the number of cuts (or NULL)
 * @param[out] cuts 5 values per cut: x0, y0, x1, y1, pressure (owned by the Rift) (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockAddCut()
 */
PetscErrorCode RiftRockGetCuts(Rift rift, PetscInt *n, const PetscReal **cuts)
{
  PetscFunctionBegin;
  if (n) *n = (PetscInt)(rift->st->cuts.size() / 5);
  if (cuts) *cuts = rift->st->cuts.data();
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockSetDamping - the scene's mass-proportional damping of free rock, a -= c v: dynamic relaxation to a
 * static state (the slit scene).
 *
 * Without a call c = 0.  The relaxation pre-stage applies its own damping while it runs (RiftSetRelaxation()).
 *
 * @par Logically collective
 * every rank passes the same value.
 *
 * @param[in] rift the Rift, in the scene
 * @param[in] c    the damping (1/s), non-negative
 *
 * @par Options Database Keys
 * - `-rift_rock_damping <the scene's, else 0>` - overrides c
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetRelaxation(), RiftRockSetViscosity()
 */
PetscErrorCode RiftRockSetDamping(Rift rift, PetscReal c)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetDamping", PETSC_TRUE, &p));
  PetscUseMethod(p, "RiftRockSetDamping_C", (RiftPhysics, PetscReal), (p, c));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockSetInitialStress - the initial stress of the rock particles as a function of position, e.g.
 * geostatic (the tunnel scene).
 *
 * RiftSetUp() calls fn for every rock particle: the pressure P = -tr(sigma)/3 (with sigma_zz in 2D) sets its density,
 * rho0 (1 + P/K), and sigma + P I its deviatoric stress.  Without it the rock starts from the staged pressure p0
 * (RiftAddParticles()) and no deviatoric stress.  The Rift does not free ctx.
 *
 * @par Logically collective
 * every rank passes the same function.
 *
 * @param[in] rift the Rift, before RiftSetUp() completes (in the scene)
 * @param[in] fn   fn(x, sigma, ctx) sets sigma (Pa, tension positive; 2D xx, yy, xy, zz; 3D xx, yy, zz, xy, xz, yz)
 *                 at the position x
 * @param[in] ctx  its context
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see RiftRockGetStress(), RIFTSCENETUNNEL
 */
PetscErrorCode RiftRockSetInitialStress(Rift rift, PetscErrorCode (*fn)(const PetscReal[], PetscReal[], void *), void *ctx)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockSetInitialStress", PETSC_TRUE, &p)); /* before RiftSetUp() */
  PetscUseMethod(p, "RiftRockSetInitialStress_C", (RiftPhysics, PetscErrorCode(*)(const PetscReal[], PetscReal[], void *), void *), (p, fn, ctx));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetMaterial - the rock material the run uses.
 *
 * After RiftSetUp() that is the material in effect.  Before it completes (in a scene that sizes its loading from the
 * material) it is the scene's material (RiftRockSetMaterial(); zeros before any call) with the -rift_rock_* options
 * applied, as the rock module will apply them.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[out] m    the material
 *
 * @par Options Database Keys
 * - `-rift_rock_rho0`, `-rift_rock_E`, `-rift_rock_nu`, `-rift_rock_cohesion`, `-rift_rock_tensile`,
 *   `-rift_rock_friction`, `-rift_rock_strength_reduction` - see RiftRockSetMaterial()
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockSetMaterial()
 */
PetscErrorCode RiftRockGetMaterial(Rift rift, RiftRockMaterial *m)
{
  const char *pre = ((PetscObject)rift)->prefix;

  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysicsOf_Private(rift, RIFTPHYSICSROCK, "RiftRockGetMaterial", PETSC_FALSE, &p));
  PetscUseMethod(p, "RiftRockGetMaterial_C", (RiftPhysics, RiftRockMaterial *), (p, m));
  if (rift->setupcalled) PetscFunctionReturn(0);
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_rho0", &m->rho0, NULL));
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_E", &m->E, NULL));
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_nu", &m->nu, NULL));
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_cohesion", &m->cohesion, NULL));
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_tensile", &m->tensile, NULL));
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_friction", &m->friction, NULL));
  PetscCall(PetscOptionsGetReal(NULL, pre, "-rift_rock_strength_reduction", &m->strength_reduction, NULL));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptions_Rock(RiftPhysics p, PetscOptionItems *PetscOptionsObject)
{
  Rock            *r    = (Rock *)p->data;
  Rift             rift = p->rift;
  RiftRockMaterial *m   = &r->mat;
  PetscBool        visset = PETSC_FALSE;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Rift rock (elastic-brittle SPH) options");
  PetscCall(PetscOptionsReal("-rift_rock_rho0", "Rock density (kg/m^3)", "RiftRockSetMaterial", m->rho0, &m->rho0, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_E", "Young's modulus (Pa)", "RiftRockSetMaterial", m->E, &m->E, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_nu", "Poisson's ratio", "RiftRockSetMaterial", m->nu, &m->nu, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_cohesion", "Cohesion c (Pa)", "RiftRockSetMaterial", m->cohesion, &m->cohesion, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_tensile", "Tensile strength R_t (Pa)", "RiftRockSetMaterial", m->tensile, &m->tensile, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_friction", "Internal friction angle phi (degrees)", "RiftRockSetMaterial", m->friction, &m->friction, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_strength_reduction", "Strength-reduction factor K (c/K, R_t/K)", "RiftRockSetMaterial", m->strength_reduction, &m->strength_reduction, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_alpha", "Artificial viscosity alpha", "RIFTPHYSICSROCK", r->alpha, &r->alpha, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_beta", "Artificial viscosity beta", "RIFTPHYSICSROCK", r->beta, &r->beta, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_artificial_stress", "Artificial stress epsilon (0: off)", "RIFTPHYSICSROCK", r->as_eps, &r->as_eps, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_artificial_stress_exponent", "Artificial stress exponent n", "RIFTPHYSICSROCK", r->as_n, &r->as_n, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_artificial_stress_central", "Trial: the artificial stress's pair force projected on the pair direction, a central force with no torque (docs/rock.md, Angular momentum)", "RIFTPHYSICSROCK", r->as_central, &r->as_central, NULL));
  PetscCall(PetscOptionsEnum("-rift_rock_correction", "Kernel gradient correction: none, of the velocity gradient, or also of the stress divergence (full)", "RIFTPHYSICSROCK", RiftRockCorrections, (PetscEnum)r->corr, (PetscEnum *)&r->corr, NULL));
  PetscCall(PetscOptionsEnum("-rift_rock_continuity", "Trial: the density rate from the kernel sum (kernel) or as -rho tr L with L as -rift_rock_correction corrects it (corrected: with full, a symmetric operator; docs/bending.md, Stability)", "RIFTPHYSICSROCK", RiftRockContinuities, (PetscEnum)r->continuity, (PetscEnum *)&r->continuity, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_damping", "Mass-proportional damping c of free rock, a -= c v (1/s; dynamic relaxation)", "RiftRockSetDamping", r->damping, &r->damping, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_failure", "Mohr-Coulomb failure with tension cut-off (kernel-broken cracking)", "RIFTPHYSICSROCK", r->failure, &r->failure, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_visibility", "No kernel bond between intact particles with broken rock between them (a crack one particle wide; 2D)", "RIFTPHYSICSROCK", r->visibility, &r->visibility, &visset));
  PetscCall(PetscOptionsBool("-rift_rock_visibility_keep", "A bond hidden by broken rock stays broken when the broken particles move away (kernel broken for good; 0: judged afresh at every right-hand side)", "RIFTPHYSICSROCK", r->vis_keep, &r->vis_keep, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_scalar_loop", "The scalar pair loop instead of the vectorised one (the same sums in another order; for comparison)", "RIFTPHYSICSROCK", r->scalar, &r->scalar, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_mixed_precision", "Trial: float pair arithmetic on relative positions in the vectorised loop, double state (docs/performance.md: not adopted)", "RIFTPHYSICSROCK", r->mixed, &r->mixed, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_generic_simd", "The compiler-vectorised pair loop instead of the hand-written AVX2 one (for comparison)", "RIFTPHYSICSROCK", r->generic, &r->generic, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_clamp_mirror", "Mirror clamps: clamp particles near a face the scene declared enter the pair loop with the reversed velocity of their mirror image in the free rock (docs/bending.md, The mirror clamp)", "RiftRockAddClampFace", r->mirror, &r->mirror, NULL));
  PetscCall(PetscOptionsBool("-rift_rock_sleep", "Sleeping far-field rock: intact rock far from water, cracks, free surfaces and moving rock, quiet for a while, is not integrated", "RiftRockSetSleep", r->sleep, &r->sleep, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_sleep_stress", "Quiet below the speed of an elastic wave carrying this fraction of the tensile strength, v < f R_t/(rho0 c)", "RiftRockSetSleep", r->sleep_eps, &r->sleep_eps, NULL));
  PetscCall(PetscOptionsReal("-rift_rock_sleep_distance", "Asleep only beyond this distance from activity (in dp)", "RiftRockSetSleep", r->sleep_dist, &r->sleep_dist, NULL));
  PetscCall(PetscOptionsInt("-rift_rock_sleep_interval", "Steps between sleep decisions", "RiftRockSetSleep", r->sleep_every, &r->sleep_every, NULL));
  PetscCall(PetscOptionsInt("-rift_rock_sleep_quiet", "Decisions in a row without activity near before a particle sleeps", "RiftRockSetSleep", r->sleep_nquiet, &r->sleep_nquiet, NULL));
  PetscOptionsHeadEnd();
  PetscCall(RockMaterialCheck(PetscObjectComm((PetscObject)rift), m));
  PetscCheck(r->alpha >= 0 && r->beta >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_alpha %g and -rift_rock_beta %g must be non-negative", (double)r->alpha, (double)r->beta);
  PetscCheck(r->as_eps >= 0 && r->as_eps < 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_artificial_stress %g must lie in [0, 1) (0.3 is usual)", (double)r->as_eps);
  PetscCheck(r->damping >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_damping %g must be non-negative (1/s)", (double)r->damping);
  PetscCheck(r->as_n > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_artificial_stress_exponent %g must be positive (4 is usual)", (double)r->as_n);
  PetscCheck(r->sleep_eps > 0 && r->sleep_eps < 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_sleep_stress %g must lie in (0, 1): a fraction of the tensile strength", (double)r->sleep_eps);
  PetscCheck(r->sleep_dist >= 4, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_sleep_distance %g must be at least 4 (dp): activity must not reach a sleeping particle between two decisions", (double)r->sleep_dist);
  PetscCheck(r->sleep_every >= 1 && r->sleep_nquiet >= 1, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "-rift_rock_sleep_interval %" PetscInt_FMT " and -rift_rock_sleep_quiet %" PetscInt_FMT " must be at least 1", r->sleep_every, r->sleep_nquiet);
  PetscCheck(!(visset && r->visibility && rift->dim == 3), PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "-rift_rock_visibility tests segments against a crack row: 2D only (3D scenes run without it)");
  if (rift->dim == 3) r->visibility = PETSC_FALSE;
  r->K      = m->E / (3.0 * (1.0 - 2.0 * m->nu));
  r->G      = m->E / (2.0 * (1.0 + m->nu));
  if (r->failure)
    PetscCheck(m->tensile > 0 && m->cohesion > 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "With failure on, the tensile strength (%g) and cohesion (%g) must be positive, or every unstressed particle fails at once: set -rift_rock_tensile and -rift_rock_cohesion (Pa) or -rift_rock_failure 0", (double)m->tensile, (double)m->cohesion);
  r->c      = m->cohesion / m->strength_reduction;
  r->Rt     = m->tensile / m->strength_reduction;
  r->sinphi = std::sin(m->friction * M_PI / 180.0);
  r->cosphi = std::cos(m->friction * M_PI / 180.0);
  /* quiet below the particle speed of an elastic wave carrying the fraction eps of the tensile strength (of a
     strain of 1e-3 for rock without strength) */
  r->sleep_vtol = r->sleep_eps * (r->Rt > 0 ? r->Rt : 1e-3 * m->E) / (m->rho0 * std::sqrt((r->K + 4.0 * r->G / 3.0) / m->rho0));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUp_Rock(RiftPhysics p)
{
  Rock *r    = (Rock *)p->data;
  Rift  rift = p->rift;

  PetscFunctionBegin;
  r->ntau = rift->dim == 2 ? 4 : 6;
  r->ncut = (PetscInt)(rift->st->cuts.size() / 5);
  PetscCheck(!r->ncut || rift->dim == 2, PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "Pre-cuts are segments: 2D only");
  r->cutload = PETSC_FALSE;
  for (PetscInt k = 0; k < r->ncut; k++)
    if (rift->st->cuts[5 * k + 4] > 0) r->cutload = PETSC_TRUE;
  PetscCheck(rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK] > rift->dp, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "The rock's kernel support %g does not reach the nearest neighbour at dp = %g: raise -rift_h_over_dp (or -rift_h_over_dp_rock)", (double)(rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK]), (double)rift->dp);
  r->vis_rc = rift->kernel.f.support * rift->hph[RIFT_PHASE_ROCK], r->vis_dp = rift->dp; /* the rock's support radius */
  r->nvis = 0, r->vis_builds = -1, r->vis_broken = 0, r->nhidden = 0, r->vsight_of = -1, r->nsight = 0;
  r->ps_hid = -1, r->hid = NULL, r->vperm = NULL, r->vgid = NULL, r->hid_stamp = -1, r->nkept = 0;
  if (r->visibility && r->vis_keep) { /* kernels broken by a crack (Rock::hid): only where rock can be broken, by failure or from the start */
    PetscBool debris = PETSC_FALSE, any;
    for (const RiftStagedParticle &sp : rift->st->staged) debris = (PetscBool)(debris || (sp.phase == RIFT_PHASE_ROCK && sp.body == RIFT_BODY_DEBRIS));
    PetscCallMPI(MPI_Allreduce(&debris, &any, 1, MPIU_BOOL, MPI_LOR, PetscObjectComm((PetscObject)rift)));
    if (r->failure || any) PetscCall(RiftPairStoreRegister(rift, "rock_hidden", 1, &r->ps_hid));
  }
  PetscCall(RiftStateAddComponent(rift, "density", 1, &rift->rhooff));
  PetscCall(RiftStateAddComponent(rift, "stress", r->ntau, &r->off_tau)); /* deviatoric */
  /* history that travels and restarts with the particle; neighbours read the bond key from damage and body */
  PetscCall(RiftFieldRegister(rift, "damage", 2, RIFT_FIELD_KEPT | RIFT_FIELD_GHOSTED | RIFT_FIELD_WRITTEN, &r->fid_dmg)); /* mode, failure time */
  PetscCall(RiftFieldRegister(rift, "body", 2, RIFT_FIELD_KEPT | RIFT_FIELD_GHOSTED | RIFT_FIELD_WRITTEN, &r->fid_body));  /* body, motion group */
  PetscCall(RiftFieldSetComponents(rift, r->fid_dmg, "damage_mode,failure_time")); /* named scalars in ParaView */
  PetscCall(RiftFieldSetComponents(rift, r->fid_body, "body_id,motion_group"));
  r->fid_fi = -1;
  if (rift->outdir[0]) PetscCall(RiftFieldRegister(rift, "failure_index", 1, RIFT_FIELD_WRITTEN, &r->fid_fi)); /* with an output series (-rift_output_dir): filled by Output_Rock */
  {
    PetscInt id;
    PetscCall(RiftFieldFind(rift, "stress", &id));
    PetscCall(RiftFieldSetComponents(rift, id, rift->dim == 2 ? "deviatoric_stress_xx,deviatoric_stress_yy,deviatoric_stress_xy,deviatoric_stress_zz" : "deviatoric_stress_xx,deviatoric_stress_yy,deviatoric_stress_zz,deviatoric_stress_xy,deviatoric_stress_xz,deviatoric_stress_yz"));
  }
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSGRAVITY, &r->gravity)); /* the reaction is m (a - g) only with gravity */
  r->fid_B = -1;
  {
    PetscBool water;
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &water));
    r->fid_acc = -1;
    if (water) /* the coupling's moving wall feels the rock's acceleration (docs/physics.md §5): kept from the last step */
      PetscCall(RiftFieldRegister(rift, "acceleration", rift->dim, RIFT_FIELD_KEPT, &r->fid_acc));
  }
  r->fid_quiet = r->fid_asleep = -1;
  if (r->sleep) { /* decisions in a row without activity near (kept), and the core's "asleep" field */
    PetscCheck(rift->dim == 2, PetscObjectComm((PetscObject)rift), PETSC_ERR_SUP, "-rift_rock_sleep is built for 2D scenes; this one is %" PetscInt_FMT "D", rift->dim);
    PetscCall(RiftFieldRegister(rift, "quiet", 1, RIFT_FIELD_KEPT, &r->fid_quiet));
    PetscCall(RiftSleepEnable_Private(rift, &r->fid_asleep));
  }
  if (r->corr == RIFT_ROCK_CORRECTION_FULL) /* correction matrix of the stress divergence, from the last step */
    PetscCall(RiftFieldRegister(rift, "kernelcorrection", rift->dim * rift->dim, RIFT_FIELD_KEPT | RIFT_FIELD_GHOSTED, &r->fid_B));
  PetscCall(RockMirrorSetUp_Private(rift, r));
  rift->mobile[RIFT_PHASE_ROCK]                 = PETSC_TRUE;
  rift->phase_rho0[RIFT_PHASE_ROCK]             = r->mat.rho0;
  rift->pairs[RIFT_PHASE_ROCK][RIFT_PHASE_ROCK] = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* initial density from the staged pressure (P = K (rho/rho0 - 1)); body and group from RiftSetBody() */
static PetscErrorCode Initialize_Rock(RiftPhysics p)
{
  Rock      *r    = (Rock *)p->data;
  Rift       rift = p->rift;
  PetscReal *x;

  PetscFunctionBegin;
  PetscReal *dmg = RiftFieldArray(rift, r->fid_dmg), *body = RiftFieldArray(rift, r->fid_body);
  PetscReal *B = r->fid_B >= 0 ? RiftFieldArray(rift, r->fid_B) : NULL, *acc = r->fid_acc >= 0 ? RiftFieldArray(rift, r->fid_acc) : NULL;
  const PetscInt D = rift->dim;
  PetscCall(VecGetArray(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK) continue;
    const RiftStagedParticle *s  = &rift->st->staged[i];
    PetscReal                *xi = x + i * rift->bs;
    body[2 * i]     = (PetscReal)s->body;
    body[2 * i + 1] = (PetscReal)s->group;
    for (PetscInt c = 0; c < r->ntau; c++) xi[r->off_tau + c] = 0;
    PetscReal P = s->p0;
    if (r->sigma0) { /* sigma = -P I + tau, P = -tr(sigma)/3 (with sigma_zz in 2D) */
      PetscReal sig[6] = {0, 0, 0, 0, 0, 0};
      PetscCall((*r->sigma0)(s->x, sig, r->sigma0ctx));
      P = rift->dim == 2 ? -(sig[0] + sig[1] + sig[3]) / 3.0 : -(sig[0] + sig[1] + sig[2]) / 3.0;
      for (PetscInt c = 0; c < r->ntau; c++) {
        const PetscBool normal = (PetscBool)(rift->dim == 2 ? (c == 0 || c == 1 || c == 3) : c < 3); /* 2D: xx, yy, xy, zz */
        xi[r->off_tau + c]     = sig[c] + (normal ? P : 0.0);
      }
    }
    xi[rift->rhooff] = r->mat.rho0 * (1.0 + P / r->K);
    dmg[2 * i]     = s->body == RIFT_BODY_DEBRIS ? RIFT_ROCK_DEBRIS : RIFT_ROCK_INTACT;
    dmg[2 * i + 1] = -1;
    if (B)
      for (PetscInt d = 0; d < D; d++)
        for (PetscInt e = 0; e < D; e++) B[(size_t)i * D * D + d * D + e] = d == e;
    if (acc)
      for (PetscInt d = 0; d < D; d++) acc[(size_t)i * D + d] = 0;
  }
  PetscCall(VecRestoreArray(rift->X, &x));
  PetscCall(RockMirrorInitialize_Private(rift, r));
  PetscFunctionReturn(0);
}

/* symmetric tensors packed as 2D: xx, yy, xy; 3D: xx, yy, zz, xy, xz, yz */
template <int D>
static constexpr PetscInt RockSymIndex(PetscInt d, PetscInt e)
{
  return d == e ? d : (D == 2 ? 2 : (d + e == 1 ? 3 : (d + e == 2 ? 4 : 5)));
}

/* the artificial stress of the pair loops (their template argument AS) */
enum { RIFT_ROCK_AS_OFF, RIFT_ROCK_AS_TENSOR, RIFT_ROCK_AS_CENTRAL };

template <int D>
static inline void SymToMat(const PetscReal *s, PetscReal M[D][D])
{
  for (PetscInt d = 0; d < D; d++)
    for (PetscInt e = 0; e < D; e++) M[d][e] = s[RockSymIndex<D>(d, e)];
}

/* Artificial stress of one particle from its (in-plane) stress sig (packed): in the principal frame
   R'_a = -eps sig'_a / rho^2 for each tensile principal stress, rotated back (docs/physics.md §2). */
template <int D>
static inline void ArtificialStress(const PetscReal *sig, PetscReal irho2, PetscReal eps, PetscReal *R)
{
  if (D == 2) {
    const PetscReal a = 0.5 * (sig[0] + sig[1]), dd = 0.5 * (sig[0] - sig[1]), b = std::sqrt(dd * dd + sig[2] * sig[2]);
    const PetscReal s1 = a + b, s2 = a - b;
    const PetscReal r1 = s1 > 0 ? -eps * s1 * irho2 : 0.0, r2 = s2 > 0 ? -eps * s2 * irho2 : 0.0;
    const PetscReal C = b > 0 ? dd / b : 1.0, S = b > 0 ? sig[2] / b : 0.0; /* cos 2theta, sin 2theta */
    R[0] = 0.5 * (r1 * (1 + C) + r2 * (1 - C));
    R[1] = 0.5 * (r1 * (1 - C) + r2 * (1 + C));
    R[2] = 0.5 * (r1 - r2) * S;
  } else {
    PetscReal M[3][3];
    SymToMat<3>(sig, M);
    Eigen::Matrix3d A;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) A(i, j) = M[i][j];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(A);
    Eigen::Vector3d rv;
    for (int k = 0; k < 3; k++) rv(k) = es.eigenvalues()(k) > 0 ? -eps * es.eigenvalues()(k) * irho2 : 0.0;
    const Eigen::Matrix3d Rm = es.eigenvectors() * rv.asDiagonal() * es.eigenvectors().transpose();
    R[0] = Rm(0, 0), R[1] = Rm(1, 1), R[2] = Rm(2, 2), R[3] = Rm(0, 1), R[4] = Rm(0, 2), R[5] = Rm(1, 2);
  }
}

/* The rock's pressure from its density (docs/physics.md §2, linear EOS with the bulk modulus K) */
static inline PetscReal RockPressure(const Rock *r, PetscReal rho)
{
  return r->K * (rho / r->mat.rho0 - 1.0);
}

/* inverse of a D x D matrix; false when it is too close to singular (a particle with a cut-off
   support) and the identity should be kept: det(M) = 1 for a full support */
template <int D>
static inline bool InvertSmall(const PetscReal M[D][D], PetscReal Mi[D][D])
{
  if (D == 2) {
    const PetscReal det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    if (!(det > 0.05)) return false;
    Mi[0][0] = M[1][1] / det, Mi[1][1] = M[0][0] / det, Mi[0][1] = -M[0][1] / det, Mi[1][0] = -M[1][0] / det;
    return true;
  }
  Eigen::Matrix3d Me;
  for (int d = 0; d < 3; d++)
    for (int e = 0; e < 3; e++) Me(d, e) = M[d][e];
  if (!(Me.determinant() > 0.05)) return false;
  const Eigen::Matrix3d Mv = Me.inverse();
  for (int d = 0; d < 3; d++)
    for (int e = 0; e < 3; e++) Mi[d][e] = Mv(d, e);
  return true;
}

/* The pools of the visibility test (Rock::vstart, vpool; RiftRockHidden): for each owned intact rock particle the
   broken rock particles of its neighbour list.  Only where cracks are: nothing while no broken particle is owned or a
   ghost here, and made again only at a list build or when a particle broke (failure never heals, and the owned and
   ghost particles change only at a build, so the same count means the same broken set). */
static PetscErrorCode RockVisibilityPools(Rift rift, Rock *r)
{
  const PetscInt  NP = RIFT_NUM_PHASES, nall = rift->nlocal + rift->nghost;
  const PetscInt *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data(), *bkey = r->bkey.data();

  PetscFunctionBegin;
  r->vsight_of = -1; /* positions of a new right-hand side */
  if (!r->visibility || !r->nbroken) {
    r->nvis = 0, r->vis_builds = -1;
    PetscFunctionReturn(0);
  }
  if (r->vis_builds == rift->st->nb.nbuilds && r->vis_broken == r->nbroken) PetscFunctionReturn(0);
  r->vstart.assign(nall + 2, 0); /* + 1: the phantom particle (see RiftNeighborsBuild) has an empty pool */
  r->vpool.clear();
  r->nvis = 0;
  size_t longest = 0;
  for (PetscInt a = 0; a < nall; a++) {
    r->vstart[a] = (PetscInt)r->vpool.size();
    if (bkey[a] >= 0) /* intact rock (ghosts have empty lists) */
      for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++)
        if (bkey[nbr[k]] == -1) r->vpool.push_back(nbr[k]);
    const size_t n = r->vpool.size() - (size_t)r->vstart[a];
    r->nvis += n > 0;
    longest = std::max(longest, n);
  }
  r->vstart[nall] = r->vstart[nall + 1] = (PetscInt)r->vpool.size();
  r->vsight.resize(longest), r->vcand.resize(longest), r->vcd2.resize(longest);
  r->vis_builds = rift->st->nb.nbuilds;
  r->vis_broken = r->nbroken;
  PetscFunctionReturn(0);
}

/* per particle (owned + ghosts, packed order): sigma/rho^2 (times the correction matrix B of the
   state with the full correction), artificial stress, bond key, group.  Row of SR: SB (D x D), R (NS). */
template <int D>
static PetscErrorCode Prepare_Rock_D(Rift rift, Rock *r)
{
  const PetscInt   nl = rift->nlocal, nall = nl + rift->nghost, HS = RIFT_HOT(D), NS = D * (D + 1) / 2, bs = rift->bs, W = RIFT_ROCK_SRW(D);
  PetscReal       *hot  = rift->st->hot.data();
  const PetscInt  *perm = rift->st->perm.data(), *hph = rift->st->hph.data();
  const PetscReal *Y    = rift->Y, *dmg = RiftFieldArray(rift, r->fid_dmg), *body = RiftFieldArray(rift, r->fid_body);
  const PetscReal *Bf   = r->fid_B >= 0 ? RiftFieldArray(rift, r->fid_B) : NULL;

  PetscFunctionBegin;
  r->SR.resize((size_t)(nall + 1) * W);
  for (PetscInt c = 0; c < W; c++) r->SR[(size_t)nall * W + c] = 0; /* the phantom particle (see RiftNeighborsBuild) */
  r->bkey.resize(nall + 1);
  r->grp.resize(nall + 1);
  r->bkey[nall] = -3, r->grp[nall] = 0; /* the phantom particle: bonded to nothing */
  r->nbroken = 0;
  r->hid   = r->ps_hid >= 0 ? &rift->st->pairs[r->ps_hid] : NULL;
  r->vperm = perm, r->vgid = rift->st->gid.data();
  for (PetscInt k = 0; k < nall; k++) {
    PetscReal *sr = r->SR.data() + (size_t)k * W;
    if (hph[k] != RIFT_PHASE_ROCK) {
      r->bkey[k] = -2;
      r->grp[k]  = 0;
      continue;
    }
    const PetscInt   i = perm[k];
    const PetscReal *y = Y + (size_t)i * bs;
    r->grp[k]          = (PetscInt)body[2 * i + 1];
    if (dmg[2 * i] != RIFT_ROCK_INTACT) {
      r->bkey[k] = -1;
      r->nbroken++;
      for (PetscInt c = 0; c < W; c++) sr[c] = 0;
      continue;
    }
    r->bkey[k]          = (PetscInt)body[2 * i];
    const PetscReal rho = hot[k * HS + RIFT_HOT_RHO(D)], ir2 = 1.0 / (rho * rho);
    const PetscReal P   = RockPressure(r, rho);
    PetscReal       sig[6], S[D][D];
    for (PetscInt c = 0; c < NS; c++) sig[c] = y[r->off_tau + c] - (c < D ? P : 0.0);
    SymToMat<D>(sig, S);
    PetscReal B[D][D];
    for (PetscInt d = 0; d < D; d++)
      for (PetscInt e = 0; e < D; e++) B[d][e] = Bf ? Bf[(size_t)i * D * D + d * D + e] : (PetscReal)(d == e);
    for (PetscInt d = 0; d < D; d++)
      for (PetscInt e = 0; e < D; e++) {
        PetscReal sb = 0;
        for (PetscInt f = 0; f < D; f++) sb += S[d][f] * B[f][e];
        sr[d * D + e] = sb * ir2;
      }
    if (r->as_eps > 0) ArtificialStress<D>(sig, ir2, r->as_eps, sr + D * D);
    else
      for (PetscInt c = 0; c < NS; c++) sr[D * D + c] = 0;
  }
  PetscCall(RockVisibilityPools(rift, r));
  PetscFunctionReturn(0);
}

static PetscErrorCode Prepare_Rock(RiftPhysics p)
{
  PetscFunctionBegin;
  if (p->rift->dim == 2) PetscCall(Prepare_Rock_D<2>(p->rift, (Rock *)p->data));
  else PetscCall(Prepare_Rock_D<3>(p->rift, (Rock *)p->data));
  PetscFunctionReturn(0);
}

/* A sleeping particle in the pair loop: no sums; its correction matrix is kept as it is, and it still counts
   its sound speed in the step limit (it may wake at the next decision) */
static inline void RockSleeper(Rift rift, const Rock *r, PetscInt i, PetscReal c, PetscReal *Bnew, PetscReal *sigmax)
{
  const PetscInt DD = rift->dim * rift->dim;

  if (Bnew) {
    const PetscReal *B = RiftFieldArray(rift, r->fid_B) + (size_t)i * DD;
    for (PetscInt e = 0; e < DD; e++) Bnew[(size_t)i * DD + e] = B[e];
  }
  *sigmax = PetscMax(*sigmax, c);
}

/* -rift_rock_continuity corrected: drho/dt = -rho tr L with L as corrected, so that the pressure and the deviatoric
   stress come from one strain; with the full correction the stress divergence is its transpose and the
   linearised operator is symmetric.  With the kernel sum of the continuity equation it is not, and it has
   growing modes that the artificial viscosity holds down (docs/bending.md, Stability) */
template <int D>
static inline PetscReal RockCorrectedContinuity(PetscReal rho, const PetscReal L[D][D])
{
  PetscReal tr = 0;
  for (PetscInt d = 0; d < D; d++) tr += L[d][d];
  return -rho * tr;
}

/* Jaumann rate of the deviatoric stress tau from the velocity gradient L, added to ft (docs/physics.md §2; plane
   strain keeps tau_zz, with eps_dot_zz = 0) */
template <int D>
static inline PetscErrorCode JaumannRate(const PetscReal *tau, const PetscReal L[D][D], PetscReal G2, PetscReal *ft)
{
  PetscReal T[D][D], Ed[D][D], Om[D][D], tr = 0;

  PetscFunctionBegin;
  SymToMat<D>(tau, T);
  for (PetscInt d = 0; d < D; d++) {
    tr += L[d][d];
    for (PetscInt e = 0; e < D; e++) Ed[d][e] = 0.5 * (L[d][e] + L[e][d]), Om[d][e] = 0.5 * (L[d][e] - L[e][d]);
  }
  PetscReal dT[D][D];
  for (PetscInt d = 0; d < D; d++)
    for (PetscInt e = 0; e < D; e++) {
      PetscReal s = G2 * (Ed[d][e] - (d == e ? tr / 3.0 : 0.0));
      for (PetscInt f = 0; f < D; f++) s += T[d][f] * Om[e][f] + Om[d][f] * T[f][e];
      dT[d][e] = s;
    }
  if (D == 2) {
    ft[0] += dT[0][0], ft[1] += dT[1][1], ft[2] += dT[0][1];
    ft[3] += -G2 * tr / 3.0;
  } else {
    ft[0] += dT[0][0], ft[1] += dT[1][1], ft[2] += dT[D - 1][D - 1];
    ft[3] += dT[0][1], ft[4] += dT[0][D - 1], ft[5] += dT[1][D - 1];
  }
  PetscFunctionReturn(0);
}

/* One gather loop per owned intact rock particle a over its bonded neighbours b (docs/physics.md §2):
     drho_a/dt = sum_b m_b v_ab . grad W_ab
     dv_a/dt  += sum_b m_b (S_a + S_b - Pi_ab I + (R_a + R_b) f_ab^n) . grad W_ab,   S = sigma/rho^2
     L_a       = sum_b (m_b/rho_b) (v_b - v_a) (x) grad W_ab
     dtau/dt   = 2G (eps_dot - tr(eps_dot)/3 I) + tau Omega^T + Omega tau          (Jaumann)
   The order of the sum is the list order, so results do not depend on the rank layout.
   AS: the artificial stress, RIFT_ROCK_AS_OFF, _TENSOR (Monaghan's, (R_a + R_b) f^n . grad W) or _CENTRAL (its part
   along the pair, x^T (R_a + R_b) x f^n / r^2 x . grad W: no torque; docs/rock.md, Angular momentum) */
template <int D, class K, bool VCORR, int AS>
static PetscErrorCode RHS_Rock_Impl(Rift rift, Rock *r)
{
  const PetscInt   bs = rift->bs, vo = rift->voff, ro = rift->rhooff, nl = rift->nlocal, NP = RIFT_NUM_PHASES;
  const PetscInt   HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HR = RIFT_HOT_RHO(D), HM = RIFT_HOT_M(D), HVL = RIFT_HOT_VOL(D), WS = RIFT_ROCK_SRW(D);
  const PetscReal *hot = rift->st->hot.data(), *SR = r->SR.data(), *Y = rift->Y;
  const PetscInt  *perm = rift->st->perm.data(), *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data(), *bkey = r->bkey.data();
  const PetscReal *cuts = rift->st->cuts.data();
  const PetscInt   ncut = r->ncut;
  PetscReal       *F = rift->F;
  const PetscReal  h = rift->hph[RIFT_PHASE_ROCK], ih = 1.0 / h, rcr = rift->kernel.f.support * h, rc2 = rcr * rcr, eta2 = 0.01 * h * h;
  const PetscReal  f0 = 1.0 / std::pow(h, (PetscReal)D), f1 = f0 / h, G2 = 2.0 * r->G;
  const PetscReal  c = std::sqrt((r->K + 4.0 * r->G / 3.0) / r->mat.rho0), alpha = r->alpha, beta = r->beta;
  const PetscReal  iWdp = 1.0 / (K::W(rift->dp * ih) * f0), asn = r->as_n;
  const PetscBool  n4 = (PetscBool)(asn == 4.0);
  const bool       cc = r->continuity == RIFT_ROCK_CONTINUITY_CORRECTED;
  PetscReal        sigmax = 0, *Bnew = NULL;
  PetscLogDouble   npair = 0;

  PetscFunctionBegin;
  if (r->fid_B >= 0) { /* every owned rock particle's row is set below (identity where uncorrected) */
    r->Bnew.resize((size_t)nl * D * D);
    Bnew      = r->Bnew.data();
    r->Bfresh = PETSC_TRUE;
  }
  const PetscReal *asleep = r->fid_asleep >= 0 ? RiftFieldArray(rift, r->fid_asleep) : NULL;
  for (const PetscInt a : rift->st->nb.owned[RIFT_PHASE_ROCK]) {
    const PetscReal *ya = hot + a * HS;
    PetscReal        v2 = 0;
    for (PetscInt d = 0; d < D; d++) v2 += ya[HV + d] * ya[HV + d];
    if (asleep && asleep[perm[a]] != 0) {
      RockSleeper(rift, r, perm[a], c, Bnew, &sigmax);
      continue;
    }
    if (bkey[a] < 0) { /* broken: a rigid disc moved by contact and gravity only */
      sigmax = PetscMax(sigmax, std::sqrt(v2));
      if (Bnew)
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) Bnew[(size_t)perm[a] * D * D + d * D + e] = d == e;
      continue;
    }
    const PetscInt   kb = bkey[a];
    const bool       test = ncut || RiftRockSeesBroken(r, a); /* else bonded iff the keys are equal */
    const PetscReal *sa = SR + (size_t)a * WS, ra = ya[HR];
    PetscReal        Sa[D][D], Ra[D][D], acc[D], L[D][D], M[D][D], drho = 0;
    for (PetscInt d = 0; d < D; d++)
      for (PetscInt e = 0; e < D; e++) Sa[d][e] = sa[d * D + e];
    SymToMat<D>(sa + D * D, Ra);
    for (PetscInt d = 0; d < D; d++) {
      acc[d] = 0;
      for (PetscInt e = 0; e < D; e++) L[d][e] = M[d][e] = 0;
    }
    for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++) {
      const PetscInt b = nbr[k];
      if (bkey[b] != kb) continue; /* psi_ab = 0: broken bond or another body (contact's business) */
      const PetscReal *yb = hot + b * HS;
      PetscReal        dx[D], dv[D], r2 = 0, vdx = 0;
      for (PetscInt d = 0; d < D; d++) {
        dx[d] = ya[d] - yb[d];
        dv[d] = ya[HV + d] - yb[HV + d];
        r2 += dx[d] * dx[d];
        vdx += dv[d] * dx[d];
      }
      if (r2 >= rc2 || r2 <= 0) continue;
      if (test) {
        const RiftRockBondState bs_ab = RiftRockBond<D>(r, hot, cuts, a, b);
        if (bs_ab != RIFT_ROCK_BONDED) { /* psi_ab = 0 across a pre-cut or a crack */
          r->nhidden += bs_ab == RIFT_ROCK_HIDDEN || bs_ab == RIFT_ROCK_KEPT; /* hidden by broken rock */
          if (bs_ab == RIFT_ROCK_HIDDEN) r->hidnew.push_back({perm[a], rift->st->gid[perm[b]]});
          continue;
        }
      }
      npair++;
      const PetscReal rr = std::sqrt(r2), q = rr * ih, dWr = K::dW(q) * f1 / rr;
      const PetscReal mb = yb[HM], Vb = yb[HVL];
      const PetscReal mu = h * PetscMin(vdx, 0.0) / (r2 + eta2);
      const PetscReal pi = 2.0 * (-alpha * c * mu + beta * mu * mu) / (ra + yb[HR]);
      PetscReal       fn = 0;
      if (AS) {
        fn = K::W(q) * f0 * iWdp;
        if (n4) fn *= fn, fn *= fn;
        else fn = std::pow(fn, asn);
      }
      const PetscReal *sb = SR + (size_t)b * WS;
      PetscReal        Rb[D][D];
      if (AS) SymToMat<D>(sb + D * D, Rb);
      PetscReal qc = 0; /* -rift_rock_artificial_stress_central: (R_a + R_b) along the pair, x^T (R_a + R_b) x / r^2 */
      if (AS == RIFT_ROCK_AS_CENTRAL) {
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) qc += (Ra[d][e] + Rb[d][e]) * dx[d] * dx[e];
        qc *= fn / r2;
      }
      for (PetscInt d = 0; d < D; d++) {
        PetscReal s = 0;
        for (PetscInt e = 0; e < D; e++) s += (Sa[d][e] + sb[d * D + e]) * dx[e];
        if (AS == RIFT_ROCK_AS_CENTRAL) s += qc * dx[d];
        else if (AS)
          for (PetscInt e = 0; e < D; e++) s += (Ra[d][e] + Rb[d][e]) * fn * dx[e];
        s -= pi * dx[d];
        acc[d] += mb * s * dWr;
        for (PetscInt e = 0; e < D; e++) L[d][e] -= Vb * dv[d] * dx[e] * dWr;
        if (VCORR)
          for (PetscInt e = 0; e < D; e++) M[d][e] -= Vb * dx[d] * dx[e] * dWr;
      }
      drho += mb * vdx * dWr;
    }
    PetscReal *fa = F + (size_t)perm[a] * bs;
    for (PetscInt d = 0; d < D; d++) fa[vo + d] += acc[d];
    if (!cc) fa[ro] += drho; /* else below, from the corrected L */
    /* kernel gradient correction of the velocity gradient (Randles & Libersky 1996):
       L = L_raw M^-1 with M = sum_b V_b (x_b - x_a) (x) grad W_ab, exact for linear velocity
       fields also where the support is cut (free surfaces, cracks) */
    if (VCORR) {
      PetscReal Mi[D][D];
      const bool ok = InvertSmall<D>(M, Mi);
      if (Bnew) { /* the stress divergence of the next right-hand side uses it (see PostStep_Rock) */
        PetscReal *bn = Bnew + (size_t)perm[a] * D * D;
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) bn[d * D + e] = ok ? Mi[d][e] : (PetscReal)(d == e);
      }
      if (ok) {
        PetscReal Lc[D][D];
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) {
            Lc[d][e] = 0;
            for (PetscInt f = 0; f < D; f++) Lc[d][e] += L[d][f] * Mi[f][e];
          }
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) L[d][e] = Lc[d][e];
      }
    }
    if (cc) fa[ro] += RockCorrectedContinuity<D>(ra, L);
    PetscCall(JaumannRate<D>(Y + (size_t)perm[a] * bs + r->off_tau, L, G2, fa + r->off_tau));
    sigmax = PetscMax(sigmax, c + std::sqrt(v2));
  }
  rift->maxsignal[RIFT_PHASE_ROCK] = PetscMax(rift->maxsignal[RIFT_PHASE_ROCK], sigmax);
  rift->maxvisc[RIFT_PHASE_ROCK]   = PetscMax(rift->maxvisc[RIFT_PHASE_ROCK], alpha * h * c / (2.0 * (D + 2)));
  PetscCall(PetscLogFlops(90.0 * npair));
  PetscFunctionReturn(0);
}

/* The bond lists of the vectorised loop (see Rock::bonds), from the rock groups of the neighbour lists (same
   body), each ordered by the distance at the list build (then global id: positions and ids only, so the same on
   every rank layout and after a restart), so that the bonds beyond the support come last and whole chunks of them
   can be skipped */
template <int D>
static void BuildBonds(Rift rift, Rock *r)
{
  const PetscInt    NP = RIFT_NUM_PHASES, Wl = r->mixed ? 2 * RIFT_SIMD_W : RIFT_SIMD_W, phantom = rift->nlocal + rift->nghost; /* float: twice the lanes */
  const PetscInt   *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data(), *bkey = r->bkey.data(), *perm = rift->st->perm.data();
  const PetscReal  *xb  = rift->st->nb.xref.data(), *body = RiftFieldArray(rift, r->fid_body);
  const PetscInt64 *gid = rift->st->gid.data();
  const PetscInt   *hph = rift->st->hph.data();
  const std::vector<PetscInt> &own = rift->st->nb.owned[RIFT_PHASE_ROCK];
  std::vector<std::pair<PetscReal, PetscInt64>> key;
  std::vector<PetscInt>                         tmp;
  size_t                                        longest = 0;

  r->bstart.assign(own.size() + 1, 0);
  r->bonds.clear();
  for (size_t j = 0; j < own.size(); j++) {
    const PetscInt a = own[j];
    if (bkey[a] >= 0) {
      const PetscReal *xa = xb + (size_t)perm[a] * D;
      key.clear(), tmp.clear();
      for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++) {
        const PetscInt b = nbr[k];
        /* same body, broken or not: the list must not depend on what broke before the build (a restart rebuilds it
           from the build's positions, after more broke); the loop masks broken bonds */
        if (hph[b] != RIFT_PHASE_ROCK || body[2 * (size_t)perm[b]] != body[2 * (size_t)perm[a]]) continue;
        PetscReal r2 = 0;
        for (PetscInt d = 0; d < D; d++) r2 += (xa[d] - xb[(size_t)perm[b] * D + d]) * (xa[d] - xb[(size_t)perm[b] * D + d]);
        key.push_back({r2, gid[perm[b]]}), tmp.push_back(b);
      }
      std::vector<PetscInt> o(tmp.size());
      for (size_t q = 0; q < o.size(); q++) o[q] = (PetscInt)q;
      std::sort(o.begin(), o.end(), [&](PetscInt x, PetscInt y) { return key[x] < key[y]; });
      for (const PetscInt q : o) r->bonds.push_back(tmp[q]);
    }
    while ((r->bonds.size() - r->bstart[j]) % Wl) r->bonds.push_back(phantom);
    r->bstart[j + 1] = (PetscInt)r->bonds.size();
    longest = std::max(longest, (size_t)(r->bstart[j + 1] - r->bstart[j]));
  }
  r->vones.assign(longest, 1.0);
  r->vmask.resize(longest);
  r->bond_builds = rift->st->nb.nbuilds;
}

/* psi_ab over the bonds of the j-th owned rock particle a in the vectorised loops, beyond the equal keys the loops
   compare themselves: all ones, unless a sees broken rock (RiftRockSeesBroken); then 0 where RiftRockBonded says no
   for a bond of equal key.  Judged up to a hair beyond the support, not only for r^2 < rc^2: the loops evaluate the
   kernel there, and at r = rc within rounding q = r/h may fall below the support (in float too) and leave a term
   of 1e-47; further out the kernels give exact zeros */
template <int D>
static inline const PetscReal *RockBondMask(Rift rift, Rock *r, size_t j, PetscInt a)
{
  const PetscInt   HS = RIFT_HOT(D), *bond = r->bonds.data(), *bkey = r->bkey.data(), k0 = r->bstart[j], n = r->bstart[j + 1] - k0;
  const PetscReal *hot = rift->st->hot.data(), *cuts = rift->st->cuts.data(), *xa = hot + (size_t)a * HS, rc2 = r->vis_rc * r->vis_rc, rj2 = rc2 * (1 + 1e-5);
  if (!RiftRockSeesBroken(r, a)) return r->vones.data();
  RiftRockSight(r, hot, HS, a);
  if (!r->nsight && !RiftRockKept(r, a)) return r->vones.data(); /* no broken rock within the support, none hidden before: nothing to hide */
  for (PetscInt q = 0; q < n; q++) {
    const PetscInt b  = bond[k0 + q];
    PetscReal      r2 = 0;
    for (PetscInt d = 0; d < D; d++) r2 += (xa[d] - hot[(size_t)b * HS + d]) * (xa[d] - hot[(size_t)b * HS + d]);
    const RiftRockBondState bs_ab = bkey[b] == bkey[a] && r2 < rj2 ? RiftRockBond<D>(r, hot, cuts, a, b) : RIFT_ROCK_BONDED;
    r->vmask[q] = bs_ab == RIFT_ROCK_BONDED ? 1.0 : 0.0;
    r->nhidden += r->vmask[q] == 0 && r2 < rc2 && r2 > 0; /* counted as the scalar loop counts: within the support */
    if (bs_ab == RIFT_ROCK_HIDDEN && r2 < rc2 && r2 > 0) r->hidnew.push_back({rift->st->perm[a], rift->st->gid[rift->st->perm[b]]}); /* kept as the scalar loop keeps */
  }
  return r->vmask.data();
}

/* The same sums as RHS_Rock_Impl, vectorised over the bonds of one particle: RIFT_SIMD_W lanes, each summing
   every W-th bond, the lanes added in order at the end (a fixed order: the result does not depend on the rank
   layout).  Bonds beyond the support add exact zeros (the kernels vanish there), so no test is needed; one
   square root and one division per pair.  For kernels with WdW, n = 4 and no pre-cuts. */
template <int D, class K, bool VCORR, int AS, typename T = PetscReal, int W = RIFT_SIMD_W>
static PetscErrorCode RHS_Rock_SIMD(Rift rift, Rock *r)
{
  constexpr PetscInt DD = D * D;
  const PetscInt     bs = rift->bs, vo = rift->voff, ro = rift->rhooff, nl = rift->nlocal;
  const PetscInt     HS = RIFT_HOT(D), HV = RIFT_HOT_V(D), HR = RIFT_HOT_RHO(D), HM = RIFT_HOT_M(D), HVL = RIFT_HOT_VOL(D), WS = RIFT_ROCK_SRW(D);
  const PetscReal   *hot = rift->st->hot.data(), *SR = r->SR.data(), *Y = rift->Y;
  const PetscInt    *perm = rift->st->perm.data(), *bkey = r->bkey.data();
  PetscReal         *F = rift->F;
  const PetscReal    h = rift->hph[RIFT_PHASE_ROCK], ih = 1.0 / h, eta2 = 0.01 * h * h, rcr = rift->kernel.f.support * h, rc2 = rcr * rcr;
  const PetscReal    f0 = 1.0 / std::pow(h, (PetscReal)D), f1 = f0 / h, G2 = 2.0 * r->G;
  const PetscReal    c = std::sqrt((r->K + 4.0 * r->G / 3.0) / r->mat.rho0), alpha = r->alpha, beta = r->beta, ac = alpha * c;
  const PetscReal    fs = AS ? f0 / (K::W(rift->dp * ih) * f0) : 0.0; /* f = W(q) f0 / W(dp) */
  const bool         cc = r->continuity == RIFT_ROCK_CONTINUITY_CORRECTED;
  PetscReal          sigmax = 0, *Bnew = NULL;
  const std::vector<PetscInt> &own = rift->st->nb.owned[RIFT_PHASE_ROCK];

  PetscFunctionBegin;
  if (r->bond_builds != rift->st->nb.nbuilds) BuildBonds<D>(rift, r); /* a bond that broke since is masked below */
  if (r->fid_B >= 0) {
    r->Bnew.resize((size_t)nl * DD);
    Bnew      = r->Bnew.data();
    r->Bfresh = PETSC_TRUE;
  }
  const PetscInt  *bond = r->bonds.data(), *bstart = r->bstart.data();
  const PetscReal *asleep = r->fid_asleep >= 0 ? RiftFieldArray(rift, r->fid_asleep) : NULL;
  for (size_t j = 0; j < own.size(); j++) {
    const PetscInt   a = own[j], i = perm[a];
    const PetscReal *ya = hot + a * HS;
    PetscReal        v2 = 0;
    for (PetscInt d = 0; d < D; d++) v2 += ya[HV + d] * ya[HV + d];
    if (asleep && asleep[i] != 0) {
      RockSleeper(rift, r, i, c, Bnew, &sigmax);
      continue;
    }
    if (bkey[a] < 0) { /* broken: a rigid disc moved by contact and gravity only */
      sigmax = PetscMax(sigmax, std::sqrt(v2));
      if (Bnew)
        for (PetscInt d = 0; d < DD; d++) Bnew[(size_t)i * DD + d] = d % (D + 1) == 0;
      continue;
    }
    const PetscReal *sa = SR + (size_t)a * WS, ra = ya[HR];
    const PetscInt   kb = bkey[a];
    PetscReal        xa[D], va[D], Sa[DD], Ra[D * (D + 1) / 2];
    for (PetscInt d = 0; d < D; d++) xa[d] = ya[d], va[d] = ya[HV + d];
    for (PetscInt e = 0; e < DD; e++) Sa[e] = sa[e];
    for (PetscInt e = 0; e < D * (D + 1) / 2; e++) Ra[e] = AS ? sa[DD + e] : 0.0;
    /* lane partial sums (in T: float in the mixed-precision trial, docs/performance.md) */
    alignas(64) T pacc[D][W], pdr[W], pL[DD][W], pM[DD][W];
    for (PetscInt l = 0; l < W; l++) {
      pdr[l] = 0;
      for (PetscInt d = 0; d < D; d++) pacc[d][l] = 0;
      for (PetscInt e = 0; e < DD; e++) pL[e][l] = pM[e][l] = 0;
    }
    /* the chunks that reach into the support: a chunk wholly beyond it adds exact zeros, so the skip is exact
       (and, being a pass of its own, keeps the loop below free of branches, which the vectoriser needs) */
    PetscInt ck[64], nck = 0;
    for (PetscInt k = bstart[j]; k < bstart[j + 1] && nck < 64; k += W) {
      PetscReal mr = PETSC_MAX_REAL;
      for (PetscInt l = 0; l < W; l++) {
        const PetscInt ib = bond[k + l] * HS;
        PetscReal      r2 = 0;
        for (PetscInt d = 0; d < D; d++) r2 += (xa[d] - hot[ib + d]) * (xa[d] - hot[ib + d]);
        mr = std::min(mr, r2);
      }
      if (mr < rc2) ck[nck++] = k;
    }
    PetscCheck(bstart[j + 1] - bstart[j] <= 64 * W, PETSC_COMM_SELF, PETSC_ERR_PLIB, "More than %d bonds for one particle", 64 * W);
    const PetscReal *vm = RockBondMask<D>(rift, r, j, a); /* psi_ab beyond the keys (visibility), from bstart[j] */
    const PetscInt   k0 = bstart[j];
    for (PetscInt q = 0; q < nck; q++) {
      const PetscInt k = ck[q];
#pragma omp simd simdlen(W)
      for (PetscInt l = 0; l < W; l++) {
        const PetscInt  ib = bond[k + l] * HS, is = bond[k + l] * WS; /* indices, not pointers: the compiler gathers */
        const T         bf = (T)(bkey[bond[k + l]] == kb) * (T)vm[k - k0 + l]; /* psi_ab: 0 once either particle broke, or hidden */
        T               dx[D], dv[D], r2 = 0, vdx = 0;
        for (PetscInt d = 0; d < D; d++) {
          /* the difference in double, then rounded: float sees relative positions only; clamped so that the
             phantom particle (at 1e30) gives finite float arithmetic (real bonds lie well inside the clamp) */
          dx[d] = std::is_same<T, PetscReal>::value ? (T)(xa[d] - hot[ib + d]) : (T)std::min(std::max(xa[d] - hot[ib + d], -4.0 * rcr), 4.0 * rcr);
          dv[d] = (T)(va[d] - hot[ib + HV + d]);
          r2 += dx[d] * dx[d];
          vdx += dv[d] * dx[d];
        }
        const T rb = (T)hot[ib + HR], mb = (T)hot[ib + HM], Vb = (T)hot[ib + HVL], rr = std::sqrt(r2), rs = (T)ra + rb, re = r2 + (T)eta2;
        const T inv = (T)1 / (rr * re * rs); /* the one division: 1/rr, 1/(r^2 + eta^2) and 1/(rho_a + rho_b) follow */
        T       w, dw;
        K::WdW(rr * (T)ih, w, dw);
        const T mu = (T)h * std::min(vdx, (T)0) * rs * rr * inv, pi = (T)2 * mu * ((T)beta * mu - (T)ac) * re * rr * inv;
        const T dWr = dw * (T)f1 * re * rs * inv, fm = bf * mb * dWr, gv = bf * Vb * dWr;
        T       fn = 0;
        if (AS) fn = w * (T)fs, fn *= fn, fn *= fn;
        T qc = 0; /* central: (R_a + R_b) along the pair, as in RHS_Rock_Impl; 1/r^2 from the one division */
        if (AS == RIFT_ROCK_AS_CENTRAL) {
          for (PetscInt d = 0; d < D; d++)
            for (PetscInt e = 0; e < D; e++) qc += (T)(Ra[RockSymIndex<D>(d, e)] + SR[is + DD + RockSymIndex<D>(d, e)]) * dx[d] * dx[e];
          const T ir = re * rs * inv;
          qc *= fn * ir * ir;
        }
        for (PetscInt d = 0; d < D; d++) {
          T s = -pi * dx[d];
          for (PetscInt e = 0; e < D; e++) s += (T)(Sa[d * D + e] + SR[is + d * D + e]) * dx[e];
          if (AS == RIFT_ROCK_AS_CENTRAL) s += qc * dx[d];
          else if (AS) { /* symmetric R packed 2D: xx, yy, xy; 3D: xx, yy, zz, xy, xz, yz */
            for (PetscInt e = 0; e < D; e++) s += (T)(Ra[RockSymIndex<D>(d, e)] + SR[is + DD + RockSymIndex<D>(d, e)]) * fn * dx[e];
          }
          pacc[d][l] += fm * s;
          for (PetscInt e = 0; e < D; e++) {
            pL[d * D + e][l] -= gv * dv[d] * dx[e];
            if (VCORR) pM[d * D + e][l] -= gv * dx[d] * dx[e];
          }
        }
        pdr[l] += fm * vdx;
      }
    }
    PetscReal acc[D], L[D][D], M[D][D], drho = 0;
    for (PetscInt d = 0; d < D; d++) {
      acc[d] = 0;
      for (PetscInt e = 0; e < D; e++) L[d][e] = M[d][e] = 0;
    }
    for (PetscInt l = 0; l < W; l++) { /* the lanes in order */
      drho += pdr[l];
      for (PetscInt d = 0; d < D; d++) {
        acc[d] += pacc[d][l];
        for (PetscInt e = 0; e < D; e++) L[d][e] += pL[d * D + e][l], M[d][e] += pM[d * D + e][l];
      }
    }
    PetscReal *fa = F + (size_t)i * bs;
    for (PetscInt d = 0; d < D; d++) fa[vo + d] += acc[d];
    if (!cc) fa[ro] += drho;
    if (VCORR) { /* kernel gradient correction of the velocity gradient, as in RHS_Rock_Impl */
      PetscReal  Mi[D][D];
      const bool ok = InvertSmall<D>(M, Mi);
      if (Bnew)
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) Bnew[(size_t)i * DD + d * D + e] = ok ? Mi[d][e] : (PetscReal)(d == e);
      if (ok) {
        PetscReal Lc[D][D];
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) {
            Lc[d][e] = 0;
            for (PetscInt f = 0; f < D; f++) Lc[d][e] += L[d][f] * Mi[f][e];
          }
        for (PetscInt d = 0; d < D; d++)
          for (PetscInt e = 0; e < D; e++) L[d][e] = Lc[d][e];
      }
    }
    if (cc) fa[ro] += RockCorrectedContinuity<D>(ra, L);
    PetscCall(JaumannRate<D>(Y + (size_t)i * bs + r->off_tau, L, G2, fa + r->off_tau));
    sigmax = PetscMax(sigmax, c + std::sqrt(v2));
  }
  rift->maxsignal[RIFT_PHASE_ROCK] = PetscMax(rift->maxsignal[RIFT_PHASE_ROCK], sigmax);
  rift->maxvisc[RIFT_PHASE_ROCK]   = PetscMax(rift->maxvisc[RIFT_PHASE_ROCK], alpha * h * c / (2.0 * (D + 2)));
  PetscCall(PetscLogFlops(100.0 * (PetscLogDouble)r->bonds.size()));
  PetscFunctionReturn(0);
}

#if defined(RIFT_AVX2)
/* RHS_Rock_SIMD in two dimensions written with AVX2 intrinsics: four bonds per step, each neighbour's pair-loop row
   (x, y, vx, vy | rho, P, V, m) and stress row (SB | R) loaded as two 256-bit halves and turned into columns in
   registers; the same per-lane sums, lane order and chunk skip as RHS_Rock_SIMD with four lanes. */
template <class K, bool VCORR, int AS>
static PetscErrorCode RHS_Rock_AVX2(Rift rift, Rock *r)
{
  constexpr PetscInt D = 2, W = 4, DD = 4;
  static_assert(RIFT_HOT(2) == 8 && RIFT_ROCK_SRW(2) == 8 && RIFT_SIMD_W == 4, "the AVX2 rock loop reads rows of eight doubles in chunks of four bonds");
  const PetscInt   bs = rift->bs, vo = rift->voff, ro = rift->rhooff, nl = rift->nlocal, HS = 8, WS = 8;
  const PetscReal *hot = rift->st->hot.data(), *SR = r->SR.data(), *Y = rift->Y;
  const PetscInt  *perm = rift->st->perm.data(), *bkey = r->bkey.data();
  PetscReal       *F = rift->F;
  const PetscReal  h = rift->hph[RIFT_PHASE_ROCK], ih = 1.0 / h, eta2 = 0.01 * h * h, rcr = rift->kernel.f.support * h, rc2 = rcr * rcr;
  const PetscReal  f0 = 1.0 / (h * h), f1 = f0 / h, G2 = 2.0 * r->G;
  const PetscReal  c = std::sqrt((r->K + 4.0 * r->G / 3.0) / r->mat.rho0), alpha = r->alpha, beta = r->beta;
  const PetscReal  fs = AS ? f0 / (K::W(rift->dp * ih) * f0) : 0.0;
  const bool       cc = r->continuity == RIFT_ROCK_CONTINUITY_CORRECTED;
  PetscReal        sigmax = 0, *Bnew = NULL;
  const std::vector<PetscInt> &own = rift->st->nb.owned[RIFT_PHASE_ROCK];
  const __m256d    vh = _mm256_set1_pd(h), vih = _mm256_set1_pd(ih), veta2 = _mm256_set1_pd(eta2), vf1 = _mm256_set1_pd(f1), vbeta = _mm256_set1_pd(beta), vac = _mm256_set1_pd(alpha * c), vfs = _mm256_set1_pd(fs), two = _mm256_set1_pd(2.0), one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();

  PetscFunctionBegin;
  if (r->bond_builds != rift->st->nb.nbuilds) BuildBonds<D>(rift, r);
  if (r->fid_B >= 0) {
    r->Bnew.resize((size_t)nl * DD);
    Bnew      = r->Bnew.data();
    r->Bfresh = PETSC_TRUE;
  }
  const PetscInt  *bond = r->bonds.data(), *bstart = r->bstart.data();
  const PetscReal *asleep = r->fid_asleep >= 0 ? RiftFieldArray(rift, r->fid_asleep) : NULL;
  for (size_t j = 0; j < own.size(); j++) {
    const PetscInt   a = own[j], i = perm[a];
    const PetscReal *ya = hot + a * HS;
    const PetscReal  v2 = ya[2] * ya[2] + ya[3] * ya[3];
    if (asleep && asleep[i] != 0) { /* not integrated: no rates (the core zeroes the rest), B kept */
      RockSleeper(rift, r, i, c, Bnew, &sigmax);
      continue;
    }
    if (bkey[a] < 0) {
      sigmax = PetscMax(sigmax, std::sqrt(v2));
      if (Bnew) Bnew[(size_t)i * 4] = Bnew[(size_t)i * 4 + 3] = 1, Bnew[(size_t)i * 4 + 1] = Bnew[(size_t)i * 4 + 2] = 0;
      continue;
    }
    const PetscReal *sa = SR + (size_t)a * WS;
    const PetscInt   kb = bkey[a];
    const __m256d    xa = _mm256_set1_pd(ya[0]), yA = _mm256_set1_pd(ya[1]), vxa = _mm256_set1_pd(ya[2]), vya = _mm256_set1_pd(ya[3]), ra = _mm256_set1_pd(ya[4]);
    const __m256d    sa0 = _mm256_set1_pd(sa[0]), sa1 = _mm256_set1_pd(sa[1]), sa2 = _mm256_set1_pd(sa[2]), sa3 = _mm256_set1_pd(sa[3]);
    const __m256d    rxa = _mm256_set1_pd(AS ? sa[4] : 0.0), rya = _mm256_set1_pd(AS ? sa[5] : 0.0), rxya = _mm256_set1_pd(AS ? sa[6] : 0.0);
    __m256d          ax = zero, ay = zero, dr = zero, l00 = zero, l01 = zero, l10 = zero, l11 = zero, m00 = zero, m01 = zero, m11 = zero;
    const PetscReal *vm = RockBondMask<D>(rift, r, j, a); /* psi_ab beyond the keys (visibility), from bstart[j] */
    for (PetscInt k = bstart[j]; k < bstart[j + 1]; k += W) {
      const PetscInt b0 = bond[k], b1 = bond[k + 1], b2 = bond[k + 2], b3 = bond[k + 3];
      __m256d        P[4], Q[4];
      Transpose4(_mm256_loadu_pd(hot + (size_t)b0 * HS), _mm256_loadu_pd(hot + (size_t)b1 * HS), _mm256_loadu_pd(hot + (size_t)b2 * HS), _mm256_loadu_pd(hot + (size_t)b3 * HS), P);
      const __m256d dx = xa - P[0], dy = yA - P[1], r2 = dx * dx + dy * dy;
      if (_mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_set1_pd(rc2), _CMP_LT_OQ)) == 0) continue; /* wholly beyond the support: exact zeros */
      const __m256d dvx = vxa - P[2], dvy = vya - P[3], vdx = dvx * dx + dvy * dy;
      Transpose4(_mm256_loadu_pd(hot + (size_t)b0 * HS + 4), _mm256_loadu_pd(hot + (size_t)b1 * HS + 4), _mm256_loadu_pd(hot + (size_t)b2 * HS + 4), _mm256_loadu_pd(hot + (size_t)b3 * HS + 4), Q);
      const __m256d rb = Q[0], Vb = Q[2], mb = Q[3];
      const __m256d bf = _mm256_set_pd(bkey[b3] == kb, bkey[b2] == kb, bkey[b1] == kb, bkey[b0] == kb) * _mm256_loadu_pd(vm + (k - bstart[j]));
      const __m256d rr = _mm256_sqrt_pd(r2), rs = ra + rb, re = r2 + veta2, inv = one / (rr * re * rs);
      __m256d       w, dw;
      WdW4<K>(rr * vih, w, dw);
      const __m256d mu = vh * _mm256_min_pd(vdx, zero) * rs * rr * inv, pi = two * mu * (vbeta * mu - vac) * re * rr * inv;
      const __m256d dWr = dw * vf1 * re * rs * inv, fm = bf * mb * dWr, gv = bf * Vb * dWr;
      __m256d       S[4];
      Transpose4(_mm256_loadu_pd(SR + (size_t)b0 * WS), _mm256_loadu_pd(SR + (size_t)b1 * WS), _mm256_loadu_pd(SR + (size_t)b2 * WS), _mm256_loadu_pd(SR + (size_t)b3 * WS), S);
      __m256d sx = (sa0 + S[0]) * dx + (sa1 + S[1]) * dy - pi * dx, sy = (sa2 + S[2]) * dx + (sa3 + S[3]) * dy - pi * dy;
      if (AS) {
        __m256d R[4];
        Transpose4(_mm256_loadu_pd(SR + (size_t)b0 * WS + 4), _mm256_loadu_pd(SR + (size_t)b1 * WS + 4), _mm256_loadu_pd(SR + (size_t)b2 * WS + 4), _mm256_loadu_pd(SR + (size_t)b3 * WS + 4), R);
        __m256d fn = w * vfs;
        fn = fn * fn, fn = fn * fn;
        const __m256d rxx = (rxa + R[0]) * fn, ryy = (rya + R[1]) * fn, rxy = (rxya + R[2]) * fn;
        if (AS == RIFT_ROCK_AS_CENTRAL) { /* along the pair only, as in RHS_Rock_Impl */
          const __m256d ir = re * rs * inv, qc = (rxx * dx * dx + ryy * dy * dy + two * rxy * dx * dy) * ir * ir;
          sx = sx + qc * dx, sy = sy + qc * dy;
        } else sx = sx + rxx * dx + rxy * dy, sy = sy + rxy * dx + ryy * dy;
      }
      ax = ax + fm * sx, ay = ay + fm * sy, dr = dr + fm * vdx;
      l00 = l00 - gv * dvx * dx, l01 = l01 - gv * dvx * dy, l10 = l10 - gv * dvy * dx, l11 = l11 - gv * dvy * dy;
      if (VCORR) m00 = m00 - gv * dx * dx, m01 = m01 - gv * dx * dy, m11 = m11 - gv * dy * dy;
    }
    alignas(32) PetscReal t[10][4];
    const __m256d all[10] = {ax, ay, dr, l00, l01, l10, l11, m00, m01, m11};
    PetscReal     sum[10];
    for (PetscInt q = 0; q < 10; q++) { /* the lanes in order */
      _mm256_store_pd(t[q], all[q]);
      sum[q] = ((t[q][0] + t[q][1]) + t[q][2]) + t[q][3];
    }
    PetscReal *fa = F + (size_t)i * bs;
    fa[vo] += sum[0], fa[vo + 1] += sum[1];
    if (!cc) fa[ro] += sum[2];
    PetscReal L[2][2] = {{sum[3], sum[4]}, {sum[5], sum[6]}}, M[2][2] = {{sum[7], sum[8]}, {sum[8], sum[9]}};
    if (VCORR) {
      PetscReal  Mi[2][2];
      const bool ok = InvertSmall<2>(M, Mi);
      if (Bnew)
        for (PetscInt d = 0; d < 2; d++)
          for (PetscInt e = 0; e < 2; e++) Bnew[(size_t)i * 4 + d * 2 + e] = ok ? Mi[d][e] : (PetscReal)(d == e);
      if (ok) {
        const PetscReal L00 = L[0][0] * Mi[0][0] + L[0][1] * Mi[1][0], L01 = L[0][0] * Mi[0][1] + L[0][1] * Mi[1][1];
        const PetscReal L10 = L[1][0] * Mi[0][0] + L[1][1] * Mi[1][0], L11 = L[1][0] * Mi[0][1] + L[1][1] * Mi[1][1];
        L[0][0] = L00, L[0][1] = L01, L[1][0] = L10, L[1][1] = L11;
      }
    }
    if (cc) fa[ro] += RockCorrectedContinuity<2>(ya[RIFT_HOT_RHO(2)], L);
    PetscCall(JaumannRate<2>(Y + (size_t)i * bs + r->off_tau, L, G2, fa + r->off_tau));
    sigmax = PetscMax(sigmax, c + std::sqrt(v2));
  }
  rift->maxsignal[RIFT_PHASE_ROCK] = PetscMax(rift->maxsignal[RIFT_PHASE_ROCK], sigmax);
  rift->maxvisc[RIFT_PHASE_ROCK]   = PetscMax(rift->maxvisc[RIFT_PHASE_ROCK], alpha * h * c / (2.0 * (D + 2)));
  PetscCall(PetscLogFlops(100.0 * (PetscLogDouble)r->bonds.size()));
  PetscFunctionReturn(0);
}
#endif

/* Loads of free rock outside the pair loop: mass-proportional damping a -= c v, and the pressure p of
   a loaded pre-cut on its faces: a particle within dp of the cut line, beside the cut, is pushed
   away from the line by p dp^(D-1) (the traction p on its share dp of the face). */
static PetscErrorCode RockLoads(Rift rift, Rock *r)
{
  const PetscInt   bs = rift->bs, vo = rift->voff, xo = rift->xoff, D = rift->dim;
  const PetscReal *Y = rift->Y, *m = rift->st->mass.data(), *cuts = rift->st->cuts.data(), dp = rift->dp, *body = RiftFieldArray(rift, r->fid_body);
  PetscReal       *F = rift->F;

  PetscFunctionBegin;
  if (r->damping <= 0 && !r->cutload) PetscFunctionReturn(0);
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK || body[2 * i + 1] != 0) continue;
    const PetscReal *y = Y + (size_t)i * bs;
    PetscReal       *f = F + (size_t)i * bs + vo;
    for (PetscInt d = 0; d < D; d++) f[d] -= r->damping * y[vo + d];
    for (PetscInt k = 0; k < r->ncut && r->cutload; k++) {
      const PetscReal *c = cuts + 5 * k, ux = c[2] - c[0], uy = c[3] - c[1], L2 = ux * ux + uy * uy, L = std::sqrt(L2);
      const PetscReal  rx = y[xo] - c[0], ry = y[xo + 1] - c[1], t = (rx * ux + ry * uy) / L2, s = (ux * ry - uy * rx) / L;
      if (c[4] <= 0 || t < 0 || t > 1 || PetscAbsReal(s) >= dp) continue;
      const PetscReal fa = (s > 0 ? 1.0 : -1.0) * c[4] * dp / m[i]; /* along the normal (-uy, ux)/L, away from the line */
      f[0] += -fa * uy / L;
      f[1] += fa * ux / L;
    }
  }
  PetscFunctionReturn(0);
}

/* after every other module: prescribed particles keep their velocity; what the rest pushed on
   them is their group's reaction (force = m (a - g)) */
static PetscErrorCode RockPrescribed(Rift rift, Rock *r)
{
  const PetscInt   bs = rift->bs, vo = rift->voff, D = rift->dim;
  const PetscReal *m  = rift->st->mass.data(), *body = RiftFieldArray(rift, r->fid_body);
  PetscReal        g[RIFT_MAX_DIM] = {0, 0, 0};

  PetscFunctionBegin;
  if (r->gravity)
    for (PetscInt d = 0; d < D; d++) g[d] = rift->g[d];
  for (PetscInt g = 0; g < RIFT_MAX_GROUPS; g++)
    for (PetscInt d = 0; d < RIFT_MAX_DIM; d++) r->react[g][d] = 0;
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK) continue;
    const PetscInt gr = (PetscInt)body[2 * i + 1];
    if (!gr) continue;
    PetscReal *fi = rift->F + (size_t)i * bs + vo;
    for (PetscInt d = 0; d < D; d++) {
      r->react[gr][d] += m[i] * (fi[d] - g[d]);
      fi[d] = 0;
    }
  }
  PetscFunctionReturn(0);
}

/* calls f(VCORR, AS) with the per-pair switches as compile-time constants: each loop is compiled for each
   combination, so no test of them is inside a loop */
template <class F>
static PetscErrorCode RockLoopVariant(bool vc, int as, F &&f)
{
  using I0 = std::integral_constant<int, RIFT_ROCK_AS_OFF>;
  using I1 = std::integral_constant<int, RIFT_ROCK_AS_TENSOR>;
  using I2 = std::integral_constant<int, RIFT_ROCK_AS_CENTRAL>;
  if (vc) return as == RIFT_ROCK_AS_CENTRAL ? f(std::true_type{}, I2{}) : as == RIFT_ROCK_AS_TENSOR ? f(std::true_type{}, I1{}) : f(std::true_type{}, I0{});
  return as == RIFT_ROCK_AS_CENTRAL ? f(std::false_type{}, I2{}) : as == RIFT_ROCK_AS_TENSOR ? f(std::false_type{}, I1{}) : f(std::false_type{}, I0{});
}

template <int D, class K>
static PetscErrorCode RHS_Rock_Loop(Rift rift, Rock *r)
{
  const bool vc = r->corr != RIFT_ROCK_CORRECTION_NONE;
  const int  as = r->as_eps > 0 ? (r->as_central ? RIFT_ROCK_AS_CENTRAL : RIFT_ROCK_AS_TENSOR) : RIFT_ROCK_AS_OFF;

  PetscFunctionBegin;
#if defined(RIFT_AVX2)
  if constexpr (D == 2 && K::simd) {
    if (!r->ncut && r->as_n == 4.0 && !r->scalar && !r->generic && !r->mixed) { /* the AVX2 loop (docs/performance.md) */
      PetscCall(RockLoopVariant(vc, as, [&](auto V, auto A) { return RHS_Rock_AVX2<K, decltype(V)::value, decltype(A)::value>(rift, r); }));
      PetscFunctionReturn(0);
    }
  }
#endif
  if constexpr (K::simd) {
    if (!r->ncut && r->as_n == 4.0 && !r->scalar) { /* the vectorised loop (docs/performance.md); mixed: the trial with float pair arithmetic */
      constexpr int WF = 2 * RIFT_SIMD_W;
      if (r->mixed) PetscCall(RockLoopVariant(vc, as, [&](auto V, auto A) { return RHS_Rock_SIMD<D, K, decltype(V)::value, decltype(A)::value, float, WF>(rift, r); }));
      else PetscCall(RockLoopVariant(vc, as, [&](auto V, auto A) { return RHS_Rock_SIMD<D, K, decltype(V)::value, decltype(A)::value>(rift, r); }));
      PetscFunctionReturn(0);
    }
  }
  PetscCall(RockLoopVariant(vc, as, [&](auto V, auto A) { return RHS_Rock_Impl<D, K, decltype(V)::value, decltype(A)::value>(rift, r); }));
  PetscFunctionReturn(0);
}

static PetscErrorCode RHS_Rock(RiftPhysics p)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  r->nhidden = 0;
  r->hidnew.clear(), r->hid_stamp = p->rift->nbuildcalls;
  PetscCall(RockMirrorApply_Private(p->rift, r));
  RIFT_DISPATCH(p->rift, RHS_Rock_Loop, p->rift, r);
  PetscCall(RockMirrorRestore_Private(p->rift, r));
  PetscCall(RockLoads(p->rift, r));
  PetscCall(RockPrescribed(p->rift, r));
  if (r->fid_acc >= 0) { /* every module has added its force: the acceleration of this rhs, for PostStep */
    Rift           rift = p->rift;
    const PetscInt D = rift->dim;
    r->Anew.resize((size_t)rift->nlocal * D);
    r->Afresh = PETSC_TRUE;
    const PetscReal *asleep = r->fid_asleep >= 0 ? RiftFieldArray(rift, r->fid_asleep) : NULL; /* the core zeroes their rates later */
    for (PetscInt i = 0; i < rift->nlocal; i++)
      for (PetscInt d = 0; d < D; d++) r->Anew[(size_t)i * D + d] = rift->st->phase[i] == RIFT_PHASE_ROCK && !(asleep && asleep[i] != 0) ? rift->F[(size_t)i * rift->bs + rift->voff + d] : 0.0;
  }
  PetscFunctionReturn(0);
}

/* Principal stresses s[0] >= s[1] >= s[2] of the stress of a particle (tension positive, with the
   out-of-plane stress in 2D) */
static void Principal(PetscInt D, const PetscReal *tau, PetscReal P, PetscReal s[3])
{
  if (D == 2) {
    const PetscReal sxx = tau[0] - P, syy = tau[1] - P, sxy = tau[2], szz = tau[3] - P;
    const PetscReal a = 0.5 * (sxx + syy), dd = 0.5 * (sxx - syy), b = std::sqrt(dd * dd + sxy * sxy);
    s[0] = a + b, s[1] = a - b, s[2] = szz;
  } else {
    Eigen::Matrix3d A;
    A << tau[0] - P, tau[3], tau[4], tau[3], tau[1] - P, tau[5], tau[4], tau[5], tau[2] - P;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(A, Eigen::EigenvaluesOnly);
    for (int k = 0; k < 3; k++) s[k] = es.eigenvalues()(k);
  }
  auto order = [](PetscReal &x, PetscReal &y) { /* a sorting network of three: the same values as a sort, no calls, no branches */
    const PetscReal hi = std::max(x, y), lo = std::min(x, y);
    x = hi, y = lo;
  };
  order(s[0], s[1]), order(s[1], s[2]), order(s[0], s[1]);
}

/* docs/physics.md §2, the failure criteria of an intact particle: its principal stresses s, and the two sides of
   Mohr-Coulomb, tau = (s1 - s3)/2 against the strength c cos phi - (s1 + s3)/2 sin phi (the tension cut-off
   compares s[0] with R_t).  One place for the failure check and for RiftRockGetFailureIndex. */
static inline void FailureState(const Rock *r, PetscInt D, const PetscReal *xi, PetscReal rho, PetscReal s[3], PetscReal *tau, PetscReal *strength)
{
  Principal(D, xi + r->off_tau, RockPressure(r, rho), s);
  *tau      = 0.5 * (s[0] - s[2]);
  *strength = r->c * r->cosphi - 0.5 * (s[0] + s[2]) * r->sinphi;
}

/* Per-particle values of the last right-hand side (w per local particle) into the field fid, for the rock
   particles; used once */
static PetscErrorCode KeepInField(Rift rift, const std::vector<PetscReal> &v, PetscBool *fresh, PetscInt fid, PetscInt w)
{
  PetscFunctionBegin;
  if (*fresh && (PetscInt)v.size() == rift->nlocal * w) {
    PetscReal *f = RiftFieldArray(rift, fid);
    for (PetscInt i = 0; i < rift->nlocal; i++)
      if (rift->st->phase[i] == RIFT_PHASE_ROCK)
        for (PetscInt c = 0; c < w; c++) f[(size_t)i * w + c] = v[(size_t)i * w + c];
  }
  *fresh = PETSC_FALSE; /* the storage is kept: no allocation and zeroing per step */
  PetscFunctionReturn(0);
}

/* Whether the intact rock particle a (packed index) is on a free surface: its Shepard sum over its bonded
   neighbours is below 0.9, its kernel support cut by an opening, a crack or the end of its body.  From the
   positions of now, not of the last list build, so that a restart (which builds the lists anew) decides the same. */
template <int D, class K>
static inline bool RockOnSurface(Rift rift, Rock *r, PetscInt a)
{
  const PetscInt   NP = RIFT_NUM_PHASES, HS = RIFT_HOT(D), HVL = RIFT_HOT_VOL(D);
  const PetscInt  *off = rift->st->nb.off.data(), *nbr = rift->st->nb.nbr.data(), *bkey = r->bkey.data();
  const PetscReal *hot = rift->st->hot.data(), ih = 1.0 / rift->hph[RIFT_PHASE_ROCK], *cuts = rift->st->cuts.data();
  const PetscReal  rc2 = r->vis_rc * r->vis_rc;
  const bool       test = r->ncut || RiftRockSeesBroken(r, a);
  PetscReal        s = hot[a * HS + HVL] * K::W(0.0);
  for (PetscInt k = off[a * NP + RIFT_PHASE_ROCK]; k < off[a * NP + RIFT_PHASE_ROCK + 1]; k++) {
    const PetscInt b = nbr[k];
    if (bkey[b] != bkey[a]) continue;
    PetscReal r2 = 0;
    for (PetscInt d = 0; d < D; d++) r2 += (hot[a * HS + d] - hot[b * HS + d]) * (hot[a * HS + d] - hot[b * HS + d]);
    if (test && r2 < rc2 && !RiftRockBonded<D>(r, hot, cuts, a, b)) continue; /* psi_ab = 0: the support is cut there */
    s += hot[b * HS + HVL] * K::W(std::sqrt(r2) * ih);
  }
  return s * std::pow(ih, (PetscReal)D) < 0.9;
}

/*
  RockSleepDecide - sleeping far-field rock (docs/performance.md).  Every -rift_rock_sleep_interval steps: a grid
  of blocks of 4 dp marks where something happens (water, broken rock, rock on a free surface, rock moving faster
  than v_q = f R_t/(rho0 c), the speed of an elastic wave carrying the fraction f of the tensile strength); one
  reduction (a bitwise or) makes the map the same on every rank; it is grown by the distance L.  A rock particle
  outside the grown map counts a quiet decision, inside it starts again from zero; after -rift_rock_sleep_quiet
  quiet decisions in a row it sleeps (its velocity set to zero: a fixed neighbour with its stress), and it
  wakes at the first decision that finds activity within L.  Everything follows from positions, velocities
  and damage, in the same order on every rank: the answer does not depend on the rank layout.  Collective.
*/
template <int D, class K>
static PetscErrorCode RockSleepDecide_D(Rift rift, Rock *r)
{
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);
  const PetscInt   nl = rift->nlocal, bs = rift->bs, xo = rift->xoff, vo = rift->voff;
  const PetscInt  *iperm = rift->st->iperm.data(), *ph = rift->st->phase.data();
  PetscReal       *x, *quiet = RiftFieldArray(rift, r->fid_quiet), *asleep = RiftFieldArray(rift, r->fid_asleep);
  const PetscReal *dmg = RiftFieldArray(rift, r->fid_dmg), bsz = 4 * rift->dp; /* blocks of 4 dp over the domain */
  const PetscInt   nx = (PetscInt)std::ceil((rift->hi[0] - rift->lo[0]) / bsz) + 1, ny = (PetscInt)std::ceil((rift->hi[1] - rift->lo[1]) / bsz) + 1, nb = nx * ny;
  const PetscInt   R = (PetscInt)std::ceil(r->sleep_dist * rift->dp / bsz);
  auto             block = [&](const PetscReal *p) {
    PetscInt bx = (PetscInt)std::floor((p[0] - rift->lo[0]) / bsz), by = (PetscInt)std::floor((p[1] - rift->lo[1]) / bsz);
    bx = PetscMin(PetscMax(bx, 0), nx - 1), by = PetscMin(PetscMax(by, 0), ny - 1);
    return bx + nx * by;
  };
  std::vector<unsigned char> act(nb, 0), map(nb), grown(nb);

  PetscFunctionBegin;
  PetscCall(VecGetArray(rift->X, &x));
  const PetscReal vq2 = r->sleep_vtol * r->sleep_vtol;
  for (PetscInt i = 0; i < nl; i++) {
    const PetscReal *xi = x + (size_t)i * bs;
    bool             hot = ph[i] == RIFT_PHASE_WATER;
    if (ph[i] == RIFT_PHASE_ROCK) {
      PetscReal v2 = 0;
      for (PetscInt d = 0; d < D; d++) v2 += xi[vo + d] * xi[vo + d];
      hot = dmg[2 * i] != RIFT_ROCK_INTACT || v2 > vq2 || RockOnSurface<D, K>(rift, r, iperm[i]);
    }
    if (hot) act[block(xi + xo)] = 1;
  }
  PetscCallMPI(MPI_Allreduce(act.data(), map.data(), (PetscMPIInt)nb, MPI_UNSIGNED_CHAR, MPI_BOR, comm));
  /* grown by R blocks in each direction (a square: separable; act is reused for the first pass) */
  for (PetscInt by = 0; by < ny; by++)
    for (PetscInt bx = 0; bx < nx; bx++) {
      unsigned char m = 0;
      for (PetscInt q = PetscMax(bx - R, 0); q <= PetscMin(bx + R, nx - 1) && !m; q++) m = map[q + nx * by];
      act[bx + nx * by] = m;
    }
  for (PetscInt by = 0; by < ny; by++)
    for (PetscInt bx = 0; bx < nx; bx++) {
      unsigned char m = 0;
      for (PetscInt q = PetscMax(by - R, 0); q <= PetscMin(by + R, ny - 1) && !m; q++) m = act[bx + nx * q];
      grown[bx + nx * by] = m;
    }
  PetscInt64 n = 0;
  for (PetscInt i = 0; i < nl; i++) {
    if (ph[i] != RIFT_PHASE_ROCK) continue;
    PetscReal *xi = x + (size_t)i * bs;
    if (dmg[2 * i] != RIFT_ROCK_INTACT || grown[block(xi + xo)]) { /* activity near: awake */
      quiet[i] = 0, asleep[i] = 0;
      continue;
    }
    quiet[i] += 1;
    if (quiet[i] >= r->sleep_nquiet && asleep[i] == 0) { /* falls asleep: a fixed neighbour with its stress */
      asleep[i] = 1;
      for (PetscInt d = 0; d < D; d++) xi[vo + d] = 0;
    }
    n += asleep[i] != 0;
  }
  PetscCall(VecRestoreArray(rift->X, &x));
  PetscCallMPI(MPI_Allreduce(&n, &r->nasleep, 1, MPIU_INT64, MPI_SUM, comm));
  PetscFunctionReturn(0);
}

static PetscErrorCode RockSleepDecide(Rift rift, Rock *r)
{
  PetscFunctionBegin;
  RIFT_DISPATCH(rift, RockSleepDecide_D, rift, r);
  PetscFunctionReturn(0);
}

static PetscErrorCode RockFailure(Rift, Rock *);

/* after a step: the pairs the last right-hand side found hidden are kept (Rock::hid), both owners of a pair at the
   same step (the predicate is symmetric and both see the same candidates), so the store is the same on every rank
   layout; the entries of an owner that broke go (it has no bond left to judge) */
static PetscErrorCode RockKeepHidden(Rift rift, Rock *r)
{
  PetscFunctionBegin;
  if (r->ps_hid < 0) PetscFunctionReturn(0);
  const RiftPairStore &ps  = rift->st->pairs[r->ps_hid];
  const PetscReal     *dmg = RiftFieldArray(rift, r->fid_dmg);
  if (r->hid_stamp != rift->nbuildcalls) r->hidnew.clear(); /* a new layout since that rhs (not in a step: its rhs comes after the rebuild) */
  if (!ps.Size() && r->hidnew.empty()) PetscFunctionReturn(0); /* no crack near: nothing to keep or drop */
  std::vector<char> keep((size_t)ps.Size(), 1);
  bool              drop = false;
  for (PetscInt i = 0; i < rift->nlocal; i++)
    if (ps.start[i + 1] > ps.start[i] && dmg[2 * i] != RIFT_ROCK_INTACT)
      for (PetscInt e = ps.start[i]; e < ps.start[i + 1]; e++) keep[e] = 0, drop = true;
  std::sort(r->hidnew.begin(), r->hidnew.end()); /* one entry per pair, whatever the loops visited twice */
  r->hidnew.erase(std::unique(r->hidnew.begin(), r->hidnew.end()), r->hidnew.end());
  r->hidnew.erase(std::remove_if(r->hidnew.begin(), r->hidnew.end(), [&](const std::pair<PetscInt, PetscInt64> &f) { return dmg[2 * f.first] != RIFT_ROCK_INTACT || ps.Find(f.first, f.second) >= 0; }), r->hidnew.end());
  if (drop || !r->hidnew.empty()) PetscCall(RiftPairStoreUpdate(rift, r->ps_hid, keep.data(), r->hidnew));
  r->hidnew.clear();
  r->nkept = rift->st->pairs[r->ps_hid].Size();
  PetscFunctionReturn(0);
}

/* docs/physics.md §2, failure: tension cut-off sigma1 >= R_t, else Mohr-Coulomb
   (sigma1 - sigma3)/2 >= c cos phi - (sigma1 + sigma3)/2 sin phi.  A failed particle drops its
   deviatoric stress and any tension (brittle) and loses every bond. */
static PetscErrorCode PostStep_Rock(RiftPhysics p)
{
  Rock *r    = (Rock *)p->data;
  Rift  rift = p->rift;

  PetscFunctionBegin;
  /* B = M^-1 of the last right-hand side: the stress divergence of the next step uses it.  Kept in
     the state (zero rate), so it migrates and restarts with the particle, and the pair loop of the
     step needs no separate pass to compute it for every neighbour first */
  if (r->fid_B >= 0) PetscCall(KeepInField(rift, r->Bnew, &r->Bfresh, r->fid_B, rift->dim * rift->dim));
  /* the acceleration at the new state (FSAL: the last rhs), for the next step's wall pressure; not
     on the initial state: the first step has no previous step, and the rock starts at rest */
  PetscInt step;
  PetscCall(RiftGetStepNumber(rift, &step));
  if (r->fid_acc >= 0 && step > 0) PetscCall(KeepInField(rift, r->Anew, &r->Afresh, r->fid_acc, rift->dim));
  r->Afresh = PETSC_FALSE;
  if (r->failure) PetscCall(RockFailure(rift, r)); /* before a particle falls asleep: its last rates may have broken it */
  PetscCall(RockKeepHidden(rift, r));
  if (r->sleep && step % r->sleep_every == 0) PetscCall(RockSleepDecide(rift, r));
  PetscFunctionReturn(0);
}

/* the failure check of every intact free rock particle after a step */
static PetscErrorCode RockFailure(Rift rift, Rock *r)
{
  PetscReal *x, t;

  PetscFunctionBegin;
  PetscCall(RiftGetTime(rift, &t));
  PetscReal *dmg = RiftFieldArray(rift, r->fid_dmg);
  const PetscReal *body = RiftFieldArray(rift, r->fid_body), *asleep = r->fid_asleep >= 0 ? RiftFieldArray(rift, r->fid_asleep) : NULL;
  PetscCall(VecGetArray(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK || (asleep && asleep[i] != 0)) continue; /* a sleeping particle's stress is as it was: below failure */
    PetscReal *xi = x + (size_t)i * rift->bs;
    if (dmg[2 * i] != RIFT_ROCK_INTACT) { /* the first kick after failure applied the old stress rate (FSAL): a broken particle keeps none */
      for (PetscInt c = 0; c < r->ntau; c++) xi[r->off_tau + c] = 0;
      continue;
    }
    if (body[2 * i + 1] != 0) continue;
    PetscReal s[3], tau, strength;
    FailureState(r, rift->dim, xi, xi[rift->rhooff], s, &tau, &strength);
    PetscInt mode = RIFT_ROCK_INTACT;
    if (s[0] >= r->Rt) mode = RIFT_ROCK_TENSILE;
    else if (tau >= strength) mode = RIFT_ROCK_SHEAR;
    if (mode == RIFT_ROCK_INTACT) continue;
    dmg[2 * i]     = mode;
    dmg[2 * i + 1] = t;
    for (PetscInt c = 0; c < r->ntau; c++) xi[r->off_tau + c] = 0;
    if (xi[rift->rhooff] < r->mat.rho0) xi[rift->rhooff] = r->mat.rho0;
  }
  PetscCall(VecRestoreArray(rift->X, &x));
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Rock(RiftPhysics p, PetscViewer viewer)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "rock: rho0 %g, E %g, nu %g (K %g, G %g, c %g m/s); viscosity alpha %g beta %g; artificial stress %g (n %g%s)\n", (double)r->mat.rho0, (double)r->mat.E, (double)r->mat.nu, (double)r->K, (double)r->G, (double)std::sqrt((r->K + 4 * r->G / 3) / r->mat.rho0), (double)r->alpha, (double)r->beta, (double)r->as_eps, (double)r->as_n, r->as_central && r->as_eps > 0 ? ", along the pair" : ""));
  if (r->continuity == RIFT_ROCK_CONTINUITY_CORRECTED) PetscCall(PetscViewerASCIIPrintf(viewer, "rock density rate: -rho tr L with the corrected velocity gradient\n"));
  if (r->failure) PetscCall(PetscViewerASCIIPrintf(viewer, "rock failure: tension cut-off R_t %g, Mohr-Coulomb c %g, phi %g deg (strength reduction K %g), kernel-broken bonds\n", (double)r->Rt, (double)r->c, (double)r->mat.friction, (double)r->mat.strength_reduction));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "rock failure: off (elastic)\n"));
  {
    PetscInt64 l[2] = {r->nhidden, r->nkept}, g[2];
    PetscCallMPI(MPI_Allreduce(l, g, 2, MPIU_INT64, MPI_SUM, PetscObjectComm((PetscObject)p->rift)));
    if (r->visibility) PetscCall(PetscViewerASCIIPrintf(viewer, "rock visibility: no bond across broken rock (within dp/2 of the pair, or a chain link across it), and none again once hidden; %" PetscInt64_FMT " bonds hidden at the last right-hand side, %" PetscInt64_FMT " kept\n", g[0] / 2, g[1] / 2));
    else PetscCall(PetscViewerASCIIPrintf(viewer, "rock visibility: off (%s), bonds reach over a crack row\n", p->rift->dim == 2 ? "-rift_rock_visibility 0" : "2D only"));
  }
  if (r->damping > 0) PetscCall(PetscViewerASCIIPrintf(viewer, "rock damping: a -= %g v (free rock)\n", (double)r->damping));
  if (r->sleep) PetscCall(PetscViewerASCIIPrintf(viewer, "sleeping rock: beyond %g dp of activity (water, cracks, free surfaces, rock faster than %g m/s), after %" PetscInt_FMT " quiet decisions every %" PetscInt_FMT " steps; %" PetscInt64_FMT " asleep\n", (double)r->sleep_dist, (double)r->sleep_vtol, r->sleep_nquiet, r->sleep_every, r->nasleep));
  PetscCall(RockMirrorView_Private(p->rift, r, viewer));
  for (PetscInt k = 0; k < r->ncut; k++) {
    const PetscReal *c = p->rift->st->cuts.data() + 5 * k;
    PetscCall(PetscViewerASCIIPrintf(viewer, "rock pre-cut %" PetscInt_FMT ": (%g, %g) to (%g, %g), face pressure %g Pa\n", k, (double)c[0], (double)c[1], (double)c[2], (double)c[3], (double)c[4]));
  }
  PetscFunctionReturn(0);
}

static const char *const RockMethods[] = {"RiftRockSetMaterial_C", "RiftRockGetMaterial_C", "RiftRockSetFailure_C", "RiftRockSetSleep_C", "RiftRockSetViscosity_C", "RiftRockSetArtificialStress_C", "RiftRockSetDamping_C", "RiftRockSetInitialStress_C", "RiftRockAddClampFace_C"};

static PetscErrorCode Destroy_Rock(RiftPhysics p)
{
  PetscFunctionBegin;
  for (const char *name : RockMethods) PetscCall(PetscObjectComposeFunction((PetscObject)p, name, NULL));
  delete (Rock *)p->data;
  PetscFunctionReturn(0);
}

PetscErrorCode RiftRockGetData_Private(Rift rift, Rock **r)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysics(rift, RIFTPHYSICSROCK, &p));
  PetscCheck(p, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONGSTATE, "This scene has no rock (the rock module is off)");
  *r = (Rock *)p->data;
  PetscFunctionReturn(0);
}

/* the reactions of all motion groups in one reduction: f[g * dim + d] */
PetscErrorCode RiftRockGetReactions_Private(Rift rift, PetscReal f[])
{
  Rock     *r;
  PetscReal l[RIFT_MAX_GROUPS * RIFT_MAX_DIM];

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  for (PetscInt g = 0; g < RIFT_MAX_GROUPS; g++)
    for (PetscInt d = 0; d < rift->dim; d++) l[g * rift->dim + d] = r->react[g][d];
  PetscCallMPI(MPI_Allreduce(l, f, (PetscMPIInt)(RIFT_MAX_GROUPS * rift->dim), MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetReaction - the force the rest of the scene exerts on the particles of motion group g (RiftSetBody()),
 * from the last right-hand side: the sum of m (a - g) over the group (N; per unit thickness in 2D, N/m).
 *
 * An error without rock.
 *
 * @par Collective
 * on the Rift's communicator: a reduction.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[in]  g    the motion group, in [1, 8)
 * @param[out] f    the force, dim entries
 *
 * @par Options Database Keys
 * - `-rift_monitor_reaction <file>` - a CSV of the force on every motion group at every step
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetBody(), RIFTSCENECOMPRESSION
 */
PetscErrorCode RiftRockGetReaction(Rift rift, PetscInt g, PetscReal f[])
{
  PetscReal all[RIFT_MAX_GROUPS * RIFT_MAX_DIM];

  PetscFunctionBegin;
  PetscCheck(g > 0 && g < RIFT_MAX_GROUPS, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "Motion group %" PetscInt_FMT " must lie in [1, %d)", g, RIFT_MAX_GROUPS);
  PetscCall(RiftRockGetReactions_Private(rift, all));
  for (PetscInt d = 0; d < rift->dim; d++) f[d] = all[g * rift->dim + d];
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetSleepCount - the number of sleeping rock particles (all ranks) after the last sleep decision; 0
 * when rock does not sleep.
 *
 * An error without rock.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] n    sleeping particles
 *
 * @par Options Database Keys
 * - `-rift_rock_sleep` - see RiftRockSetSleep()
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockSetSleep()
 */
PetscErrorCode RiftRockGetSleepCount(Rift rift, PetscInt64 *n)
{
  Rock *r = NULL;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  *n = r->sleep ? r->nasleep : 0;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetCrackCounts - the rock particles broken in tension and in shear so far, over all ranks (broken
 * particles stay broken; debris does not count).
 *
 * An error without rock.
 *
 * @par Collective
 * on the Rift's communicator: a reduction.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] nt   particles broken in tension (or NULL)
 * @param[out] ns   particles broken in shear (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_monitor_cracks <file>` - a CSV of both at every step
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetDamage(), RiftRockSetFailure()
 */
PetscErrorCode RiftRockGetCrackCounts(Rift rift, PetscInt64 *nt, PetscInt64 *ns)
{
  Rock      *r;
  PetscInt64 l[2] = {0, 0}, g[2];

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  const PetscReal *dmg = RiftFieldArray(rift, r->fid_dmg);
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK) continue;
    if (dmg[2 * i] == RIFT_ROCK_TENSILE) l[0]++;
    if (dmg[2 * i] == RIFT_ROCK_SHEAR) l[1]++;
  }
  PetscCallMPI(MPI_Allreduce(l, g, 2, MPIU_INT64, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  if (nt) *nt = g[0];
  if (ns) *ns = g[1];
  PetscFunctionReturn(0);
}


/**
 * @brief RiftRockComputeEnergy - the elastic strain energy of the intact rock, sum V (P^2/(2K) + tau:tau/(4G)), and
 * the energy stored in the contact springs (J; per unit thickness in 2D), over all ranks.
 *
 * An error without rock; the contact energy is 0 without contact.
 *
 * @par Collective
 * on the Rift's communicator: reductions.
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] eel  the elastic energy (or NULL)
 * @param[out] ec   the contact energy (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_monitor_energy <file>` - a CSV of the energies at every step
 *
 * @par Level
 * intermediate
 *
 * @see RiftComputeEnergy()
 */
PetscErrorCode RiftRockComputeEnergy(Rift rift, PetscReal *eel, PetscReal *ec)
{
  Rock            *r;
  const PetscReal *x;
  PetscReal        l = 0, g, e = 0;
  PetscBool        has;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    if (rift->st->phase[i] != RIFT_PHASE_ROCK) continue;
    const PetscReal *xi = x + (size_t)i * rift->bs, *tau = xi + r->off_tau;
    if (RiftFieldArray(rift, r->fid_dmg)[2 * i] != RIFT_ROCK_INTACT) continue;
    const PetscReal rho = xi[rift->rhooff], P = RockPressure(r, rho);
    PetscReal       tt  = 0;
    if (rift->dim == 2) tt = tau[0] * tau[0] + tau[1] * tau[1] + 2 * tau[2] * tau[2] + tau[3] * tau[3];
    else tt = tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2] + 2 * (tau[3] * tau[3] + tau[4] * tau[4] + tau[5] * tau[5]);
    l += rift->st->mass[i] / rho * (P * P / (2 * r->K) + tt / (4 * r->G));
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscCallMPI(MPI_Allreduce(&l, &g, 1, MPIU_REAL, MPI_SUM, PetscObjectComm((PetscObject)rift)));
  PetscCall(RiftHasPhysics(rift, RIFTPHYSICSCONTACT, &has));
  if (has) PetscCall(RiftContactGetEnergy_Private(rift, &e));
  if (eel) *eel = g;
  if (ec) *ec = e;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetStress - the Cauchy stress (tension positive, Pa) of each owned particle, in local order: sigma =
 * tau - P I from the deviatoric stress and the pressure of the state; zero for particles that are not intact rock.
 *
 * An error without rock.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] sig  nlocal blocks of 2D xx, yy, xy, zz or 3D xx, yy, zz, xy, xz, yz (caller's array, nlocal * 4 or 6)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetFailureIndex(), RiftRockSetInitialStress(), RiftGetLocalSize()
 */
PetscErrorCode RiftRockGetStress(Rift rift, PetscReal sig[])
{
  Rock            *r;
  const PetscReal *x;
  const PetscInt   nt = rift->dim == 2 ? 4 : 6;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    const PetscReal *xi = x + (size_t)i * rift->bs;
    PetscReal       *s  = sig + (size_t)i * nt;
    for (PetscInt c = 0; c < nt; c++) s[c] = 0;
    if (rift->st->phase[i] != RIFT_PHASE_ROCK || RiftFieldArray(rift, r->fid_dmg)[2 * i] != RIFT_ROCK_INTACT) continue;
    const PetscReal P = RockPressure(r, xi[rift->rhooff]);
    for (PetscInt c = 0; c < nt; c++) s[c] = xi[r->off_tau + c];
    if (rift->dim == 2) s[0] -= P, s[1] -= P, s[3] -= P;
    else s[0] -= P, s[1] -= P, s[2] -= P;
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetFailureIndex - how close each owned intact rock particle is to failure (docs/physics.md §2).
 *
 * The index is the larger of sigma1/R_t (tension cut-off) and the Mohr-Coulomb ratio ((sigma1 - sigma3)/2)/(c cos phi -
 * (sigma1 + sigma3)/2 sin phi), with the reduced strengths c/K, R_t/K: 1 is the failure surface.  It is 0 for particles
 * that are not intact rock, and PETSC_MAX_REAL where the Mohr-Coulomb strength is not positive (tension beyond the
 * apex).  An error without rock.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] fi   nlocal values (caller's array)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetStress(), RiftRockSetFailure()
 */
PetscErrorCode RiftRockGetFailureIndex(Rift rift, PetscReal fi[])
{
  Rock            *r;
  const PetscReal *x;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  PetscCall(VecGetArrayRead(rift->X, &x));
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    const PetscReal *xi = x + (size_t)i * rift->bs;
    fi[i]               = 0;
    if (rift->st->phase[i] != RIFT_PHASE_ROCK || RiftFieldArray(rift, r->fid_dmg)[2 * i] != RIFT_ROCK_INTACT) continue;
    PetscReal s[3], tau, strength;
    FailureState(r, rift->dim, xi, xi[rift->rhooff], s, &tau, &strength);
    const PetscReal ft = r->Rt > 0 ? s[0] / r->Rt : (s[0] > 0 ? PETSC_MAX_REAL : 0);
    const PetscReal fs = strength > 0 ? tau / strength : PETSC_MAX_REAL;
    fi[i]              = PetscMax(ft, fs);
  }
  PetscCall(VecRestoreArrayRead(rift->X, &x));
  PetscFunctionReturn(0);
}

/* Before an output: the failure index of every owned particle (RiftRockGetFailureIndex: 0 off intact rock), capped
   at 10 so that the infinite index beyond the Mohr-Coulomb apex does not swamp a colour map (docs/design.md, output). */
static PetscErrorCode Output_Rock(RiftPhysics p)
{
  Rift  rift = p->rift;
  Rock *r    = (Rock *)p->data;

  PetscFunctionBegin;
  if (r->fid_fi < 0) PetscFunctionReturn(0);
  PetscReal *fi = RiftFieldArray(rift, r->fid_fi);
  PetscCall(RiftRockGetFailureIndex(rift, fi));
  for (PetscInt i = 0; i < rift->nlocal; i++) fi[i] = PetscMin(fi[i], 10.0);
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetBodies - the body and the motion group (RiftSetBody()) of each owned particle, in local order; -1
 * for particles that are not rock.
 *
 * An error without rock.
 *
 * @par Not collective
 *
 * @param[in]  rift  the Rift, after RiftSetUp()
 * @param[out] body  nlocal bodies (caller's array, or NULL)
 * @param[out] group nlocal motion groups (caller's array, or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetBody(), RiftRockGetDamage()
 */
PetscErrorCode RiftRockGetBodies(Rift rift, PetscInt body[], PetscInt group[])
{
  Rock *r;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  const PetscReal *bf = RiftFieldArray(rift, r->fid_body);
  for (PetscInt i = 0; i < rift->nlocal; i++) {
    const PetscBool rock = (PetscBool)(rift->st->phase[i] == RIFT_PHASE_ROCK);
    if (body) body[i] = rock ? (PetscInt)bf[2 * i] : -1;
    if (group) group[i] = rock ? (PetscInt)bf[2 * i + 1] : -1;
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftRockGetDamage - the damage of each owned particle, in local order: 0 not rock, 1 intact, 2 broken in
 * tension, 3 broken in shear, 4 debris (broken from the start, RIFT_BODY_DEBRIS).
 *
 * An error without rock.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift, after RiftSetUp()
 * @param[out] dmg  nlocal values (caller's array)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockGetCrackCounts(), RiftRockGetFailureIndex()
 */
PetscErrorCode RiftRockGetDamage(Rift rift, PetscInt dmg[])
{
  Rock *r;

  PetscFunctionBegin;
  PetscCall(RiftRockGetData_Private(rift, &r));
  const PetscReal *d = RiftFieldArray(rift, r->fid_dmg);
  for (PetscInt i = 0; i < rift->nlocal; i++) dmg[i] = rift->st->phase[i] == RIFT_PHASE_ROCK ? 1 + (PetscInt)d[2 * i] : 0;
  PetscFunctionReturn(0);
}

/* the relaxation pre-stage (docs/starts.md): failure off (unless -rift_relax_failure) and damping c on the free rock; off: as set */
static PetscErrorCode PreStage_Rock(RiftPhysics p, PetscBool on, PetscReal c)
{
  Rock *r = (Rock *)p->data;

  PetscFunctionBegin;
  if (on) {
    r->prestage_failure = r->failure, r->prestage_damping = r->damping;
    r->failure = p->rift->relax.failure ? r->failure : PETSC_FALSE, r->damping = c; /* -rift_relax_failure keeps it on */
  } else r->failure = r->prestage_failure, r->damping = r->prestage_damping;
  PetscFunctionReturn(0);
}

/**
 * @def RIFTPHYSICSROCK
 * @brief RIFTPHYSICSROCK - "rock": elastic-brittle SPH rock (docs/physics.md §2).
 *
 * The equation of state P = K (rho/rho0 - 1), the Jaumann rate of the deviatoric stress (the out-of-plane component
 * kept in 2D), Monaghan's artificial viscosity, the artificial stress of Monaghan (2000) / Gray, Monaghan & Swift
 * (2001), a kernel gradient correction, and Mohr-Coulomb failure with a tension cut-off that breaks every kernel bond
 * of the failed particle ("kernel broken").  Kernel bonds join intact particles of one body, not across a pre-cut
 * (RiftRockAddCut()) nor, in 2D, across broken rock between them (visibility).  Broken particles keep no stress and
 * move by contact (RIFTPHYSICSCONTACT); particles of a motion group g > 0 keep their velocity, carry stress, never fail,
 * and the force on them is the group's reaction (RiftRockGetReaction()).  It adds the state components "density" and
 * "stress" and the fields "damage" and "body" (and more for the correction and the coupling).
 *
 * @par Options Database Keys
 * - `-rift_rock_rho0`, `-rift_rock_E`, `-rift_rock_nu`, `-rift_rock_cohesion`, `-rift_rock_tensile`, `-rift_rock_friction`,
 *   `-rift_rock_strength_reduction` - the material (RiftRockSetMaterial(): the scene's, else 2650 kg/m^3, 6 GPa, 0.2,
 *   10 MPa, 3 MPa, 35 degrees, 1)
 * - `-rift_rock_alpha <the scene's, else 1>`, `-rift_rock_beta <the scene's, else 1>` - artificial viscosity
 * - `-rift_rock_artificial_stress <the scene's, else 0.3>` - artificial stress epsilon (0: off)
 * - `-rift_rock_artificial_stress_exponent <4>` - its exponent n
 * - `-rift_rock_correction <full>` - kernel gradient correction: none, velocity (of the velocity gradient) or full (also of the stress divergence)
 * - `-rift_rock_damping <the scene's, else 0>` - mass-proportional damping of free rock (1/s; RiftRockSetDamping())
 * - `-rift_rock_failure <the scene's, else true>` - failure (RiftRockSetFailure())
 * - `-rift_rock_visibility <true>` - no kernel bond between intact particles with broken rock between them (2D)
 * - `-rift_rock_visibility_keep <true>` - a bond hidden by broken rock stays broken when the broken particles move away
 * - `-rift_rock_clamp_mirror <false>` - mirror clamps on the faces the scene declared (RiftRockAddClampFace())
 * - `-rift_rock_sleep <the scene's, else false>` and `-rift_rock_sleep_*` - sleeping far-field rock (RiftRockSetSleep())
 * - `-rift_rock_artificial_stress_central <false>` - trial: the artificial stress's pair force along the pair only, torque-free
 * - `-rift_rock_continuity <kernel>` - trial: the density rate from the kernel sum, or as -rho tr L with L as -rift_rock_correction corrects it (corrected; symmetric with full)
 * - `-rift_rock_scalar_loop <false>`, `-rift_rock_generic_simd <false>` - the scalar, or the compiler-vectorised, pair loop instead of the hand-written AVX2 one (for comparison)
 * - `-rift_rock_mixed_precision <false>` - trial: float pair arithmetic in the vectorised loop (docs/performance.md: not adopted)
 *
 * @par Level
 * intermediate
 *
 * @see RiftRockSetMaterial(), RiftRockSetFailure(), RiftSetBody(), RIFTPHYSICSCONTACT, RIFTPHYSICSCOUPLING
 */
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Rock(RiftPhysics p)
{
  Rock *r = new Rock();

  PetscFunctionBegin;
  r->mat                 = {2650.0, 6e9, 0.2, 10e6, 3e6, 35.0, 1.0};
  r->alpha               = 1.0;
  r->beta                = 1.0;
  r->as_eps              = 0.3;
  r->as_n                = 4.0;
  r->failure             = PETSC_TRUE;
  r->visibility          = PETSC_TRUE;
  r->vis_keep            = PETSC_TRUE;
  r->damping             = 0;
  r->corr                = RIFT_ROCK_CORRECTION_FULL;
  r->continuity          = RIFT_ROCK_CONTINUITY_KERNEL;
  r->sleep               = PETSC_FALSE;
  r->sleep_eps           = 0.01;
  r->sleep_dist          = 12;
  r->sleep_every         = 5;
  r->sleep_nquiet        = 4;
  r->nasleep             = 0;
  p->data                = r;
  /* last: its prescribed-motion pass overwrites the rates of the platens, after every module added to them */
  for (RiftPhysicsType before : {RIFTPHYSICSGRAVITY, RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSCONTACT, RIFTPHYSICSCOUPLING}) PetscCall(RiftPhysicsSetRunAfter(p, before));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetMaterial_C", RiftRockSetMaterial_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockGetMaterial_C", RiftRockGetMaterial_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetFailure_C", RiftRockSetFailure_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetSleep_C", RiftRockSetSleep_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetViscosity_C", RiftRockSetViscosity_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetArtificialStress_C", RiftRockSetArtificialStress_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetDamping_C", RiftRockSetDamping_Rock));
  PetscCall(PetscObjectComposeFunction((PetscObject)p, "RiftRockSetInitialStress_C", RiftRockSetInitialStress_Rock));
  PetscCall(RockMirrorCompose_Private(p));
  p->ops->setfromoptions = SetFromOptions_Rock;
  p->ops->setup          = SetUp_Rock;
  p->ops->initialize     = Initialize_Rock;
  p->ops->prepare        = Prepare_Rock;
  p->ops->rhs            = RHS_Rock;
  p->ops->poststep       = PostStep_Rock;
  p->ops->view           = View_Rock;
  p->ops->output         = Output_Rock;
  p->ops->prestage       = PreStage_Rock;
  p->ops->destroy        = Destroy_Rock;
  PetscFunctionReturn(0);
}
