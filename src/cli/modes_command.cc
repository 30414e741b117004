#include "cli/modes_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "model/util/error.h"
#include "reduction/model_io.h"
#include "reduction/reduced_model.h"
#include "render/modes_figure.h"

namespace hbal {
namespace {

constexpr int kTopJoints = 4;

struct ModesArgs {
  std::string model;
  std::string render;  // png of the paper's fig. 2, if given
};

void RunModes(const ModesArgs& args) {
  ReducedModel model = LoadReducedModel(args.model);
  std::printf("model %s: k %d, rank %d, contacts", args.model.c_str(), model.k, model.rank);
  for (const std::string& name : model.contacts) std::printf(" %s", name.c_str());
  std::printf("\n");
  for (int i = 0; i < model.k; ++i) {
    Eigen::Vector3d com = model.com_directions.col(i);
    Eigen::Vector3d unit = com.norm() > 0 ? Eigen::Vector3d(com.normalized()) : com;
    std::printf("mode %d: sigma %.6g (inertia %.4g), com %.4f m per unit q "
                "along (%+.3f %+.3f %+.3f)\n",
                i + 1, model.Sigma[i], 1.0 / model.Sigma[i], com.norm(), unit.x(), unit.y(),
                unit.z());
    Eigen::VectorXd column = model.U.col(i);
    std::vector<int> order(column.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return std::abs(column[a]) > std::abs(column[b]); });
    std::printf("  largest components:");
    for (int j = 0; j < kTopJoints && j < static_cast<int>(order.size()); ++j) {
      std::printf(" %s %+.3f", model.dof_names[order[j]].c_str(), column[order[j]]);
    }
    std::printf("\n");
  }
  if (!args.render.empty()) {
    RenderModesFigure(model, args.render);
    std::printf("wrote %s\n", args.render.c_str());
  }
}

}  // namespace

void AddModesCommand(CLI::App& app) {
  auto args = std::make_shared<ModesArgs>();
  CLI::App* modes = app.add_subcommand("modes", "print what each mode of MODEL.json does");
  modes->add_option("model", args->model, "MODEL.json written by hbal derive")->required();
  CLI::Option* render = modes->add_option(
      "--render", args->render, "PNG of the modes like the paper's fig. 2 (the first eight)");
  modes->callback([args, render] {
    if (render->count() > 0 && args->render.empty()) {
      throw Error("modes: --render is empty: name a PNG file");
    }
    std::error_code error;
    if (std::filesystem::is_directory(args->render, error)) {
      throw Error("modes: --render " + args->render + " is a folder: name a PNG file");
    }
    RunModes(*args);
  });
}

}  // namespace hbal
