static const char help[] = "Only what the scene calls for: a water scene registers only its fields and runs only the\n"
                           "events of its modules; a scene without walls sets up no wall module; a dry rock scene has no\n"
                           "water field, array or event; an elastic one (no cracking) has no contact module.\n";
/* Asserts, for the dam break (water + wall + gravity) and a wall-less user scene (water + gravity):
   the exact set of swarm fields, that fields of other physics (stress, damage, wallstate) do not
   exist, and that every Rift physics event of an inactive module has a zero count in its log stage. */
#include <rift/private/riftimpl.h>
#include <set>
#include <string>

static PetscErrorCode SceneDrop(Rift rift)
{
  PetscReal lo[2] = {-1, -3}, hi[2] = {1, 1.5}, g[2] = {0, -9.81}, blo[2] = {-0.2, 0}, bhi[2] = {0.2, 0.4};

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, 0.05, 1.5));
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetGravity(rift, g));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSWATER));
  PetscCall(RiftWaterSetReference(rift, 1000.0, 20.0));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_WATER, blo, bhi, NULL));
  PetscFunctionReturn(0);
}

/* a dry scene with cracking: rock blocks on fixed rock, contact and gravity, no water */
static PetscErrorCode SceneDry(Rift rift)
{
  PetscReal lo[2] = {-0.2, -0.2}, hi[2] = {1.2, 1.2}, g[2] = {0, -9.81}, flo[2] = {0, 0}, fhi[2] = {1, 0.2}, blo[2] = {0.3, 0.2}, bhi[2] = {0.7, 0.6};

  PetscFunctionBegin;
  PetscCall(RiftSetDimension(rift, 2));
  PetscCall(RiftSetSpacing(rift, 0.05, 1.3));
  PetscCall(RiftSetDomain(rift, lo, hi));
  PetscCall(RiftSetGravity(rift, g));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSROCK));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSCONTACT));
  PetscCall(RiftAddPhysics(rift, RIFTPHYSICSGRAVITY));
  PetscCall(RiftSetBody(rift, 0, 1));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, flo, fhi, NULL));
  PetscCall(RiftSetBody(rift, 1, 0));
  PetscCall(RiftAddLatticeBox(rift, RIFT_PHASE_ROCK, blo, bhi, NULL));
  PetscFunctionReturn(0);
}

static PetscErrorCode Check(const char *scene, std::set<std::string> expect_phys, std::set<std::string> extra, PetscInt *fails)
{
  Rift          rift;
  DM            sw;
  PetscLogStage stage;
  char          sname[64];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(sname, sizeof(sname), "Scene_%s", scene));
  PetscCall(PetscLogStageRegister(sname, &stage));
  PetscCall(PetscLogStagePush(stage));
  PetscCall(RiftCreate(PETSC_COMM_WORLD, &rift));
  PetscCall(RiftSetSceneType(rift, scene));
  PetscCall(RiftSetFromOptions(rift));
  PetscCall(RiftSetUp(rift));
  {
    TS ts;
    PetscCall(RiftGetTS(rift, &ts));
    PetscCall(TSSetMaxSteps(ts, 5));
  }
  PetscCall(RiftSolve(rift));
  PetscCall(PetscLogStagePop());

  /* swarm fields: exactly DMSwarm's own, phase, mass and the state components of the modules */
  std::set<std::string> fields = {DMSwarmField_pid, DMSwarmField_rank, DMSwarmPICField_coor, DMSwarmPICField_cellid, "phase", "mass", "velocity", "density"};
  fields.insert(extra.begin(), extra.end());
  std::set<std::string> have;
  {
    std::string names(rift->swarmfieldnames), tok;
    for (char c : names + " ")
      if (c == ' ') { if (!tok.empty()) have.insert(tok); tok.clear(); }
      else tok += c;
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: swarm fields %s: %s\n", scene, rift->swarmfieldnames, have == fields ? "PASS" : "FAIL"));
  if (have != fields) (*fails)++;
  PetscCall(RiftGetSwarm(rift, &sw));
  for (const char *absent : {"stress", "damage", "body", "contact", "acceleration", "wallstate", "pressure", "bond"}) {
    if (extra.count(absent)) continue;
    void          *ptr;
    PetscErrorCode ierr;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = DMSwarmGetField(sw, absent, NULL, NULL, &ptr);
    PetscCall(PetscPopErrorHandler());
    if (!ierr) {
      PetscCall(DMSwarmRestoreField(sw, absent, NULL, NULL, &ptr));
      (*fails)++;
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: no swarm field '%s': %s\n", scene, absent, ierr ? "PASS" : "FAIL"));
  }
  /* events: every registered physics type; active ones ran, others never did */
  { /* per-particle work arrays: the water pressure and wall state exist only with water */
    PetscBool wet = (PetscBool)(expect_phys.count(RIFTPHYSICSWATER) > 0), okaux = PETSC_TRUE, coupled = (PetscBool)(expect_phys.count(RIFTPHYSICSCOUPLING) > 0);
    PetscInt  nwork = 0;
    for (PetscInt a = 0; a < rift->nfield; a++) {
      PetscBool isp, isw, isf;
      if (rift->field[a].flags & RIFT_FIELD_INTEGRATED) continue;
      nwork++;
      PetscCall(PetscStrcmp(rift->field[a].name, "pressure", &isp));
      PetscCall(PetscStrcmp(rift->field[a].name, "wallstate", &isw));
      PetscCall(PetscStrcmp(rift->field[a].name, "fluidpressure", &isf));
      if ((isp || isw) && !wet) okaux = PETSC_FALSE;
      if (isf && !coupled) okaux = PETSC_FALSE;
    }
    if (!okaux) (*fails)++;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %" PetscInt_FMT " per-particle fields besides the state, no water fields without water: %s\n", scene, nwork, okaux ? "PASS" : "FAIL"));
  }
  { /* the contact springs and the bonds kept hidden by cracks live in sparse pair stores, there only in a scene that
       cracks (here the scenes with contact; the elastic plates have neither) */
    const PetscBool       contact = (PetscBool)(expect_phys.count(RIFTPHYSICSCONTACT) > 0);
    std::set<std::string> want, got;
    if (contact) want = {"contact", "rock_hidden"};
    for (PetscInt p = 0; p < rift->npairstore; p++) got.insert(rift->st->pairs[p].name);
    const PetscBool ok = (PetscBool)(got == want && (PetscInt)got.size() == rift->npairstore);
    if (!ok) (*fails)++;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %" PetscInt_FMT " pair store(s)%s: %s\n", scene, rift->npairstore, contact ? " (contact springs, kept hidden bonds)" : "", ok ? "PASS" : "FAIL"));
  }
  for (const char *t : {RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSGRAVITY, RIFTPHYSICSROCK, RIFTPHYSICSCONTACT, RIFTPHYSICSCOUPLING}) {
    PetscLogEvent      ev;
    PetscEventPerfInfo info;
    PetscBool          active = (PetscBool)(expect_phys.count(t) > 0), has;
    PetscCall(RiftPhysicsGetLogEvent(t, &ev));
    PetscCall(PetscLogEventGetPerfInfo(stage, ev, &info));
    PetscCall(RiftHasPhysics(rift, t, &has));
    const PetscBool ok = (PetscBool)(active ? (info.count > 0 && has) : (info.count == 0 && !has));
    if (!ok) (*fails)++;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: module %s %s, its event ran %d times: %s\n", scene, t, has ? "set up" : "absent", info.count, ok ? "PASS" : "FAIL"));
  }
  PetscCall(RiftDestroy(&rift));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscInt fails = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscLogDefaultBegin());
  PetscCall(RiftSceneRegister("drop", SceneDrop));
  PetscCall(PetscOptionsSetValue(NULL, "-rift_dambreak_nx", "8"));
  PetscCall(RiftSceneRegister("dry", SceneDry));
  PetscCall(PetscOptionsSetValue(NULL, "-rift_plate_nh", "4"));
  PetscCall(Check(RIFTSCENEDAMBREAK, {RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSGRAVITY}, {}, &fails));
  PetscCall(Check("drop", {RIFTPHYSICSWATER, RIFTPHYSICSGRAVITY}, {}, &fails));
  /* dry rock without cracking (elastic plate): no contact, no water; dry rock with contact */
  PetscCall(Check(RIFTSCENEPLATE, {RIFTPHYSICSROCK}, {"stress", "damage", "body", "kernelcorrection"}, &fails));
  PetscCall(Check("dry", {RIFTPHYSICSROCK, RIFTPHYSICSCONTACT, RIFTPHYSICSGRAVITY}, {"stress", "damage", "body", "kernelcorrection"}, &fails));
  /* water and rock: the coupling module joins them (and runs), no contact without cracking */
  PetscCall(PetscOptionsSetValue(NULL, "-rift_waterplate_nt", "3"));
  PetscCall(Check(RIFTSCENEWATERPLATE, {RIFTPHYSICSWATER, RIFTPHYSICSWALL, RIFTPHYSICSROCK, RIFTPHYSICSGRAVITY, RIFTPHYSICSCOUPLING}, {"stress", "damage", "body", "acceleration", "kernelcorrection"}, &fails));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "test_modules: %s\n", fails ? "FAIL" : "PASS"));
  PetscCall(PetscFinalize());
  return fails ? 1 : 0;
}
