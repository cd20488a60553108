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
          /* the line of the restart time itself is kept though its time was printed rounded (7 digits, %.6e): up to
             half a step later is the same time */
          if (atof(c) <= rift->restart_t + PetscMin(1e-6 * PetscAbsReal(rift->restart_t), 0.5 * rift->restart_dt) + 1e-300) fputs(line, out);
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

/**
 * @brief RiftCSVContinue - opens a program's monitor CSV so that a restarted run continues it (rank 0 of the Rift).
 *
 * After RiftSetUp() read a checkpoint (-rift_restart), the lines of the file up to the restart time (the value in
 * column tcol, counted from 0) are kept, the later ones (written by the interrupted run after its checkpoint) dropped,
 * and the file is opened for appending; *continued is then PETSC_TRUE and the program may read the kept lines back
 * to restore its own history.  Otherwise (no restart, or a run that starts from a relaxed state) the file is written
 * afresh with its header, as RiftCSVOpen() does.
 *
 * @par Collective
 * on the Rift's communicator; only its rank 0 opens the file.
 *
 * @param[in]  rift      the Rift, after RiftSetUp()
 * @param[in]  file      the file name
 * @param[in]  header    the header line, without the newline
 * @param[in]  tcol      the column that holds the time
 * @param[out] fp        the file on rank 0, NULL on the other ranks
 * @param[out] continued whether the file was continued (or NULL)
 *
 * @par Options Database Keys
 * none
 *
 * @par Level
 * intermediate
 *
 * @see RiftCSVOpen(), RiftCheckpointWrite(), RiftMonitorSet()
 */
PetscErrorCode RiftCSVContinue(Rift rift, const char file[], const char header[], PetscInt tcol, FILE **fp, PetscBool *continued)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)rift);
  PetscBool   append;
  PetscMPIInt rank;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(rift, RIFT_CLASSID, 1);
  PetscCheck(rift->setupcalled, comm, PETSC_ERR_ORDER, "RiftCSVContinue() after RiftSetUp(): it must know whether the run restarted");
  PetscCall(RiftCSVTrimForRestart(rift, file, tcol, &append));
  if (continued) *continued = append;
  if (!append) {
    PetscCall(RiftCSVOpen(comm, file, header, fp));
    PetscFunctionReturn(0);
  }
  *fp = NULL;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscMPIInt bad = 0;
  if (rank == 0) bad = !(*fp = fopen(file, "a"));
  PetscCallMPI(MPI_Bcast(&bad, 1, MPI_INT, 0, comm)); /* every rank stops, not rank 0 alone */
  PetscCheck(!bad, comm, PETSC_ERR_FILE_OPEN, "Cannot open CSV file %s to continue it after the restart", file);
  PetscFunctionReturn(0);
}
