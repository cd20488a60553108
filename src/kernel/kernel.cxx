/* Smoothing kernels (docs/physics.md §1): registry and evaluation outside the hot loops. */
#include <rift/private/riftimpl.h>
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

/**
 * @def RIFTKERNELCUBIC
 * @brief RIFTKERNELCUBIC - "cubic": the cubic B-spline kernel (Monaghan & Lattanzio 1985), support 2h; the default
 * (docs/physics.md §1).
 *
 * @par Options Database Keys
 * - `-rift_kernel cubic` - select it
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetKernelType(), RIFTKERNELWENDLAND, RIFTKERNELQUINTIC
 */
static PetscErrorCode RiftKernelCreate_Cubic(RiftKernelFunctions *k)
{
  PetscFunctionBegin;
  k->support = RiftCubic<2>::support;
  k->W       = KW<RiftCubic>;
  k->dW      = KdW<RiftCubic>;
  PetscFunctionReturn(0);
}
/**
 * @def RIFTKERNELWENDLAND
 * @brief RIFTKERNELWENDLAND - "wendland": the Wendland C2 kernel (Wendland 1995), support 2h (docs/physics.md §1).
 *
 * @par Options Database Keys
 * - `-rift_kernel wendland` - select it
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetKernelType(), RIFTKERNELCUBIC, RIFTKERNELQUINTIC
 */
static PetscErrorCode RiftKernelCreate_Wendland(RiftKernelFunctions *k)
{
  PetscFunctionBegin;
  k->support = RiftWendland<2>::support;
  k->W       = KW<RiftWendland>;
  k->dW      = KdW<RiftWendland>;
  PetscFunctionReturn(0);
}
/**
 * @def RIFTKERNELQUINTIC
 * @brief RIFTKERNELQUINTIC - "quintic": the quintic B-spline kernel, support 3h (docs/physics.md §1).
 *
 * @par Options Database Keys
 * - `-rift_kernel quintic` - select it
 *
 * @par Level
 * intermediate
 *
 * @see RiftSetKernelType(), RIFTKERNELCUBIC, RIFTKERNELWENDLAND
 */
static PetscErrorCode RiftKernelCreate_Quintic(RiftKernelFunctions *k)
{
  PetscFunctionBegin;
  k->support = RiftQuintic<2>::support;
  k->W       = KW<RiftQuintic>;
  k->dW      = KdW<RiftQuintic>;
  PetscFunctionReturn(0);
}

/**
 * @brief RiftKernelRegister - adds a smoothing kernel that -rift_kernel and RiftSetKernelType() can select.
 *
 * create fills a RiftKernelFunctions: the support radius in units of h, and W(q), dW/dq for h = 1.  The built-in
 * kernels get inlined and vectorised pair loops; a user kernel is called through its function pointers, so it is
 * slower.  A name already registered is replaced.
 *
 * @par Not collective
 *
 * @param[in] name   the kernel's name
 * @param[in] create fills the kernel's functions
 *
 * @par Options Database Keys
 * - `-rift_kernel <name>` - selects it
 *
 * @par Level
 * advanced
 *
 * @see RiftSetKernelType(), RiftKernelEvaluate(), RiftKernelFunctions
 */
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

/**
 * @brief RiftKernelEvaluate - W(r) and dW/dr of the run's kernel at distance r, with the run's h (the largest of the
 * phases') and dimension.
 *
 * For use outside the hot loops (probes, monitors).  Valid after RiftSetSpacing().
 *
 * @par Not collective
 *
 * @param[in]  rift the Rift
 * @param[in]  r    the distance (m)
 * @param[out] W    W(r) (1/m^dim) (or NULL)
 * @param[out] dWdr dW/dr (1/m^(dim+1)) (or NULL)
 *
 * @par Options Database Keys
 * - `-rift_kernel <cubic>` - the kernel
 *
 * @par Level
 * advanced
 *
 * @see RiftSetKernelType(), RiftKernelRegister(), RiftGetSpacing()
 */
PetscErrorCode RiftKernelEvaluate(Rift rift, PetscReal r, PetscReal *W, PetscReal *dWdr)
{
  const PetscReal h = rift->h, q = r / h, hd = std::pow(h, (PetscReal)rift->dim);

  PetscFunctionBegin;
  if (W) *W = rift->kernel.f.W(q, rift->dim) / hd;
  if (dWdr) *dWdr = rift->kernel.f.dW(q, rift->dim) / (hd * h);
  PetscFunctionReturn(0);
}
