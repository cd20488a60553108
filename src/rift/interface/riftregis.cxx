/* The Rift package: class ids, log events, the registries, RiftInitializePackage() / RiftFinalizePackage(), RiftSceneRegister(). */
#include <rift/private/riftimpl.h>
#include <petsc/private/tsimpl.h>
#include <new>

PetscClassId  RIFT_CLASSID, RIFTPHYSICS_CLASSID;
PetscLogEvent RIFT_SetUp, RIFT_Solve, RIFT_RHS, RIFT_Neighbors, RIFT_Ghosts, RIFT_GhostUpdate, RIFT_Migrate, RIFT_Balance, RIFT_Output, RIFT_Monitor, RIFT_Checks, RIFT_Checkpoint;
PETSC_INTERN const char *const RiftPartitionTypes[];
const char *const RiftPartitionTypes[] = {"rcb", "dmda", "RiftPartitionType", "RIFT_PARTITION_", NULL};
PetscFunctionList RiftSceneList = NULL, RiftKernelList = NULL, RiftPhysicsList = NULL;
const char *const RiftPhases[] = {"water", "wall", "rock", "RiftPhase", "RIFT_PHASE_", NULL};
/** @cond PRIVATE  (Doxygen skips it: a static member of a class of riftimpl.h, which it does not read) */
thread_local const RiftKernelFunctions *RiftUserKernelRef::f = NULL;
/** @endcond */

static PetscBool RiftPackageInitialized = PETSC_FALSE;

/**
 * @brief RiftFinalizePackage - frees the registries of scenes, kernels and physics modules and marks the Rift package
 * as not initialized.
 *
 * RiftInitializePackage() registers it with PetscRegisterFinalize(), so PetscFinalize() calls it; a user program
 * does not need to.
 *
 * @par Not collective
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftInitializePackage()
 */
PetscErrorCode RiftFinalizePackage(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListDestroy(&RiftSceneList));
  PetscCall(PetscFunctionListDestroy(&RiftKernelList));
  PetscCall(PetscFunctionListDestroy(&RiftPhysicsList));
  RiftPackageInitialized = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftInitializePackage - registers the Rift classes, log events, scenes, kernels, physics modules and the
 * TS and TSAdapt types (TSRIFTKDK, TSADAPTRIFT).
 *
 * RiftCreate() and the Register functions call it, and calling it again does nothing, so a user program only needs
 * it to use TSRIFTKDK or TSADAPTRIFT without a Rift.  Call it after PetscInitialize().
 *
 * @par Not collective
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * developer
 *
 * @see RiftFinalizePackage(), RiftCreate(), RiftSceneRegister()
 */
PetscErrorCode RiftInitializePackage(void)
{
  PetscFunctionBegin;
  if (RiftPackageInitialized) PetscFunctionReturn(0);
  RiftPackageInitialized = PETSC_TRUE;
  PetscCall(TSInitializePackage());
  PetscCall(DMInitializePackage());
  PetscCall(PetscClassIdRegister("Rift", &RIFT_CLASSID));
  PetscCall(PetscClassIdRegister("RiftPhysics", &RIFTPHYSICS_CLASSID));
  PetscCall(PetscLogEventRegister("RiftSetUp", RIFT_CLASSID, &RIFT_SetUp));
  PetscCall(PetscLogEventRegister("RiftSolve", RIFT_CLASSID, &RIFT_Solve));
  PetscCall(PetscLogEventRegister("RiftRHS", RIFT_CLASSID, &RIFT_RHS));
  PetscCall(PetscLogEventRegister("RiftNeighbors", RIFT_CLASSID, &RIFT_Neighbors));
  PetscCall(PetscLogEventRegister("RiftGhosts", RIFT_CLASSID, &RIFT_Ghosts));
  PetscCall(PetscLogEventRegister("RiftGhostUpdate", RIFT_CLASSID, &RIFT_GhostUpdate));
  PetscCall(PetscLogEventRegister("RiftMigrate", RIFT_CLASSID, &RIFT_Migrate));
  PetscCall(PetscLogEventRegister("RiftBalance", RIFT_CLASSID, &RIFT_Balance));
  PetscCall(PetscLogEventRegister("RiftCheckpoint", RIFT_CLASSID, &RIFT_Checkpoint));
  PetscCall(PetscLogEventRegister("RiftOutput", RIFT_CLASSID, &RIFT_Output));
  PetscCall(PetscLogEventRegister("RiftMonitor", RIFT_CLASSID, &RIFT_Monitor));
  PetscCall(PetscLogEventRegister("RiftChecks", RIFT_CLASSID, &RIFT_Checks));
  PetscCall(RiftKernelRegisterAll());
  PetscCall(RiftPhysicsRegisterAll());
  PetscCall(RiftSceneRegisterAll());
  PetscCall(RiftTSRegisterAll());
  PetscCall(PetscRegisterFinalize(RiftFinalizePackage));
  PetscFunctionReturn(0);
}

/**
 * @brief RiftSceneRegister - adds a scene that -rift_scene and RiftSetSceneType() can select.
 *
 * The function runs in RiftSetUp() and builds the scene: it declares dimension, spacing, domain, physics modules and
 * materials (RiftSetDimension(), RiftSetSpacing(), RiftSetDomain(), RiftAddPhysics(), ...) and adds the particles
 * (RiftAddParticles(), RiftAddLatticeBox(), RiftAddWallLayers()); it may read options of its own.  A name already
 * registered is replaced.  tutorials/ex3_embed.cxx registers one.
 *
 * @par Not collective
 *
 * @param[in] name  the name of the scene
 * @param[in] setup the function that builds it
 *
 * @par Options Database Keys
 * - `-rift_scene <name>` - selects it
 *
 * @par Level
 * advanced
 *
 * @see RiftSetSceneType(), RiftSetUp(), RiftKernelRegister(), RiftPhysicsRegister()
 */
PetscErrorCode RiftSceneRegister(const char name[], PetscErrorCode (*setup)(Rift))
{
  PetscFunctionBegin;
  PetscCall(RiftInitializePackage());
  PetscCall(PetscFunctionListAdd(&RiftSceneList, name, setup));
  PetscFunctionReturn(0);
}
