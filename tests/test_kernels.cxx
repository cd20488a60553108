static const char help[] = "Kernel normalisation: every registered kernel integrates to one over its support in 2D and 3D,\n"
                           "and its derivative integrates back to W(0).\n";
/* Composite Simpson's rule in q = r/h (h = 1): int_0^s 2 pi q W dq (2D) and int_0^s 4 pi q^2 W dq (3D) must be 1,
   and -int_0^s dW/dq dq must equal W(0) - W(s) = W(0).  The quintic spline's 3D constant was once Liu & Liu's
   printed 3/(359 pi) instead of the exact 1/(120 pi): 0.28 % too much mass. */
#include <rift.h>
#include <cmath>

int main(int argc, char **argv)
{
  const char *names[] = {RIFTKERNELCUBIC, RIFTKERNELWENDLAND, RIFTKERNELQUINTIC};
  PetscInt    fails   = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(RiftInitializePackage());
  for (const char *name : names) {
    PetscErrorCode (*create)(RiftKernelFunctions *);
    RiftKernelFunctions k;
    PetscCall(PetscFunctionListFind(RiftKernelList, name, &create));
    PetscCheck(create, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "kernel %s is not registered", name);
    PetscCall((*create)(&k));
    for (PetscInt dim = 2; dim <= 3; dim++) {
      const PetscInt n = 30000; /* even; the kernels are piecewise polynomials with breaks at q = 1, 2 (support/3 steps) */
      const PetscReal s = k.support, dq = s / n;
      PetscReal       mass = 0, dint = 0;
      for (PetscInt i = 0; i <= n; i++) {
        const PetscReal q = i * dq, wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2), shell = dim == 2 ? 2 * M_PI * q : 4 * M_PI * q * q;
        mass += wgt * shell * k.W(q, dim);
        dint += wgt * k.dW(q, dim);
      }
      mass *= dq / 3, dint *= dq / 3;
      const PetscReal w0 = k.W(0, dim), emass = PetscAbsReal(mass - 1), ed = PetscAbsReal(-dint - w0) / w0;
      const PetscBool ok = (PetscBool)(emass < 1e-9 && ed < 1e-9 && PetscAbsReal(k.W(s, dim)) < 1e-14);
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%-8s %" PetscInt_FMT "D: integral of W %.12f (error %.1e), -integral of dW/dq vs W(0) %.1e: %s\n", name, dim, (double)mass, (double)emass, (double)ed, ok ? "PASS" : "FAIL"));
      if (!ok) fails++;
    }
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", fails ? "kernel test: FAIL" : "kernel test: PASS"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
