static const char help[] = "Module settings live in the modules (composed methods): a program's setting beats the scene's default,\n"
                           "a setter without its module is a clear error, and the modules run in their declared order.\n";
/* 1. The compression scene sets the rock material {E 6 GPa, ...}; a program that adds the rock module and sets
      E = 7.7 GPa before RiftSetUp() keeps its E (and the scene's other calls still act); without that call E is 6 GPa.
   2. RiftWaterSetReference() on a Rift without a water module fails with PETSC_ERR_ORDER.
   3. A user scene that adds rock, contact, water and gravity in that order runs gravity, water, contact, coupling,
      rock: every module's declared predecessors (RiftPhysicsSetRunAfter) come first, whatever the order of addition. */
#include <rift/private/riftimpl.h>
#include "testcheck.h"
#include <string>

static PetscErrorCode SceneReversed(Rift rift)
{
  PetscReal lo[2] = {-0.2, -0.2}, hi[2] = {1.2, 1.2}, g[2] = {0, -9.81}, rlo[2] = {0, 0}, rhi[2] = {1, 0.3}, wlo[2] = {0.2, 0.4}, whi[2] = {0.8, 0.7};

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, 0.05, 1.3));
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetGravity(rift, g));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER)); /* with rock: the coupling is added here */
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 20.0));
  PetscCall(RiftSetBody(rift, 0, 1));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, rlo, rhi, NULL));
  PetscCall(RiftSetBody(rift, 0, 0));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_WATER, wlo, whi, NULL));
  PetscFunctionReturn(0);
}

static PetscErrorCode CompressionE(PetscBool program, PetscReal *E)
{
  Rift             rift;
  RiftRockMaterial m;

  PetscFunctionBegin;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, RIFTSCENECOMPRESSION));
  PetscCall(RiftSetFromOptions(rift));
  if (program) {
    RiftRockMaterial mine = {2650.0, 7.7e9, 0.2, 10e6, 3e6, 35.0, 1.0};
    PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
    PetscCall(RiftRockSetMaterial(rift, &mine));
  }
  PetscCall(RiftSetUp(rift));
  PetscCall(RiftRockGetMaterial(rift, &m));
  *E = m.E;
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscInt  fails = 0;
  PetscReal E0, E1;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(CompressionE(PETSC_FALSE, &E0));
  PetscCall(CompressionE(PETSC_TRUE, &E1));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "compression scene: E %g Pa without the program's setting, %g Pa with it\n", (double)E0, (double)E1));
  PetscCall(Expect((PetscBool)(E0 == 6e9 && E1 == 7.7e9), "the program's RiftRockSetMaterial() before RiftSetUp() beats the scene's default", &fails));
  {
    Rift           rift;
    PetscErrorCode ierr;
    PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = RiftWaterSetReference(rift, 1000.0, 20.0);
    PetscCall(PetscPopErrorHandler());
    PetscCall(Expect((PetscBool)(ierr == PETSC_ERR_ORDER), "RiftWaterSetReference() without a water module is a PETSC_ERR_ORDER error", &fails));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = RiftCheckParticleBudget(rift, 1e12, "a test"); /* 1e12 particles: about 1 PB */
    PetscCall(PetscPopErrorHandler());
    PetscCall(Expect((PetscBool)(ierr == PETSC_ERR_ARG_OUTOFRANGE), "RiftCheckParticleBudget() refuses 1e12 particles before anything is allocated", &fails));
    PetscCall(RiftCheckParticleBudget(rift, 1e4, "a test"));
    PetscCall(Expect(PETSC_TRUE, "RiftCheckParticleBudget() lets 1e4 particles pass", &fails));
    PetscCall(RiftDestroy(&rift));
  }
  {
    Rift        rift;
    std::string order;
    PetscCall(RiftSceneRegister("reversed", SceneReversed));
    PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
    PetscCall(RiftSetSceneType(rift, "reversed"));
    PetscCall(RiftSetFromOptions(rift));
    PetscCall(RiftSetUp(rift));
    for (PetscInt k = 0; k < rift->nphys; k++) order += std::string(k ? "," : "") + ((PetscObject)rift->phys[k])->type_name;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "modules added as rock,contact,water(,coupling),gravity run as %s\n", order.c_str()));
    PetscCall(Expect((PetscBool)(order == "gravity,water,contact,coupling,rock"), "the declared order, whatever the order of addition", &fails));
    PetscCall(RiftDestroy(&rift));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", fails ? "settings test: FAIL" : "settings test: PASS"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
