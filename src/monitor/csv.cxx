/* CSV files of monitors: opened on rank 0, flushed line by line, continued after a restart. */
#include <rift/private/riftimpl.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

/**
 * @brief RiftCSVOpen - opens a CSV file for a monitor on rank 0 of comm and writes its header line.
 *
 * The other ranks get NULL, so a monitor writes `if (fp) fprintf(fp, ...)`; flush after every line (the built-in
 * monitors do) and a crash leaves every completed line on disk.  Close the file with fclose() on rank 0, e.g. in the
 * monitor's destroy function.  A file that cannot be opened is an error on rank 0.
 *
 * @par Not collective
 * every rank of comm may call it; only rank 0 opens the file.
 *
 * @param[in]  comm   the communicator whose rank 0 writes
 * @param[in]  file   the file name (its folder must exist)
 * @param[in]  header the header line, without the newline
 * @param[out] fp     the file on rank 0, NULL on the other ranks
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * beginner
 *
 * @see RiftMonitorSet()
 */
PetscErrorCode RiftCSVOpen(MPI_Comm comm, const char file[], const char header[], FILE **fp)
{
  PetscMPIInt rank;

  PetscFunctionBegin;
  *fp = NULL;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    *fp = fopen(file, "w");
    PetscCheck(*fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open CSV file %s for writing: check that its folder exists and is writable", file);
    fprintf(*fp, "%s\n", header);
    fflush(*fp);
  }
  PetscFunctionReturn(0);
}

/* A restarted run continues its CSV files: the lines up to the restart time (column tcol) are kept, later ones
   (written by the interrupted run after its checkpoint) dropped.  *append: the file was trimmed and is to be
   appended to; otherwise it is to be written afresh (with its header).  Collective. */
PetscErrorCode RiftCSVTrimForRestart(Rift rift, const char file[], PetscInt tcol, PetscBool *append)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  PetscMPIInt rank, exists = 0;

  PetscFunctionBegin;
  *append = PETSC_FALSE;
  if (!rift->restarted || rift->relax.loaded) PetscFunctionReturn(0); /* a run from a relaxed state starts its event afresh */
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) exists = access(file, R_OK) == 0;
  PetscCallMPI(MPI_Bcast(&exists, 1, MPI_INT, 0, comm));
  if (!exists) PetscFunctionReturn(0); /* nothing to continue */
  char msg[PETSC_MAX_PATH_LEN + 256] = "";
  if (rank == 0) { /* problems are agreed on below, so no rank runs on alone */
    FILE *in = fopen(file, "r");
    if (!in) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot read the CSV file %s to continue it after the restart", file));
    else {
      std::string tmp = std::string(file) + ".tmp";
      FILE       *out = fopen(tmp.c_str(), "w");
      if (!out) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot write %s to continue the CSV file %s after the restart", tmp.c_str(), file));
      else {
        char line[8192];
        bool first = true;
        while (fgets(line, sizeof(line), in)) {
          if (first) { /* the header */
            fputs(line, out);
            first = false;
            continue;
          }
          const char *c = line;
          for (PetscInt k = 0; k < tcol && c; k++) {
            c = strchr(c, ',');
            if (c) c++;
          }
          if (!c) continue;
          if (atof(c) <= rift->restart_t * (1 + 1e-12) + 1e-300) fputs(line, out);
        }
        fclose(out);
        if (rename(tmp.c_str(), file)) PetscCall(PetscSNPrintf(msg, sizeof(msg), "Cannot rename %s to %s", tmp.c_str(), file));
      }
      fclose(in);
    }
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], comm, PETSC_ERR_FILE_OPEN, "%s", msg);
  *append = PETSC_TRUE;
  PetscFunctionReturn(0);
}
