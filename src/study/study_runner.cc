#include "study/study_runner.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <utility>
#include <vector>

#include "model/util/error.h"
#include "study/slurm_job.h"
#include "study/study_children.h"
#include "study/study_points.h"

namespace hbal {
namespace {

// "I:J" -> [I, J) clamped to count; throws Error for anything else
std::pair<int, int> ParseRange(const std::string& text, int count) {
  const size_t colon = text.find(':');
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 9 ||
        part.find_first_not_of("0123456789") != std::string::npos) {
      throw Error("study: --points must be I:J (whole numbers, I < J), not '" + text + "'");
    }
    return std::stoi(part);
  };
  if (colon == std::string::npos) number("");
  const int first = number(text.substr(0, colon)), last = number(text.substr(colon + 1));
  if (!(first < last)) number("");
  return {std::min(first, count), std::min(last, count)};
}

// the absolute path of this executable: children and slurm tasks run the same hbal
std::string SelfPath() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw Error("study: cannot find this program's path (/proc/self/exe)");
  return path.string();
}

// the points that still need a run
std::vector<StudyPoint> Pending(const std::vector<StudyPoint>& points, const std::string& out,
                                bool force) {
  std::vector<StudyPoint> pending;
  for (const StudyPoint& p : points) {
    if (force || ReadPointRecord(p, out).is_null()) pending.push_back(p);
  }
  return pending;
}

// the pending points on `jobs` cores, each in a child process, then their collection
void RunLocally(const StudyRequest& request, const Study& study,
                const std::vector<StudyPoint>& points, StudyOutcome* outcome) {
  const std::string& out = outcome->out;
  StudyLock lock(out);
  std::filesystem::create_directories(out + "/points");  // the children's logs go there
  const std::vector<StudyPoint> pending = Pending(points, out, request.force);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min(request.jobs > 0 ? request.jobs : cores,
                                        static_cast<int>(pending.size())));
  if (!request.quiet && pending.size() < points.size()) {
    std::fprintf(stderr, "study %s: %d of %d points already done, skipped\n", study.name.c_str(),
                 outcome->count - static_cast<int>(pending.size()), outcome->count);
  }
  StudyProgress progress(study.name, static_cast<int>(pending.size()), request.quiet);
  RunInChildren(request, pending, out, SelfPath(), jobs, &progress);
  outcome->collection = CollectStudy(study, points, out, request.figure);
  outcome->collected = true;
}

}  // namespace

StudyOutcome RunStudy(const StudyRequest& request) {
  const int modes = !request.points.empty() + request.collect + request.slurm;
  if (modes > 1) throw Error("study: give one of --points, --collect and --slurm");
  if (request.dry_run && !request.slurm) throw Error("study: --dry-run goes with --slurm");
  if (request.wait && !request.slurm) throw Error("study: --wait goes with --slurm");
  const Study study = LoadStudy(request.file);
  const std::vector<StudyPoint> points = ExpandStudy(study);
  StudyOutcome outcome;
  outcome.name = study.name;
  outcome.out = std::filesystem::absolute(request.out.empty() ? "renders/studies/" + study.name
                                                              : request.out)
                    .lexically_normal()
                    .string();
  outcome.count = static_cast<int>(points.size());
  const std::string& out = outcome.out;
  // checked before anything is written
  const auto [first, last] = request.points.empty() ? std::pair{0, outcome.count}
                                                    : ParseRange(request.points, outcome.count);
  if (request.slurm) CheckSlurmOptions(request, study);
  std::filesystem::create_directories(out);
  if (!request.points.empty()) {
    // a chunk (a child, a slurm task): in this process, one after another
    outcome.kind = StudyOutcome::Kind::kChunk;
    if (request.parent > 0) {
      // a child ends with its study: an interrupted study leaves no point running
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != request.parent) {
        outcome.orphaned = true;
        return outcome;
      }
    }
    const std::vector<StudyPoint> chunk(points.begin() + first, points.begin() + last);
    for (const StudyPoint& p : Pending(chunk, out, request.force)) RunStudyPoint(study, p, out);
    return outcome;
  }
  if (request.collect) {
    outcome.kind = StudyOutcome::Kind::kCollected;
    outcome.collection = CollectStudy(study, points, out, request.figure);
    outcome.collected = true;
    return outcome;
  }
  if (request.slurm) {
    outcome.script =
        WriteJobScript(request, study, outcome.count, out, SelfPath(), &outcome.tasks);
    if (request.dry_run) {
      outcome.kind = StudyOutcome::Kind::kScriptOnly;
      return outcome;
    }
    outcome.kind = StudyOutcome::Kind::kSubmitted;
    outcome.job = SubmitJob(outcome.script, out, request.wait);
    if (request.wait) {
      outcome.collection = CollectStudy(study, points, out, request.figure);
      outcome.collected = true;
    }
    return outcome;
  }
  outcome.kind = StudyOutcome::Kind::kLocal;
  RunLocally(request, study, points, &outcome);
  return outcome;
}

}  // namespace hbal
