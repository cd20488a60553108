/* Smoothing kernels (PHYSICS.md §1): registry and evaluation outside the hot loops. */
#include <riftimpl.h>
#include <cmath>

template <template <int> class K>
static PetscReal KW(PetscReal q, PetscInt dim)
{
  return dim == 2 ? K<2>::W(q) : K<3>::W(q);
}
template <template <int> class K>
static PetscReal KdW(PetscReal q, PetscInt dim)
{
  return dim == 2 ? K<2>::dW(q) : K<3>::dW(q);
}

static PetscErrorCode RiftKernelCreate_Cubic(RiftKernelFunctions *k)
{
  PetscFunctionBegin;
  k->support = RiftCubic<2>::support;
  k->W       = KW<RiftCubic>;
  k->dW      = KdW<RiftCubic>;
  PetscFunctionReturn(0);
}
static PetscErrorCode RiftKernelCreate_Wendland(RiftKernelFunctions *k)
{
  PetscFunctionBegin;
  k->support = RiftWendland<2>::support;
  k->W       = KW<RiftWendland>;
  k->dW      = KdW<RiftWendland>;
  PetscFunctionReturn(0);
}
static PetscErrorCode RiftKernelCreate_Quintic(RiftKernelFunctions *k)
{
  PetscFunctionBegin;
  k->support = RiftQuintic<2>::support;
  k->W       = KW<RiftQuintic>;
  k->dW      = KdW<RiftQuintic>;
  PetscFunctionReturn(0);
}

/*@C
  RiftKernelRegister - adds a kernel selectable with -rift_kernel.  Built-in kernels get an
  inlined pair loop; user kernels are called through the function pointers.
@*/
PetscErrorCode RiftKernelRegister(const char name[], PetscErrorCode (*create)(RiftKernelFunctions *))
{
  PetscFunctionBegin;
  PetscCall(RiftInitializePackage());
  PetscCall(PetscFunctionListAdd(&RiftKernelList, name, create));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftKernelRegisterAll(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListAdd(&RiftKernelList, RIFTKERNELCUBIC, RiftKernelCreate_Cubic));
  PetscCall(PetscFunctionListAdd(&RiftKernelList, RIFTKERNELWENDLAND, RiftKernelCreate_Wendland));
  PetscCall(PetscFunctionListAdd(&RiftKernelList, RIFTKERNELQUINTIC, RiftKernelCreate_Quintic));
  PetscFunctionReturn(0);
}

PetscErrorCode RiftKernelSetType_Private(Rift rift, const char type[])
{
  PetscErrorCode (*create)(RiftKernelFunctions *);
  PetscBool same;

  PetscFunctionBegin;
  PetscCheck(!rift->dp || !rift->nstaged_global, PetscObjectComm((PetscObject)rift), PETSC_ERR_ORDER, "Choose the kernel before the scene adds particles");
  PetscCall(PetscFunctionListFind(RiftKernelList, type, &create));
  PetscCheck(create, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown Rift kernel '%s': use cubic, wendland, quintic or one registered with RiftKernelRegister()", type);
  PetscCall(PetscMemzero(&rift->kernel, sizeof(rift->kernel)));
  PetscCall((*create)(&rift->kernel.f));
  PetscCheck(rift->kernel.f.support > 0 && rift->kernel.f.W && rift->kernel.f.dW, PetscObjectComm((PetscObject)rift), PETSC_ERR_ARG_WRONG, "Kernel '%s' must set a positive support and both W and dW", type);
  PetscCall(PetscStrncpy(rift->kernel.name, type, sizeof(rift->kernel.name)));
  rift->kernel.kind = RIFT_KERNEL_USER;
  PetscCall(PetscStrcmp(type, RIFTKERNELCUBIC, &same));
  if (same) rift->kernel.kind = RIFT_KERNEL_CUBIC;
  PetscCall(PetscStrcmp(type, RIFTKERNELWENDLAND, &same));
  if (same) rift->kernel.kind = RIFT_KERNEL_WENDLAND;
  PetscCall(PetscStrcmp(type, RIFTKERNELQUINTIC, &same));
  if (same) rift->kernel.kind = RIFT_KERNEL_QUINTIC;
  if (rift->dp > 0) PetscCall(RiftSetSpacing(rift, rift->dp, rift->hfac)); /* new support radius */
  PetscFunctionReturn(0);
}

/*@
  RiftKernelEvaluate - W(r) and dW/dr for the run's kernel, h and dimension.
@*/
PetscErrorCode RiftKernelEvaluate(Rift rift, PetscReal r, PetscReal *W, PetscReal *dWdr)
{
  const PetscReal h = rift->h, q = r / h, hd = std::pow(h, (PetscReal)rift->dim);

  PetscFunctionBegin;
  if (W) *W = rift->kernel.f.W(q, rift->dim) / hd;
  if (dWdr) *dWdr = rift->kernel.f.dW(q, rift->dim) / (hd * h);
  PetscFunctionReturn(0);
}
