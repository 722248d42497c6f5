// The Slurm backend: one job-array element per task (it runs `forcebench sweep DIR
// --run-task $SLURM_ARRAY_TASK_ID`) and a collect job that depends on the array (afterany)
// and writes the summary. Scripts and their logs live in <sweep>/slurm/.
#pragma once

#include <string>

#include "sweep/task_store.h"

namespace fb {

struct SlurmOptions {
  std::string exe;                // absolute path of forcebench
  int limit = 0;                  // array elements running at once (the %limit); 0 = no limit
  std::string time = "00:30:00";  // per task
  std::string mem = "1G";         // per task
  std::string partition;          // "" = the cluster's default
};

struct SlurmScripts {
  std::string array;    // <sweep>/slurm/array.sh
  std::string collect;  // <sweep>/slurm/collect.sh
};

// Writes both scripts for a list of n tasks. Throws InputError when it cannot.
SlurmScripts WriteSlurmScripts(const SweepFolder& f, int n, const SlurmOptions& opt);

struct SlurmJobs {
  std::string array_job;
  std::string collect_job;
};

// Submits the array, then the collect job with --dependency=afterany:<array>, via sbatch on
// PATH. Throws InputError with sbatch's own message when a submission fails.
SlurmJobs SubmitSlurm(const SlurmScripts& s);

}  // namespace fb
