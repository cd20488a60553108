/* Dam break through an elastic rubber gate (Antoci, Gallati & Sibilla 2007, Computers & Structures
   85, 879-890; the fluid-structure benchmark of docs/physics.md §5).

   A water column a wide and H high (default 0.1 x 0.14 m) stands at the left wall of a tank of
   length L_t and wall height H_t (default 0.5 x 0.2 m; Adami walls on the left, the floor and the
   right).  It is held on its right by a vertical rubber gate of thickness t (0.005 m) whose lower
   part, of free length l (0.079 m), is free; above it the same body continues up to the top of the
   tank walls as fixed rock (motion group 1: the clamp, bonded to the gate), which holds the water
   above the gate as the rigid wall of the experiment does.  The gate's lower end is at the floor
   level plus a gap (-rift_gate_gap, default 0): rock does not interact with the wall particles,
   so the free end slides over the floor without friction even at zero gap (a gap of one dp or more
   lets the water run under the gate before the release).  The floor continues right of the gate
   (dry), so the water flows out under the bending gate.

   Gravity acts from t = 0; the water starts hydrostatic, the rubber unstressed: the gate is
   released at t = 0 with the hydrostatic water behind it.

   Spacing dp = t/nt (-rift_gate_nt particles through the gate, default 4; the water column, the
   gate and the clamp share the lattice: the column and the free length are rounded to whole
   particles, the column's width and height to the nearest, the free length to the rows whose
   centres lie within l of the gate's lower end).  h/dp = 1.3 as the plate scenes.
   Rubber (options -rift_rock_rho0|E|nu override): rho 1100 kg/m^3, E 10 MPa, nu 0.4, elastic
   (failure off).  Water: rho0 1000, c0 = 10 sqrt(2 g H) (as the dam break; the rubber's
   c = sqrt((K + 4G/3)/rho) = 139 m/s sets the step anyway). */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <vector>

/**
 * @def RIFTSCENEGATE
 * @brief RIFTSCENEGATE - "gate": dam break through an elastic rubber gate (Antoci, Gallati & Sibilla 2007), the
 * fluid-structure benchmark of docs/physics.md §5.
 *
 * A hydrostatic water column a wide and H high stands at the left wall of a tank (Adami walls left, bottom and right)
 * and is held on its right by a vertical rubber gate of thickness t whose lower part, of free length l, is free;
 * above it the same body continues to the top of the tank walls as fixed rock (motion group 1, the clamp).  The gate's
 * free end is at the floor plus a gap; rock does not interact with the walls, so it slides over the floor without
 * friction.  Gravity acts from t = 0 and releases the gate.  dp = t/nt, h/dp 1.3; rubber rho 1100 kg/m^3, E 10 MPa,
 * nu 0.4, elastic, artificial stress 0.3; water c0 = 10 sqrt(2 g H).  Modules: water, wall, rock, gravity, and so
 * coupling.
 *
 * @par Options Database Keys
 * - `-rift_gate_width <0.1>` - width a of the water column (m)
 * - `-rift_gate_height <0.14>` - height H of the water column (m)
 * - `-rift_gate_length <0.079>` - free length l of the gate (m)
 * - `-rift_gate_thickness <0.005>` - thickness t of the gate (m)
 * - `-rift_gate_gap <0>` - gap between the floor and the gate's free end (m)
 * - `-rift_gate_tank_length <0.5>` - inner length of the tank (m)
 * - `-rift_gate_tank_height <0.2>` - height of the tank walls and top of the clamp (m)
 * - `-rift_gate_nt <4>` - particles through the gate's thickness, t/dp (at least 2)
 * - `-rift_gate_g <9.81>` - magnitude of gravity (m/s^2)
 * - `-rift_gate_tmax <0.4>` - default final time (s)
 *
 * @par Level
 * intermediate
 *
 * @par Tutorial
 * tutorials/ex11_gate.cxx
 *
 * @see RIFTSCENEDAMBREAK, RIFTSCENEWATERPLATE, RIFTPHYSICSCOUPLING
 */
PETSC_INTERN PetscErrorCode RiftSceneCreate_Gate(Rift rift)
{
  PetscReal        a = 0.1, H = 0.14, l = 0.079, t = 0.005, gap = 0, Lt = 0.5, Ht = 0.2, gmag = 9.81, tmax = 0.4, hfac = 1.3, eps = 0.3;
  PetscInt         nt = 4;
  RiftRockMaterial m    = {1100.0, 1e7, 0.4, 0, 0, 0, 1.0};
  MPI_Comm         comm = PetscObjectComm((PetscObject)rift);

  PetscFunctionBegin;
  PetscOptionsBegin(comm, ((PetscObject)rift)->prefix, "Rift elastic gate scene (Antoci et al. 2007)", "RiftScene");
  PetscCall(PetscOptionsReal("-rift_gate_width", "Width a of the water column (between the left wall and the gate)", "RIFTSCENEGATE", a, &a, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_height", "Height H of the water column", "RIFTSCENEGATE", H, &H, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_length", "Free length l of the gate (below the clamp)", "RIFTSCENEGATE", l, &l, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_thickness", "Thickness t of the gate", "RIFTSCENEGATE", t, &t, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_gap", "Gap between the floor and the gate's free end", "RIFTSCENEGATE", gap, &gap, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_tank_length", "Inner length of the tank (left wall to right wall)", "RIFTSCENEGATE", Lt, &Lt, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_tank_height", "Height of the tank walls (and top of the clamp)", "RIFTSCENEGATE", Ht, &Ht, NULL));
  PetscCall(PetscOptionsInt("-rift_gate_nt", "Particles through the gate's thickness (t/dp)", "RIFTSCENEGATE", nt, &nt, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_g", "Magnitude of gravity", "RIFTSCENEGATE", gmag, &gmag, NULL));
  PetscCall(PetscOptionsReal("-rift_gate_tmax", "Default final time", "RIFTSCENEGATE", tmax, &tmax, NULL));
  PetscOptionsEnd();
  PetscCheck(a > 0 && H > 0 && l > 0 && t > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Water column width %g, height %g, gate length %g and thickness %g must be positive (-rift_gate_width, -rift_gate_height, -rift_gate_length, -rift_gate_thickness)", (double)a, (double)H, (double)l, (double)t);
  PetscCheck(nt >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_gate_nt %" PetscInt_FMT " must be at least 2 (particles through the gate's thickness; 4 or more to resolve its bending)", nt);
  PetscCheck(gmag > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_gate_g %g must be positive", (double)gmag);
  PetscCheck(gap >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-rift_gate_gap %g must be non-negative", (double)gap);
  PetscCheck(gap + l < H, comm, PETSC_ERR_ARG_OUTOFRANGE, "The gate's free part reaches %g m (gap %g + length %g), at or above the water height %g: the clamp must hold the water above the gate; lower -rift_gate_length or raise -rift_gate_height", (double)(gap + l), (double)gap, (double)l, (double)H);
  PetscCheck(H < Ht, comm, PETSC_ERR_ARG_OUTOFRANGE, "Water height %g must lie below the tank wall height %g: raise -rift_gate_tank_height", (double)H, (double)Ht);

  const PetscReal dp0 = t / nt;
  PetscCheck(a >= 2 * dp0 && H >= 2 * dp0 && l >= 2 * dp0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Water column %g x %g and gate length %g must span at least two particles of dp = t/nt = %g: raise -rift_gate_nt", (double)a, (double)H, (double)l, (double)dp0);
  PetscCheck(Lt >= a + t + 10 * dp0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Tank length %g leaves no floor right of the gate (water column %g + gate %g + 10 dp = %g): raise -rift_gate_tank_length", (double)Lt, (double)a, (double)t, (double)(a + t + 10 * dp0));
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, dp0, hfac));
  {
    const PetscReal g[2] = {0, -gmag};
    PetscCall(RiftSetGravity(rift, g));
  }
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 10.0 * std::sqrt(2.0 * gmag * H)));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWALL));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftRockSetMaterial(rift, &m));
  PetscCall(RiftRockSetFailure(rift, PETSC_FALSE));
  PetscCall(RiftRockSetArtificialStress(rift, eps));
  PetscCall(RiftSetDefaultFinalTime(rift, tmax));

  PetscReal dp, h;
  PetscInt  nl;
  PetscCall(RiftGetSpacing(rift, &dp, &h));
  PetscCall(RiftGetNumLayers(rift, &nl));
  const PetscInt  nx = (PetscInt)std::floor(a / dp + 0.5), ny = (PetscInt)std::floor(H / dp + 0.5);
  const PetscReal ae = nx * dp, He = ny * dp; /* the column on the lattice */
  const PetscInt  nfree = (PetscInt)std::floor(l / dp + 0.5 - 1e-9), nrow = (PetscInt)std::floor((Ht - gap) / dp + 1e-9);
  PetscCheck(nfree < nrow && gap + nfree * dp < He, comm, PETSC_ERR_ARG_OUTOFRANGE, "On the lattice (dp %g) the gate's free part reaches %g m, at or above the water column (%g m) or the tank top (%g m): lower -rift_gate_length or -rift_gate_gap", (double)dp, (double)(gap + nfree * dp), (double)He, (double)Ht);
  /* headroom of half a wall height; open faces but the floor's, the side ones at the walls' outer surfaces (docs/boundaries.md) */
  const PetscReal margin = (nl + 2) * dp, lo[2] = {-nl * dp, -margin}, hi[2] = {Lt + nl * dp, 1.5 * Ht + margin};
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_XMIN, PETSC_TRUE));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_XMAX, PETSC_TRUE));
  PetscCall(RiftSetFaceOpen(rift, RIFT_FACE_YMAX, PETSC_TRUE));
  { /* the water column, hydrostatic */
    std::vector<PetscReal> x, p0;
    for (PetscInt j = 0; j < ny; j++)
      for (PetscInt i = 0; i < nx; i++) {
        const PetscReal y = (j + 0.5) * dp;
        x.push_back((i + 0.5) * dp), x.push_back(y);
        p0.push_back(1000.0 * gmag * (He - y));
      }
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_WATER, nx * ny, x.data(), NULL, p0.data()));
  }
  { /* the tank: left wall, floor, right wall */
    const PetscReal blo[2] = {0, 0}, bhi[2] = {Lt, Ht};
    PetscCall(RiftAddWallLayers(rift, blo, bhi, nl, 1 | 2 | 4, NULL));
  }
  { /* the gate (free) and the clamp above it (fixed), one body, one lattice column */
    std::vector<PetscReal> xf, xc;
    for (PetscInt j = 0; j < nrow; j++)
      for (PetscInt i = 0; i < nt; i++) {
        std::vector<PetscReal> &x = j < nfree ? xf : xc;
        x.push_back(ae + (i + 0.5) * dp), x.push_back(gap + (j + 0.5) * dp);
      }
    PetscCall(RiftSetBody(rift, 0, 0));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(xf.size() / 2), xf.data(), NULL, NULL));
    PetscCall(RiftSetBody(rift, 0, 1));
    PetscCall(RiftAddParticles(rift, RIFT_PHASE_ROCK, (PetscInt)(xc.size() / 2), xc.data(), NULL, NULL));
    PetscCall(RiftRockAddClampFace(rift, 1, 1, gap + (nfree + 0.5) * dp)); /* -rift_rock_clamp_mirror: through the held row */
  }
  PetscFunctionReturn(0);
}
