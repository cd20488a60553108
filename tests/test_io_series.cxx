/* Test of the particle output series (src/io/series.cxx).

   Every rank contributes a different number of particles (rank 1 none), two steps are written
   (one 2-D, one 3-D), then rank 0 reopens the files with serial HDF5 and checks values, sizes,
   types and attributes, and the XDMF index.  Finally a NaN in a field must be refused with an
   error that names the field, particle and rank, and no file may appear for that step.

   Build (from the repository root):
     mpicxx -std=c++17 -O2 tests/test_io_series.cxx src/io/series.cxx -I include \
       -I/usr/lib/petscdir/petsc3.18/x86_64-linux-gnu-real/include -I/usr/include/hdf5/openmpi \
       -L/usr/lib/petscdir/petsc3.18/x86_64-linux-gnu-real/lib -lpetsc_real \
       -L/usr/lib/x86_64-linux-gnu/hdf5/openmpi -lhdf5 -o test_io_series
   Run: mpiexec -n 3 ./test_io_series [-dir DIR]   (DIR is created; default a fresh /tmp folder) */
#include <rift/private/riftio.h>

#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

static int         nfail = 0;
static std::string errmsg;

#define CHECK(cond, ...) \
  do { \
    if (!(cond)) { \
      ++nfail; \
      std::printf("test_io_series: FAIL (line %d): %s: ", __LINE__, #cond); \
      std::printf(__VA_ARGS__); \
      std::printf("\n"); \
    } \
  } while (0)

/* records the message of the first (initial) error, then behaves like PetscReturnErrorHandler */
static PetscErrorCode RecordErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  if (p == PETSC_ERROR_INITIAL && mess) errmsg = mess;
  return PetscReturnErrorHandler(comm, line, fun, file, n, p, mess, ctx);
}

static bool FileExists(const std::string &path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

/* Particle data of one rank for one step; values are functions of the global index g. */
struct Particles {
  PetscInt                dim, nlocal;
  std::vector<PetscReal>  coords, pressure, velocity, stress;
  std::vector<PetscInt>   phase;
  std::vector<PetscInt64> id;

  Particles(PetscInt dim_, PetscInt nlocal_, PetscInt64 offset, int step) : dim(dim_), nlocal(nlocal_)
  {
    for (PetscInt i = 0; i < nlocal; ++i) {
      const double g = (double)(offset + i);
      coords.push_back(g);
      coords.push_back(2 * g + 0.5);
      if (dim == 3) coords.push_back(-g - 0.25);
      pressure.push_back(1000 + g + step);
      velocity.push_back(g);
      velocity.push_back(-g);
      velocity.push_back(0.5 * g + step);
      stress.push_back(g);
      stress.push_back(g + 0.125);
      phase.push_back((PetscInt)((offset + i) % 2));
      id.push_back((PetscInt64)10000000000LL + offset + i);
    }
  }
  std::vector<RiftIOField> Fields() const
  {
    return {
      {"pressure", 1, RIFT_IO_REAL, pressure.data(), NULL},
      {"velocity", 3, RIFT_IO_REAL, velocity.data(), NULL},
      {"stress", 2, RIFT_IO_REAL, stress.data(), "stress_a,stress_b"},
      {"phase", 1, RIFT_IO_INT, phase.data(), NULL},
      {"id", 1, RIFT_IO_INT64, id.data(), NULL},
    };
  }
};

static bool ReadAttr(hid_t file, const char *name, hid_t mtype, void *value)
{
  hid_t a = H5Aopen(file, name, H5P_DEFAULT);
  if (a < 0) return false;
  herr_t e = H5Aread(a, mtype, value);
  H5Aclose(a);
  return e >= 0;
}

/* Reads dataset name into out (as mtype); returns its dims ({} on failure) and its file type class/size. */
static std::vector<hsize_t> ReadDataset(hid_t file, const char *name, hid_t mtype, size_t esize, std::vector<char> &out, H5T_class_t *cls, size_t *tsize)
{
  std::vector<hsize_t> dims;
  hid_t                d = H5Dopen2(file, name, H5P_DEFAULT);
  if (d < 0) return dims;
  hid_t sp = H5Dget_space(d), ty = H5Dget_type(d);
  int   r  = H5Sget_simple_extent_ndims(sp);
  dims.resize(r > 0 ? r : 0);
  if (r > 0) H5Sget_simple_extent_dims(sp, dims.data(), NULL);
  *cls   = H5Tget_class(ty);
  *tsize = H5Tget_size(ty);
  size_t n = 1;
  for (hsize_t x : dims) n *= (size_t)x;
  out.resize(n * esize + 1);
  if (H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) dims.clear();
  H5Tclose(ty);
  H5Sclose(sp);
  H5Dclose(d);
  return dims;
}

/* Rank 0: verify one written file against the values Particles() generates. */
static void VerifyFile(const std::string &path, PetscInt dim, PetscInt64 N, int step, double time, PetscInt64 stepno)
{
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  CHECK(file >= 0, "cannot open %s", path.c_str());
  if (file < 0) return;

  double  t  = -1;
  int64_t st = -1;
  int     d  = -1;
  CHECK(ReadAttr(file, "time", H5T_NATIVE_DOUBLE, &t) && t == time, "%s: attribute time %g, expected %g", path.c_str(), t, time);
  CHECK(ReadAttr(file, "step", H5T_NATIVE_INT64, &st) && st == stepno, "%s: attribute step %lld, expected %lld", path.c_str(), (long long)st, (long long)stepno);
  CHECK(ReadAttr(file, "dim", H5T_NATIVE_INT, &d) && d == dim, "%s: attribute dim %d, expected %d", path.c_str(), d, (int)dim);

  Particles         ref(dim, (PetscInt)N, 0, step); /* the whole set as a single rank would hold it */
  std::vector<char> buf;
  H5T_class_t       cls;
  size_t            tsize;

  /* coordinates: N x 3, z = 0 in 2-D */
  {
    std::vector<hsize_t> dims = ReadDataset(file, "coordinates", H5T_NATIVE_DOUBLE, sizeof(double), buf, &cls, &tsize);
    CHECK(dims.size() == 2 && dims[0] == (hsize_t)N && dims[1] == 3, "%s: coordinates has wrong shape", path.c_str());
    CHECK(cls == H5T_FLOAT && tsize == 8, "%s: coordinates not double", path.c_str());
    if (dims.size() == 2 && dims[0] == (hsize_t)N) {
      const double *x   = (const double *)buf.data();
      int           bad = 0;
      for (PetscInt64 i = 0; i < N; ++i)
        for (int c = 0; c < 3; ++c) {
          const double expect = c < dim ? ref.coords[i * dim + c] : 0.0;
          if (x[3 * i + c] != expect) ++bad;
        }
      CHECK(!bad, "%s: %d wrong coordinate values", path.c_str(), bad);
    }
  }
  /* every field */
  for (const RiftIOField &f : ref.Fields()) {
    const size_t         esize = f.type == RIFT_IO_REAL ? sizeof(double) : (f.type == RIFT_IO_INT ? sizeof(PetscInt) : sizeof(PetscInt64));
    hid_t                mtype = f.type == RIFT_IO_REAL ? H5T_NATIVE_DOUBLE : (f.type == RIFT_IO_INT ? H5T_NATIVE_INT : H5T_NATIVE_INT64);
    std::vector<hsize_t> dims  = ReadDataset(file, f.name, mtype, esize, buf, &cls, &tsize);
    const bool           shape = f.bs == 1 ? (dims.size() == 1 && dims[0] == (hsize_t)N) : (dims.size() == 2 && dims[0] == (hsize_t)N && dims[1] == (hsize_t)f.bs);
    CHECK(shape, "%s: field %s has wrong shape (rank %d)", path.c_str(), f.name, (int)dims.size());
    CHECK(cls == (f.type == RIFT_IO_REAL ? H5T_FLOAT : H5T_INTEGER) && tsize == esize, "%s: field %s has wrong type (class %d size %zu)", path.c_str(), f.name, (int)cls, tsize);
    if (shape) CHECK(!std::memcmp(buf.data(), f.data, (size_t)N * f.bs * esize), "%s: field %s has wrong values", path.c_str(), f.name);
  }
  H5Fclose(file);
}

int main(int argc, char **argv)
{
  PetscMPIInt  rank, size;
  char         dirbuf[PETSC_MAX_PATH_LEN] = "";
  PetscBool    set;
  RiftIOSeries series;
  const char  *last;
  const char  *base = "particles";

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-dir", dirbuf, sizeof(dirbuf), &set));
  if (!set && rank == 0) std::snprintf(dirbuf, sizeof(dirbuf), "/tmp/rift_test_io_series_%d/out/sub", (int)getpid());
  PetscCallMPI(MPI_Bcast(dirbuf, (PetscMPIInt)sizeof(dirbuf), MPI_CHAR, 0, PETSC_COMM_WORLD));
  const std::string dir = dirbuf;

  /* a different nlocal per rank, none on rank 1 */
  const PetscInt nlocal = rank == 1 ? 0 : 3 + 2 * rank;
  PetscInt64     n = nlocal, offset = 0, N = 0;
  PetscCallMPI(MPI_Exscan(&n, &offset, 1, MPIU_INT64, MPI_SUM, PETSC_COMM_WORLD));
  if (rank == 0) offset = 0;
  PetscCallMPI(MPI_Allreduce(&n, &N, 1, MPIU_INT64, MPI_SUM, PETSC_COMM_WORLD));

  PetscCall(RiftIOSeriesCreate(PETSC_COMM_WORLD, dir.c_str(), base, &series));
  PetscCall(RiftIOSeriesGetLastFile(series, &last));
  CHECK(last == NULL, "GetLastFile before any write returned %s", last);

  const PetscInt dims[2]  = {2, 3};
  const double   times[2] = {0.0, 0.5};
  const PetscInt steps[2] = {0, 10};
  for (int k = 0; k < 2; ++k) {
    Particles                p(dims[k], nlocal, offset, k);
    std::vector<RiftIOField> fields = p.Fields();
    PetscCall(RiftIOSeriesWrite(series, times[k], steps[k], p.dim, nlocal, p.coords.data(), (PetscInt)fields.size(), fields.data()));
    char name[PETSC_MAX_PATH_LEN];
    std::snprintf(name, sizeof(name), "%s/%s_%05d.h5", dir.c_str(), base, k);
    PetscCall(RiftIOSeriesGetLastFile(series, &last));
    CHECK(last && std::string(last) == name, "GetLastFile returned %s, expected %s", last ? last : "(null)", name);
  }

  if (rank == 0) {
    VerifyFile(dir + "/particles_00000.h5", 2, N, 0, 0.0, 0);
    VerifyFile(dir + "/particles_00001.h5", 3, N, 1, 0.5, 10);
    std::ifstream xmf(dir + "/particles.xmf");
    CHECK(xmf.good(), "%s/particles.xmf does not exist", dir.c_str());
    std::stringstream ss;
    ss << xmf.rdbuf();
    const std::string x = ss.str();
    CHECK(x.find("CollectionType=\"Temporal\"") != std::string::npos, "xmf is not a temporal collection");
    CHECK(x.find(">particles_00000.h5:/coordinates<") != std::string::npos, "xmf does not mention particles_00000.h5");
    CHECK(x.find(">particles_00001.h5:/coordinates<") != std::string::npos, "xmf does not mention particles_00001.h5");
    CHECK(x.find(dir) == std::string::npos, "xmf contains the absolute directory; references must be relative");
    CHECK(x.find("NumberOfElements=\"" + std::to_string((long long)N) + "\"") != std::string::npos, "xmf has wrong NumberOfElements");
    CHECK(x.find("Name=\"velocity\" AttributeType=\"Vector\"") != std::string::npos, "velocity not a Vector");
    CHECK(x.find("Name=\"stress\" AttributeType=\"Matrix\"") != std::string::npos, "stress (bs 2) not a Matrix");
    CHECK(x.find("Name=\"pressure\" AttributeType=\"Scalar\"") != std::string::npos, "pressure not a Scalar");
    /* the named components of stress: each a scalar, a hyperslab (start, stride, count) of the N x 2 dataset */
    CHECK(x.find("Name=\"stress_b\" AttributeType=\"Scalar\"") != std::string::npos, "the component stress_b is not a named Scalar");
    CHECK(x.find("<DataItem Dimensions=\"3 2\" Format=\"XML\">0 1 1 1 " + std::to_string((long long)N) + " 1</DataItem>") != std::string::npos, "the hyperslab of the second component is wrong");
    CHECK(x.find("<Time Value=\"0.5\"/>") != std::string::npos, "time 0.5 missing from xmf");
    CHECK(!FileExists(dir + "/.particles_00000.h5.tmp") && !FileExists(dir + "/.particles.xmf.tmp"), "temporary files left behind");
  }

  /* a NaN on the last rank must be refused on every rank, and nothing written */
  {
    Particles p(3, nlocal, offset, 2);
    const int bad_rank = size == 2 ? 0 : size - 1; /* a rank with nlocal > 1 */
    if (rank == bad_rank && nlocal > 1) p.pressure[1] = std::numeric_limits<double>::quiet_NaN();
    std::vector<RiftIOField> fields = p.Fields();
    errmsg.clear();
    PetscCall(PetscPushErrorHandler(RecordErrorHandler, NULL));
    PetscErrorCode ierr = RiftIOSeriesWrite(series, 1.0, 20, 3, nlocal, p.coords.data(), (PetscInt)fields.size(), fields.data());
    PetscCall(PetscPopErrorHandler());
    CHECK(ierr != 0, "a NaN pressure was written without error");
    CHECK(errmsg.find("\"pressure\"") != std::string::npos && errmsg.find("local particle 1") != std::string::npos && errmsg.find("rank " + std::to_string(bad_rank)) != std::string::npos, "error message does not name field/particle/rank: %s", errmsg.c_str());
    if (rank == 0) std::printf("test_io_series: NaN refused with: %s\n", errmsg.c_str());
    PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
    if (rank == 0) {
      CHECK(!FileExists(dir + "/particles_00002.h5"), "a file was written for the refused step");
      CHECK(!FileExists(dir + "/.particles_00002.h5.tmp"), "a temporary file was written for the refused step");
      std::ifstream     xmf(dir + "/particles.xmf");
      std::stringstream ss;
      ss << xmf.rdbuf();
      CHECK(ss.str().find("particles_00002") == std::string::npos, "xmf mentions the refused step");
    }
    PetscCall(RiftIOSeriesGetLastFile(series, &last));
    CHECK(last && std::string(last) == dir + "/particles_00001.h5", "GetLastFile changed after a refused write: %s", last ? last : "(null)");
  }

  PetscCall(RiftIOSeriesDestroy(&series));
  CHECK(series == NULL, "Destroy did not zero the handle");

  int fails = nfail, allfails = 0;
  PetscCallMPI(MPI_Allreduce(&fails, &allfails, 1, MPI_INT, MPI_SUM, PETSC_COMM_WORLD));
  if (rank == 0) {
    if (allfails) std::printf("test_io_series: FAIL (%d checks failed)\n", allfails);
    else std::printf("test_io_series: PASS (%d ranks, N = %lld, output in %s)\n", (int)size, (long long)N, dir.c_str());
  }
  PetscCall(PetscFinalize());
  return allfails ? 1 : 0;
}
