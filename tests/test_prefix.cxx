static const char help[] = "Two Rift objects in one program, configured apart by their options prefixes (RiftSetOptionsPrefix):\n"
                           "the scene, the physics modules and the TS of each read only their own options.\n";
/* Four Rifts in one program: a_ and c_ (made with RiftAppendOptionsPrefix) get the same tank, b_ and d_ the same
   dam break, b_ with another water viscosity (a module option).  Asserts: each object's scene, particle count, TS
   prefix and number of steps are its own; an unprefixed -ts_max_steps reaches none of them; a_ and c_ end in the same
   state bit for bit; b_ and d_ differ (the module read its prefixed option) and have the same particles. */
#include <rift.h>
#include "testcheck.h"
#include <cstring>
#include <vector>

typedef struct {
  Rift                   rift;
  PetscInt               n, steps;
  std::vector<PetscReal> state;
} Run;

static PetscErrorCode Make(const char prefix[], PetscBool append, Run *r)
{
  TS               ts;
  const char      *tp, *rp;
  const PetscReal *x;
  PetscInt         bs, nl;
  PetscBool        same;

  PetscFunctionBegin;
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &r->rift));
  if (append) { /* the prefix in two pieces: "c" then "_" */
    char head[8] = {prefix[0], 0};
    PetscCall(RiftSetOptionsPrefix(r->rift, head));
    PetscCall(RiftAppendOptionsPrefix(r->rift, prefix + 1));
  } else PetscCall(RiftSetOptionsPrefix(r->rift, prefix));
  PetscCall(RiftGetOptionsPrefix(r->rift, &rp));
  PetscCall(PetscStrcmp(rp, prefix, &same));
  PetscCheck(same, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "RiftGetOptionsPrefix gave %s, not %s", rp, prefix);
  PetscCall(RiftSetFromOptions(r->rift));
  PetscCall(RiftSolve(r->rift));
  PetscCall(RiftGetTS(r->rift, &ts));
  PetscCall(TSGetOptionsPrefix(ts, &tp));
  PetscCall(PetscStrcmp(tp, prefix, &same));
  PetscCheck(same, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "the TS of Rift %s has the prefix %s", prefix, tp);
  PetscCall(RiftGetStepNumber(r->rift, &r->steps));
  PetscCall(RiftGetGlobalSize(r->rift, &r->n));
  PetscCall(RiftGetLocalSize(r->rift, &nl));
  PetscCall(RiftGetStateLayout(r->rift, &bs, NULL, NULL, NULL));
  PetscCall(RiftGetState(r->rift, &x));
  r->state.assign(x, x + (size_t)nl * bs);
  PetscCall(RiftRestoreState(r->rift, &x));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Run         a, b, c, d;
  PetscInt    fails = 0;
  RiftSceneType ta, tb;
  PetscBool   same;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsInsertString(NULL, "-ts_max_steps 1 -rift_scene channel "
                                           "-a_rift_scene tank -a_rift_tank_nh 8 -a_ts_max_steps 3 "
                                           "-c_rift_scene tank -c_rift_tank_nh 8 -c_ts_max_steps 3 "
                                           "-b_rift_scene dambreak -b_rift_dambreak_nx 10 -b_ts_max_steps 6 -b_rift_water_alpha 0.5 "
                                           "-d_rift_scene dambreak -d_rift_dambreak_nx 10 -d_ts_max_steps 6"));
  PetscCall(Make("a_", PETSC_FALSE, &a));
  PetscCall(Make("b_", PETSC_FALSE, &b));
  PetscCall(Make("c_", PETSC_TRUE, &c));
  PetscCall(Make("d_", PETSC_FALSE, &d));
  PetscCall(RiftGetSceneType(a.rift, &ta));
  PetscCall(RiftGetSceneType(b.rift, &tb));
  PetscCall(PetscStrcmp(ta, RIFTSCENETANK, &same));
  PetscCall(Expect(same, "a_ runs the tank (-a_rift_scene), not the unprefixed -rift_scene channel", &fails));
  PetscCall(PetscStrcmp(tb, RIFTSCENEDAMBREAK, &same));
  PetscCall(Expect(same, "b_ runs the dam break (-b_rift_scene)", &fails));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particles: a_ %" PetscInt_FMT ", b_ %" PetscInt_FMT ", c_ %" PetscInt_FMT ", d_ %" PetscInt_FMT "; steps %" PetscInt_FMT " %" PetscInt_FMT " %" PetscInt_FMT " %" PetscInt_FMT "\n", a.n, b.n, c.n, d.n, a.steps, b.steps, c.steps, d.steps));
  PetscCall(Expect((PetscBool)(a.steps == 3 && c.steps == 3 && b.steps == 6 && d.steps == 6), "each TS takes its own -<prefix>ts_max_steps (3, 6, 3, 6), not the unprefixed 1", &fails));
  PetscCall(Expect((PetscBool)(a.n == c.n && b.n == d.n && a.n != b.n), "a_ and c_ have the same particles, b_ and d_ the same, a_ and b_ not", &fails));
  {
    PetscInt ldiff[2] = {a.state != c.state, b.state.size() == d.state.size() && b.state != d.state}, gdiff[2];
    PetscCallMPI(MPI_Allreduce(ldiff, gdiff, 2, MPIU_INT, MPI_MAX, PETSC_COMM_WORLD));
    PetscCall(Expect((PetscBool)(gdiff[0] == 0), "a_ and c_ (the prefix set in two pieces) end in the same state bit for bit", &fails));
    PetscCall(Expect((PetscBool)(gdiff[1] == 1), "b_ and d_ differ: b_'s water module read -b_rift_water_alpha", &fails));
  }
  PetscCall(RiftDestroy(&a.rift));
  PetscCall(RiftDestroy(&b.rift));
  PetscCall(RiftDestroy(&c.rift));
  PetscCall(RiftDestroy(&d.rift));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s\n", fails ? "prefix test: FAIL" : "prefix test: PASS"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
