#include "study/slurm_job.h"

#include <cctype>
#include <filesystem>
#include <vector>

#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/subprocess.h"

namespace hbal {
namespace {

std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

void CheckSlurmOptions(const StudyRequest& request, const Study& study) {
  const std::string partition =
      !request.partition.empty() ? request.partition : study.slurm.partition;
  const std::string time = !request.time.empty() ? request.time : study.slurm.time;
  for (char c : partition + time) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != ':' && c != '-' && c != '_') {
      throw Error("study: slurm partition and time may hold only letters, digits, ':', '-', '_'");
    }
  }
}

std::string WriteJobScript(const StudyRequest& request, const Study& study, int count,
                           const std::string& out, const std::string& self, int* tasks) {
  CheckSlurmOptions(request, study);
  const int chunk = request.chunk > 0 ? request.chunk : study.slurm.chunk;
  *tasks = (count + chunk - 1) / chunk;
  const std::string partition =
      !request.partition.empty() ? request.partition : study.slurm.partition;
  const std::string time = !request.time.empty() ? request.time : study.slurm.time;
  std::filesystem::create_directories(out + "/slurm");
  std::string script = "#!/bin/bash\n";
  script += "#SBATCH --job-name=hbal-" + study.name + "\n";
  script += "#SBATCH --array=0-" + std::to_string(*tasks - 1) + "\n";
  script += "#SBATCH --time=" + time + "\n";
  if (!partition.empty()) script += "#SBATCH --partition=" + partition + "\n";
  script += "#SBATCH --cpus-per-task=1\n";
  // the task logs' path goes to sbatch as an argument (a #SBATCH line splits at spaces)
  script += "# hbal study: " + std::to_string(count) + " points, " + std::to_string(chunk) +
            " per task; collect with: hbal study STUDY --collect --out OUT\n";
  script += "first=$((SLURM_ARRAY_TASK_ID * " + std::to_string(chunk) + "))\n";
  script += "exec " + ShellQuote(self) + " study " +
            ShellQuote(std::filesystem::absolute(request.file).lexically_normal().string()) +
            " --out " + ShellQuote(out) + " --points \"$first:$((first + " +
            std::to_string(chunk) + "))\" --quiet\n";
  const std::string path = out + "/slurm/job.sh";
  WriteFileAtomically(path, script);
  std::filesystem::permissions(path, std::filesystem::perms::owner_exec,
                               std::filesystem::perm_options::add);
  return path;
}

std::string SubmitJob(const std::string& script, const std::string& out, bool wait) {
  SubprocessOptions options;
  options.stdout_pipe = true;
  std::vector<std::string> argv = {"sbatch", "--parsable",
                                   "--output=" + out + "/slurm/task-%a.log"};
  if (wait) argv.push_back("--wait");
  argv.push_back(script);
  Subprocess sbatch(argv, options);
  std::string job = sbatch.ReadStdout();
  const ExitStatus status = sbatch.Wait();
  while (!job.empty() && (job.back() == '\n' || job.back() == '\r')) job.pop_back();
  if (job.empty() || (!status.ok() && !wait)) {
    throw Error("study: sbatch " + status.Describe() + " for " + script);
  }
  return job;
}

}  // namespace hbal
