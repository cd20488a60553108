/* RiftPhysics: the registry of physics modules and their life cycle.  An implementation
   (src/physics/impls/<type>) only fills the ops table. */
#include <riftimpl.h>

PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Water(RiftPhysics);
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Wall(RiftPhysics);
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Gravity(RiftPhysics);
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Rock(RiftPhysics);
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Contact(RiftPhysics);
PETSC_INTERN PetscErrorCode RiftPhysicsCreate_Coupling(RiftPhysics);

/**
 * @brief RiftPhysicsRegister - adds a physics module type that scenes switch on with RiftAddPhysics().
 *
 * create fills the module's operations table (set-up, right-hand side, post-step, stable step, ...; see the
 * implementations in src/physics/impls/ and include/riftimpl.h): a module is written against Rift's private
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
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, RIFTPHYSICSWATER, RiftPhysicsCreate_Water));
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, RIFTPHYSICSWALL, RiftPhysicsCreate_Wall));
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, RIFTPHYSICSGRAVITY, RiftPhysicsCreate_Gravity));
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, RIFTPHYSICSROCK, RiftPhysicsCreate_Rock));
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, RIFTPHYSICSCONTACT, RiftPhysicsCreate_Contact));
  PetscCall(PetscFunctionListAdd(&RiftPhysicsList, RIFTPHYSICSCOUPLING, RiftPhysicsCreate_Coupling));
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

PetscErrorCode RiftPhysicsDestroy_Private(RiftPhysics *p)
{
  PetscFunctionBegin;
  if (!*p) PetscFunctionReturn(0);
  if ((*p)->ops->destroy) PetscCall((*(*p)->ops->destroy)(*p));
  PetscCall(PetscHeaderDestroy(p));
  PetscFunctionReturn(0);
}
