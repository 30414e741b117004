#include "cli/study_command.h"

#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/options.h"
#include "model/util/error.h"
#include "study/study_runner.h"

namespace hbal {
namespace {

void PrintCollection(const StudyOutcome& o, bool listing) {
  const StudyCollection& c = o.collection;
  std::printf("study %s: %d points, %d done, %d failed, %d missing; %s/results.csv\n",
              o.name.c_str(), o.count, c.done, static_cast<int>(c.failed.size()),
              static_cast<int>(c.missing.size()), o.out.c_str());
  if (!listing) return;
  auto list = [](const char* what, const std::vector<int>& points) {
    if (points.empty()) return;
    std::printf("%s:", what);
    for (int p : points) std::printf(" %d", p);
    std::printf("\n");
  };
  list("failed", c.failed);
  list("missing", c.missing);
}

// what the run did, printed; its exit code
int Report(const StudyOutcome& o) {
  using Kind = StudyOutcome::Kind;
  if (o.kind == Kind::kChunk) return o.orphaned ? 128 + SIGTERM : 0;
  if (o.kind == Kind::kScriptOnly) {
    std::printf("wrote %s: %d tasks (not submitted)\n", o.script.c_str(), o.tasks);
    return 0;
  }
  if (o.kind == Kind::kSubmitted) {
    std::printf("submitted job %s: %d tasks (%s)\n", o.job.c_str(), o.tasks, o.script.c_str());
  }
  if (!o.collected) return 0;
  const StudyCollection& c = o.collection;
  PrintCollection(o, o.kind != Kind::kLocal);
  if (o.kind == Kind::kLocal) {
    if (c.failed.empty()) return 0;
    throw Error("study " + o.name + ": " + std::to_string(c.failed.size()) + " of " +
                std::to_string(o.count) + " points failed (their errors: " + o.out +
                "/results.csv)");
  }
  return c.failed.empty() && c.missing.empty() ? 0 : 1;
}

}  // namespace

void AddStudyCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<StudyRequest>();
  CLI::App* study = app.add_subcommand(
      "study", "run a study: scenarios over axes of --set values, on every core or a cluster");
  study->add_option("study", args->file, "STUDY.yaml")->required();
  CLI::Option* out =
      study->add_option("--out", args->out, "output folder (default renders/studies/NAME)");
  study->add_option("-j,--jobs", args->jobs, "points at once (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  study->add_flag("--force", args->force, "rerun points already in the results");
  study->add_option("--points", args->points, "run points I to J-1 here, one after another");
  study->add_flag("--collect", args->collect, "merge the points' records into results.*");
  study->add_flag("--slurm", args->slurm, "write OUT/slurm/job.sh, a job array, and sbatch it");
  study->add_flag("--dry-run", args->dry_run, "with --slurm: write the job script only");
  study->add_flag("--wait", args->wait, "with --slurm: wait for the array, then collect");
  study->add_option("--chunk", args->chunk, "with --slurm: points per array task")
      ->check(CLI::Range(1, 100000));
  study->add_option("--partition", args->partition, "with --slurm: the partition");
  study->add_option("--time", args->time, "with --slurm: each task's time limit (HH:MM:SS)");
  study->add_flag("!--no-figure", args->figure, "skip the figure");
  study->add_flag("--quiet", args->quiet, "no progress");
  study->add_option("--parent", args->parent, "(internal) the local study that started this")
      ->group("");
  study->callback([args, exit_code, out] {
    RequireNonEmpty("study", *out, args->out);
    *exit_code = Report(RunStudy(*args));
  });
}

}  // namespace hbal
