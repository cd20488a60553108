/* RiftPhysics: the registry of physics modules and their life cycle.  An implementation
   (src/physics/impls/<type>) only fills the ops table. */
#include <rift/private/riftimpl.h>

/* the built-in modules: one line each in modules.def */
#define RIFT_PHYSICS(name, create) PETSC_INTERN PetscErrorCode create(RiftPhysics);
#include "../impls/modules.def"
#undef RIFT_PHYSICS

/**
 * @brief RiftPhysicsRegister - adds a physics module type that scenes switch on with RiftAddPhysics().
 *
 * create fills the module's operations table (set-up, right-hand side, post-step, stable step, ...; see the
 * implementations in src/physics/impls/ and include/rift/private/riftimpl.h): a module is written against Rift's private
 * interface.  A name already registered is replaced.
 *
 * @par Not collective
 *
 * @param[in] name   the module's type name
 * @param[in] create fills the module
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftAddPhysics(), RiftPhysicsGetLogEvent(), RiftSceneRegister()
 */
PetscErrorCode RiftPhysicsRegister(const char name[], PetscErrorCode (*create)(RiftPhysics))
{
  PetscFunctionBegin;
  PetscCall(RiftInitializePackage());
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, name, create));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftPhysicsRegisterAll(void)
{
  PetscFunctionBegin;
#define RIFT_PHYSICS(name, create) PetscCall(PetscFunctionListAdd(&RiftPhysicsList, name, create));
#include "../impls/modules.def"
#undef RIFT_PHYSICS
  PetscFunctionReturn(0);
}

/**
 * @brief RiftPhysicsGetLogEvent - the log event of a physics module type, named Rift<Type> ("RiftWater", "RiftRock"),
 * registered on first use, so -log_view shows a row for every module that ran.
 *
 * @par Not collective
 *
 * @param[in]  type  the module's type
 * @param[out] event its log event
 *
 * @par Options Database Keys
 * - `-log_view` - shows the events
 *
 * @par Level
 * developer
 *
 * @see RiftPhysicsRegister()
 */
PetscErrorCode RiftPhysicsGetLogEvent(RiftPhysicsType type, PetscLogEvent *event)
{
  char ename[64];

  PetscFunctionBegin;
  PetscCall(RiftInitializePackage());
  PetscCall(PetscSNPrintf(ename, sizeof(ename), "Rift%c%s", type[0] >= 'a' && type[0] <= 'z' ? type[0] - 32 : type[0], type + 1));
  PetscCall(PetscLogEventGetId(ename, event));
  if (*event < 0) PetscCall(PetscLogEventRegister(ename, RIFTPHYSICS_CLASSID, event));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftPhysicsCreate_Private(Rift rift, const char type[], RiftPhysics *out)
{
  RiftPhysics p;
  PetscErrorCode (*create)(RiftPhysics);

  PetscFunctionBegin;
  PetscCall(PetscFunctionListFind(RiftPhysicsList, type, &create));
  PetscCheck(create, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown Rift physics module '%s': register it with RiftPhysicsRegister()", type);
  PetscCall(PetscHeaderCreate(p, RIFTPHYSICS_CLASSID, "RiftPhysics", "Rift physics module", "Rift", PetscObjectComm((PetscObject)rift), NULL, NULL));
  p->rift = rift;
  PetscCall(PetscObjectChangeTypeName((PetscObject)p, type));
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)p, ((PetscObject)rift)->prefix));
  PetscCall(RiftPhysicsGetLogEvent(type, &p->event));
  PetscCall((*create)(p));
  *out = p;
  PetscFunctionReturn(0);
}

/**
  @brief RiftPhysicsSetRunAfter - declares that a physics module runs after another one whenever both are present.

  Modules add to the same rates (accelerations, density rates), so the order they run in fixes every sum; the
  order is declared by each module in its create function, not numbered.  RiftSetUp() sorts the modules so that
  every declaration holds (a module that is absent is ignored); modules that declare nothing run first, and modules
  with no order between them keep the order in which they were added.  A cycle is an error.

  @par Logically collective

  @param[in] p     the module (in its create function)
  @param[in] type  the type of the module that must run before it

  @par Options Database Keys
  none

  @par Level
  developer

  @see RiftPhysicsRegister(), RiftAddPhysics()
*/
PetscErrorCode RiftPhysicsSetRunAfter(RiftPhysics p, RiftPhysicsType type)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(p, RIFTPHYSICS_CLASSID, 1);
  PetscCheck(p->nafter < RIFT_MAX_PHYSICS, PetscObjectComm((PetscObject)p), PETSC_ERR_ARG_OUTOFRANGE, "A module runs after at most %d others", RIFT_MAX_PHYSICS);
  PetscCall(PetscStrncpy(p->after[p->nafter++], type, sizeof(p->after[0])));
  PetscFunctionReturn(0);
}

/* The declared order (RiftPhysicsSetRunAfter): repeatedly the first module, in the order of addition, whose
   predecessors have all been placed, those that declare nothing before the others (so a module that declares
   nothing runs first, as it did with the old default priority 0, and before the rock's prescribed-motion pass).
   The same on every rank (same scene, same calls). */
PetscErrorCode RiftPhysicsSort_Private(Rift rift)
{
  const PetscInt n = rift->nphys;
  RiftPhysics    sorted[RIFT_MAX_PHYSICS];
  PetscBool      placed[RIFT_MAX_PHYSICS] = {PETSC_FALSE};

  PetscFunctionBegin;
  for (PetscInt m = 0; m < n; m++) {
    PetscInt pick = -1;
    for (PetscInt pass = 0; pass < 2 && pick < 0; pass++) /* first the modules that declare nothing (gravity, and a program's
                                                              undeclared module, as the old priority 0 ran them), then the rest */
    for (PetscInt k = 0; k < n && pick < 0; k++) {
      if (placed[k] || (pass == 0 && rift->phys[k]->nafter > 0)) continue;
      PetscBool ready = PETSC_TRUE;
      for (PetscInt a = 0; a < rift->phys[k]->nafter && ready; a++)
        for (PetscInt j = 0; j < n; j++) {
          PetscBool same;
          PetscCall(PetscObjectTypeCompare((PetscObject)rift->phys[j], rift->phys[k]->after[a], &same));
          if (same && !placed[j]) ready = PETSC_FALSE;
        }
      if (ready) pick = k;
    }
    PetscCheck(pick >= 0, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "The physics modules' declared order (RiftPhysicsSetRunAfter) has a cycle: check the modules' create functions");
    placed[pick] = PETSC_TRUE;
    sorted[m]    = rift->phys[pick];
  }
  for (PetscInt m = 0; m < n; m++) rift->phys[m] = sorted[m];
  PetscFunctionReturn(0);
}

/* The module of a type-specific setter (RiftRockSetMaterial &c.; sets) or getter: it must have been added, and a setter
   acts before RiftSetUp() completes (afterwards the module's derived values, moduli and reduced strengths, are fixed). */
PetscErrorCode RiftGetPhysicsOf_Private(Rift rift, RiftPhysicsType type, const char setter[], PetscBool sets, RiftPhysics *p)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCall(RiftGetPhysics(rift, type, p));
  PetscCheck(*p, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "%s() acts on the %s module, which this Rift does not have: call RiftAddPhysics(rift, \"%s\") first (a scene does so in its set-up; a program may too, before RiftSetUp(), to set values the scene must keep)", setter, type, type);
  PetscCheck(!sets || !rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "%s() sets up the %s module: call it before RiftSetUp() (in the scene, or in the program before RiftSetUp()), not during the run", setter, type);
  PetscFunctionReturn(0);
}

PetscErrorCode RiftPhysicsDestroy_Private(RiftPhysics *p)
{
  PetscFunctionBegin;
  if (!*p) PetscFunctionReturn(0);
  if ((*p)->ops->destroy) PetscCall((*(*p)->ops->destroy)(*p));
  PetscCall(PetscHeaderDestroy(p));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftAddPhysics - switches a physics module on: only the modules a scene adds run and own fields.
 *
 * Scenes call it; adding a module twice is harmless.  Adding the second of water and rock adds the
 * coupling module (RIFTPHYSICSCOUPLING) too, so the scene can set it up.  At most 16 modules.
 *
 * @par Collective
 * on the Rift's communicator: it creates the module.
 *
 * @param[in] rift the Rift, before RiftSetUp() completes
 * @param[in] type RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSGRAVITY, RIFTPHYSICSROCK, RIFTPHYSICSCONTACT,
 *                 RIFTPHYSICSCOUPLING or a type registered with RiftPhysicsRegister()
 *
 * @par Options Database Keys
 * none (each module reads its own in RiftSetUp())
 *
 * @par Level
 * intermediate
 *
 * @see RiftHasPhysics(), RiftGetPhysics(), RiftPhysicsRegister()
 */
PetscErrorCode RiftAddPhysics(Rift rift, RiftPhysicsType type)
{
  RiftPhysics p;
  PetscBool   has;

  PetscFunctionBegin;
  PetscCheck(!rift->setupcalled, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Physics modules are chosen before RiftSetUp() completes");
  PetscCall(RiftHasPhysics(rift, type, &has));
  if (has) PetscFunctionReturn(0);
  PetscCheck(rift->nphys < RIFT_MAX_PHYSICS, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_OUTOFRANGE, "At most %d physics modules", RIFT_MAX_PHYSICS);
  PetscCall(RiftPhysicsCreate_Private(rift, type, &p));
  rift->phys[rift->nphys++] = p;
  { /* water and rock together: the fluid-solid coupling (docs/physics.md §5), and only then; added with the second of
       the two, so that the scene can set it up (RiftCouplingSetRepulsion() &c.) */
    PetscBool w, r, c;
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSWATER, &w));
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSROCK, &r));
    PetscCall(RiftHasPhysics(rift, RIFTPHYSICSCOUPLING, &c));
    if (w && r && !c) PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCOUPLING));
  }
  PetscFunctionReturn(0);
}

/**
 * @brief RiftHasPhysics - whether the scene switched a physics module on.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[in]  type the module's type
 * @param[out] has  PETSC_TRUE when it is on
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftAddPhysics(), RiftGetPhysics()
 */
PetscErrorCode RiftHasPhysics(Rift rift, RiftPhysicsType type, PetscBool *has)
{
  RiftPhysics p;

  PetscFunctionBegin;
  PetscCall(RiftGetPhysics(rift, type, &p));
  *has = (PetscBool)(p != NULL);
  PetscFunctionReturn(0);
}

/**
 * @brief RiftGetPhysics - the physics module of a type, or NULL when it is not on.
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[in]  type the module's type
 * @param[out] p    the module, or NULL
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * advanced
 *
 * @see RiftAddPhysics(), RiftHasPhysics()
 */
PetscErrorCode RiftGetPhysics(Rift rift, RiftPhysicsType type, RiftPhysics *p)
{
  PetscFunctionBegin;
  *p = NULL;
  for (PetscInt k = 0; k < rift->nphys; k++) {
    PetscBool same;
    PetscCall(PetscObjectTypeCompare((PetscObject)rift->phys[k], type, &same));
    if (same) *p = rift->phys[k];
  }
  PetscFunctionReturn(0);
}
