// Checks of an invocation's outputs before its first run, so that a run that cannot be written
// fails before it costs anything: every result folder can be
// created (or exists) and written, and each file system has room for what will be written.
// Nothing is left behind by a check: it probes with a temporary file or folder and removes it.
#pragma once

#include <string>
#include <vector>

namespace fb {

// One folder an invocation will write, and roughly how much.
struct PlannedOutput {
  std::string dir;     // the folder, e.g. results/sim-slider-plane-hi
  std::string owner;   // who writes it, for the message: "run sim-slider-plane-hi"
  double bytes = 0;    // the estimate of what it will hold
  std::string detail;  // how the estimate is made up: "timeseries.csv about 1.2 GB"
};

// Throws InputError naming the folder (and its owner) when one cannot be created or written:
// a path component that is a file, a parent that cannot be written, a name too long, a symlink
// loop. Folders that share their nearest existing parent are probed once.
void CheckOutputFolders(const std::vector<PlannedOutput>& outs);

// Throws InputError when the estimates of the folders on one file system add up to more than
// its free space (statvfs f_bavail: what an unprivileged writer may use), naming the folder, the
// total, the largest contributor with its detail, and the free space.
void CheckFreeSpace(const std::vector<PlannedOutput>& outs);

// "1.2 GB", "830 kB", "12 B": decimal units, three significant digits.
std::string ByteText(double bytes);

}  // namespace fb
