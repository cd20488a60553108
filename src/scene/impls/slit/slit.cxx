/* A pressurised pre-cut slit in an elastic block (issue 5; docs/validation.md "Pressurised slit / KGD"):
   a straight crack of half-length a along y = 0 (RiftRockAddCut, zero aperture, no bond across it)
   whose faces carry the net pressure p, in the middle of a square block of side S = block * a with
   free edges (plane strain).  Failure is off and the rock is damped (mass-proportional, dynamic
   relaxation), so the block settles to the static opening of Sneddon's crack (the KGD profile)
       w(x) = (4 p / E') sqrt(a^2 - x^2),   E' = E / (1 - nu^2).
   The defaults are the state of the toughness-dominated KGD reference at t = 10 s
   (hydrofrac_kgd_toughness_dominated.csv: l = 4.335 m, p = 2.71e5 Pa, E = 30 GPa, nu = 0.25).
   The lattice puts the cut between two rows and its tips between two columns. */
#include <rift/private/riftimpl.h>
#include <cmath>

/**
 * @def RIFTSCENESLIT
 * @brief RIFTSCENESLIT - "slit": a pressurised pre-cut slit in an elastic block, the check of Sneddon's crack opening
 * (the KGD profile).
 *
 * A straight crack of half-length a along y = 0 (RiftRockAddCut(): zero aperture, no bond across it) whose faces carry
 * the net pressure p, in the middle of a square block of side S = block a with free edges (plane strain).  Failure is
 * off and the rock is damped (RiftRockSetDamping(), dynamic relaxation), so the block settles to the static opening
 * w(x) = (4 p/E') sqrt(a^2 - x^2), E' = E/(1 - nu^2).  The lattice puts the cut between two rows and its tips between
 * two columns.  dp = a/na, h/dp 1.3; rho 2700 kg/m^3, E 30 GPa, nu 0.25 (the toughness-dominated KGD reference at t =
 * 10 s), no artificial stress, rock viscosity 0.1/0.1.  Module: rock.
 *
 * @par Options Database Keys
 * - `-rift_slit_half_length <4.335>` - half-length a of the slit (m)
 * - `-rift_slit_pressure <2.71e5>` - net pressure p on the faces (Pa)
 * - `-rift_slit_block <10>` - side of the square block in units of a (at least 3)
 * - `-rift_slit_na <10>` - resolution a/dp (at least 2)
 * - `-rift_slit_damping <-1>` - damping in units of c_s/S (negative: 4 pi, about critical for the lowest modes)
 * - `-rift_slit_tmax <-1>` - default final time in units of S/c_p (negative: 15)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex12_slit.cxx
 *
 * @see RiftRockAddCut(), RiftRockSetDamping(), RIFTSCENEHYDROFRAC
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Slit(Rift rift)
{
  PetscReal        a = 4.335, p = 2.71e5, block = 10, hfac = 1.3, damp = -1, tmax = -1;
  PetscInt         na = 10;
  RiftRockMaterial m    = {2700.0, 30e9, 0.25, 0, 0, 30.0, 1.0};
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift pressurised slit scene", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_slit_half_length", "Half-length a of the slit (m)", "RIFTSCENESLIT", a, &a, NULL));
  PetscCall(PetscOptionsReal("-rift_slit_pressure", "Net pressure p on the slit faces (Pa)", "RIFTSCENESLIT", p, &p, NULL));
  PetscCall(PetscOptionsReal("-rift_slit_block", "Side of the square block in units of a", "RIFTSCENESLIT", block, &block, NULL));
  PetscCall(PetscOptionsInt("-rift_slit_na", "Resolution a/dp", "RIFTSCENESLIT", na, &na, NULL));
  PetscCall(PetscOptionsReal("-rift_slit_damping", "Damping c of the relaxation in units of c_s / S (negative: 4 pi, about critical for the lowest modes)", "RIFTSCENESLIT", damp, &damp, NULL));
  PetscCall(PetscOptionsReal("-rift_slit_tmax", "Default final time in units of S / c_p (negative: 15)", "RIFTSCENESLIT", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(a > 0 && p > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_slit_half_length %g and -rift_slit_pressure %g must be positive", (double)a, (double)p);
  PetscCheck(na >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_slit_na %" PetscInt_FMT " must be at least 2 (particles along the half-slit)", na);
  PetscCheck(block >= 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_slit_block %g must be at least 3 (the block must be much larger than the slit)", (double)block);

  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, a / na, hfac));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftRockSetArtificialStress(rift, 0.0)); /* a stress measurement (docs/rock.md, Artificial stress) */
  PetscCall(RiftRockSetViscosity(rift, 0.1, 0.1));  /* the mass damping relaxes; alpha = 1 overdamps particle-scale modes near the tips */
  RiftRockMaterial mo;
  PetscCall(RiftRockGetMaterial(rift, &mo));
  PetscReal dp, h;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  /* whole particles: the cut between rows, its tips between columns, the block centred */
  const PetscInt  nh = (PetscInt)std::floor(a / dp + 0.5), nb = (PetscInt)std::ceil(0.5 * block * a / dp);
  PetscCheck(nh >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_dp %g leaves fewer than 2 particles along the half-slit a = %g", (double)dp, (double)a);
  const PetscReal al = nh * dp, S = 2 * nb * dp;
  const PetscReal G = mo.E / (2 * (1 + mo.nu)), K = mo.E / (3 * (1 - 2 * mo.nu)), cs = std::sqrt(G / mo.rho0), cp = std::sqrt((K + 4 * G / 3) / mo.rho0);
  PetscCall(RiftRockSetDamping(rift, (damp < 0 ? 4 * M_PI : damp) * cs / S));
  PetscCall(RiftSetDefaultFinalTime(rift, (tmax < 0 ? 15 : tmax) * S / cp));
  {
    const PetscReal lo[2] = {-0.5 * S - 4 * h, -0.5 * S - 4 * h}, hi[2] = {0.5 * S + 4 * h, 0.5 * S + 4 * h};
    PetscCall(RiftSetDomain(rift, lo, hi));
  }
  {
    const PetscReal lo[2] = {-0.5 * S, -0.5 * S}, hi[2] = {0.5 * S, 0.5 * S}, x0[2] = {-al, 0}, x1[2] = {al, 0};
    PetscCall(RiftSetBody(rift, 0, 0));
    PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, lo, hi, NULL));
    PetscCall(RiftRockAddCut(rift, x0, x1, p));
  }
  PetscFunctionReturn(0);
}
