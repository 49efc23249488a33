#pragma once
// Whether this process writes files. Under MPI every rank runs the same command (so each
// builds the same job list), but only rank 0 writes tables, reports, figures and
// checkpoints; the file writers of the workbench ask this first. Always true without MPI.
namespace walker {

bool this_process_writes();
void set_this_process_writes(bool writes);

}  // namespace walker
