#pragma once

#include "intervote/experiment/setup.hpp"

namespace intervote::cli {

// `intervote experiment --mpi` under `mpirun -n N`: rank 0 reads the configuration and the runs
// the database already holds and hands both to every rank; the runs still missing are dealt out
// over the ranks, each rank writing its own file beside the database (DB.rank-K); rank 0 then
// merges those files into the database (experiment::merge) and removes them. So the database
// gets the rows `--jobs 1` gives. A rank whose runs fail reports its error and aborts the job
// (MPI_Abort): the runs already written stay in the rank files, which the next run merges first,
// so it resumes. Returns the exit status; errors are reported here, once.
int run_mpi_sweep(const experiment::ExperimentArgs& args);

}  // namespace intervote::cli
