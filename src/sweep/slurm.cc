#include "sweep/slurm.h"

#include <sys/stat.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "control/plugin_loader.h"
#include "core/errors.h"
#include "record/result_folder.h"

namespace fb {
namespace {

// Single-quoted for the shell.
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Header(const std::string& job, const SlurmOptions& opt) {
  std::string h = "#!/bin/bash\n#SBATCH --job-name=" + job + "\n";
  if (!opt.partition.empty()) h += "#SBATCH --partition=" + opt.partition + "\n";
  return h;
}

// Runs a command, returns its stdout; throws with its output when it fails.
std::string Capture(const std::string& cmd) {
  std::FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) throw InputError("cannot run: " + cmd);
  std::string out;
  std::array<char, 256> buf;
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) out += buf.data();
  const int rc = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (rc != 0) throw InputError("sbatch failed: " + cmd + ": " + out);
  return out;
}

}  // namespace

SlurmScripts WriteSlurmScripts(const SweepFolder& f, int n, const SlurmOptions& opt) {
  namespace fs = std::filesystem;
  const std::string root = fs::absolute(f.root).lexically_normal().string();
  const std::string dir = root + "/slurm";
  std::error_code ec;
  fs::create_directories(dir + "/logs", ec);
  if (ec) throw InputError(dir + ": cannot create: " + ec.message());
  const std::string job = "fb-" + fs::path(root).filename().string();
  std::string a = Header(job, opt);
  a += "#SBATCH --array=0-" + std::to_string(n - 1) +
       (opt.limit > 0 ? "%" + std::to_string(opt.limit) : "") + "\n";
  a += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  a += "#SBATCH --time=" + opt.time + "\n#SBATCH --mem=" + opt.mem + "\n";
  a += "#SBATCH --output=" + dir + "/logs/task-%a.out\n";
  a += "#SBATCH --chdir=" + root + "\n";
  a += "# One task of the sweep per array element. A worker that crashes is recorded as the\n"
       "# task's outcome, as the local backend does.\n";
  a += "FB=" + Quote(opt.exe) + "\nDIR=" + Quote(root) + "\n";
  // The plugins this sweep was expanded with, for the workers (control/plugin_loader.h).
  std::string plugins;
  for (const std::string& p : LoadedPlugins()) plugins += (plugins.empty() ? "" : ":") + p;
  if (!plugins.empty()) a += "export FORCEBENCH_PLUGINS=" + Quote(plugins) + "\n";
  a += "\"$FB\" sweep \"$DIR\" --run-task \"$SLURM_ARRAY_TASK_ID\"\nrc=$?\n";
  a += "if [ \"$rc\" -ne 0 ]; then\n"
       "  \"$FB\" sweep \"$DIR\" --record-crash \"$SLURM_ARRAY_TASK_ID\" --exit-status \"$rc\"\n"
       "fi\n";
  std::string c = Header(job + "-collect", opt);
  c += "#SBATCH --ntasks=1\n#SBATCH --time=" + opt.time + "\n#SBATCH --mem=" + opt.mem + "\n";
  c += "#SBATCH --output=" + dir + "/logs/collect.out\n#SBATCH --chdir=" + root + "\n";
  if (!plugins.empty()) c += "export FORCEBENCH_PLUGINS=" + Quote(plugins) + "\n";
  c += "exec " + Quote(opt.exe) + " sweep " + Quote(root) + " --collect\n";
  SlurmScripts s{dir + "/array.sh", dir + "/collect.sh"};
  WriteFileAtomic(s.array, a);
  WriteFileAtomic(s.collect, c);
  chmod(s.array.c_str(), 0755);
  chmod(s.collect.c_str(), 0755);
  return s;
}

SlurmJobs SubmitSlurm(const SlurmScripts& s) {
  SlurmJobs j;
  j.array_job = Capture("sbatch --parsable " + Quote(s.array));
  j.array_job = j.array_job.substr(0, j.array_job.find(';'));
  j.collect_job =
      Capture("sbatch --parsable --dependency=afterany:" + j.array_job + " " + Quote(s.collect));
  j.collect_job = j.collect_job.substr(0, j.collect_job.find(';'));
  return j;
}

}  // namespace fb
