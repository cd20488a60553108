/* Install test: a minimal program embedding an installed Rift (built by make with rift.mk, by
   CMake with find_package(Rift) and by hand with pkg-config).  Runs 3 steps of a small tank. */
#include <rift.h>

static const char help[] = "Embed an installed Rift: a small tank, a few steps.\n";

/* Default an option unless the command line gave it. */
static PetscErrorCode SetDefaultOption(const char name[], const char value[])
{
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasName(NULL, NULL, name, &set));
  if (!set) PetscCall(PetscOptionsSetValue(NULL, name, value));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Rift     rift;
  PetscInt n;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(SetDefaultOption("-rift_tank_nh", "6"));
  PetscCall(SetDefaultOption("-ts_max_steps", "3"));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, "tank"));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSolve(rift));
  PetscCall(RiftGetGlobalSize(rift, &n));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "embed ok: %" PetscInt_FMT " particles\n", n));
  PetscCall(RiftDestroy(&rift));
  PetscCall(PetscFinalize());
  return 0;
}
