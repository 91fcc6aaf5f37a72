// Scale-out through Open MPI (`mpirun -np K graintwin calibrate ... --mpi`): rank 0 proposes and
// records (the campaign loop with an MpiExecutor of K - 1 slots), ranks 1..K-1 run the tasks it
// sends them, each as a child process exactly as the local executor does, and send the outcome
// back. Nothing but MPI carries the messages. The same seed gives the same campaign as
// `--jobs K-1` on one machine: the batch size is fixed by the campaign (CampaignSpec::batch,
// default the slots), and each task's outcome depends only on the task.
#pragma once

#include <memory>
#include <string>

#include "graintwin/calibrate/run_executor.h"

namespace graintwin::calibrate {

// True when graintwin was built with MPI (Debian's libopenmpi-dev found by CMake).
bool mpiAvailable();

// MPI_Init; returns this process's rank and sets `size`. Throws graintwin::Error without MPI.
int mpiStart(int& size);
// MPI_Finalize.
void mpiFinish();

// Rank 0's executor over ranks 1..size-1. Its destructor tells the workers to end.
std::unique_ptr<RunExecutor> makeMpiExecutor(int size, std::string program);

// A worker rank's loop: run each task rank 0 sends until it says stop.
void runMpiWorker(const std::string& program);

}  // namespace graintwin::calibrate
