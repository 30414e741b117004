#include "cli/robot_command.h"

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "model/design/humanoid_design.h"
#include "model/design/robot_generator.h"
#include "model/util/error.h"
#include "model/util/output_file.h"

namespace hbal {
namespace {

struct RobotArgs {
  std::map<std::string, double> values;  // design key -> value, the options given
  std::string output;
};

// "foot_length" -> "--foot-length"
std::string OptionName(const std::string& key) {
  std::string name = "--" + key;
  for (char& c : name) {
    if (c == '_') c = '-';
  }
  return name;
}

std::string HeaderComment(const RobotArgs& args, const HumanoidDesign& design) {
  std::string command = "hbal robot";
  for (const auto& [key, value] : args.values) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.12g", value);
    command += " " + OptionName(key) + " " + text;
  }
  command += " -o " + args.output;
  return "  the project's humanoid (robot A's tree, de Leva segments scaled to height and mass),\n"
         "  written by: " + command + "\n  design: " + DescribeDesign(design) + "\n"
         "  mjcf/README.md describes robot A, the same model at the default design.";
}

void RunRobot(const RobotArgs& args) {
  if (args.output.empty()) throw Error("robot: -o is empty: name a file");
  HumanoidDesign design;
  for (const auto& [key, value] : args.values) SetDesignParameter(&design, key, value);
  const GeneratedRobot robot = GenerateHumanoid(design, HeaderComment(args, design));
  WriteFileAtomically(args.output, robot.xml);
  std::printf("wrote %s: %s\n  upright: hip pitch %.4f rad, base x %.4f m, z %.6f m "
              "(vertical residual %.2f N)\n",
              args.output.c_str(), DescribeDesign(design).c_str(), robot.pose.hip_pitch,
              robot.pose.base_x, robot.pose.base_z, robot.residual_fz);
}

}  // namespace

void AddRobotCommand(CLI::App& app) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* robot = app.add_subcommand(
      "robot", "write the project's humanoid for a design (robot A with the defaults)");
  for (const DesignParameter& p : DesignParameters()) {
    robot->add_option_function<double>(
        OptionName(p.key), [args, key = p.key](double value) { args->values[key] = value; },
        p.help);
  }
  robot->add_option("-o,--output", args->output, "ROBOT.xml to write")->required();
  robot->callback([args] { RunRobot(*args); });
}

}  // namespace hbal
