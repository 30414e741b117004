#include "model/design/humanoid_design.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "model/util/error.h"

namespace hbal {
namespace {

// de leva (1996), table 4, males (73.0 kg, 1.741 m): mass %, length mm, com % of the length
// from the proximal landmark, radii of gyration % (sagittal, transverse, longitudinal)
struct DeLevaSegment {
  double mass_percent, length_mm, com_percent, r_sagittal, r_transverse, r_longitudinal;
};
constexpr double kDeLevaHeight = 1.741;
constexpr DeLevaSegment kHead{6.94, 203.3, 59.76, 36.2, 37.6, 31.2};            // vert-midg
constexpr DeLevaSegment kUpperTrunk{15.96, 170.7, 29.99, 71.6, 45.4, 65.9};     // supr-xyph
constexpr DeLevaSegment kMiddleTrunk{16.33, 215.5, 45.02, 48.2, 38.3, 46.8};    // xyph-omph
constexpr DeLevaSegment kLowerTrunk{11.17, 145.7, 61.15, 61.5, 55.1, 58.7};     // omph-midh
constexpr DeLevaSegment kUpperArm{2.71, 281.7, 57.72, 28.5, 26.9, 15.8};        // sjc-ejc
constexpr DeLevaSegment kForearm{1.62, 268.9, 45.74, 27.6, 26.5, 12.1};         // ejc-wjc
constexpr DeLevaSegment kHand{0.61, 86.2, 79.00, 62.8, 51.3, 40.1};             // wjc-met3
constexpr DeLevaSegment kThigh{14.16, 422.2, 40.95, 32.9, 32.9, 14.9};          // hjc-kjc
constexpr DeLevaSegment kShank{4.33, 434.0, 44.59, 25.5, 24.9, 10.3};           // kjc-lmal
constexpr DeLevaSegment kFoot{1.37, 258.1, 44.15, 25.7, 24.5, 12.4};            // heel-ttip

// shortest text that reads back as the same double for every value written here
std::string Num(double value) {
  if (value == 0) return "0";
  char text[32];
  std::snprintf(text, sizeof(text), "%.12g", value);
  return text;
}

std::string Vec(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + Num(v);
  return text;
}

// one segment scaled to the design: mass, length (raw), principal inertias about body x, y, z
struct Segment {
  double mass = 0;
  double length = 0;  // unrounded: the inertias use it
  double com = 0;     // com distance from the proximal landmark
  double ixx = 0, iyy = 0, izz = 0;
};

Segment Scale(const DeLevaSegment& s, const HumanoidDesign& design) {
  Segment out;
  out.mass = s.mass_percent / 100 * design.mass;
  out.length = s.length_mm / 1000 * design.height / kDeLevaHeight;
  out.com = s.com_percent / 100 * out.length;
  auto inertia = [&](double r) { return out.mass * std::pow(r / 100 * out.length, 2); };
  out.ixx = inertia(s.r_sagittal);
  out.iyy = inertia(s.r_transverse);
  out.izz = inertia(s.r_longitudinal);
  return out;
}

// upper + middle trunk about the waist (omph), with the parallel-axis theorem; com along +z
Segment Chest(const HumanoidDesign& design) {
  const Segment upper = Scale(kUpperTrunk, design);
  const Segment middle = Scale(kMiddleTrunk, design);
  const double z_middle = middle.length - middle.com;  // xyph-omph: proximal is xyph
  const double z_upper = middle.length + upper.length - upper.com;
  Segment chest;
  chest.mass = upper.mass + middle.mass;
  chest.length = upper.length + middle.length;
  chest.com = (upper.mass * z_upper + middle.mass * z_middle) / chest.mass;
  const double shift = upper.mass * std::pow(z_upper - chest.com, 2) +
                       middle.mass * std::pow(z_middle - chest.com, 2);
  chest.ixx = upper.ixx + middle.ixx + shift;
  chest.iyy = upper.iyy + middle.iyy + shift;
  chest.izz = upper.izz + middle.izz;
  return chest;
}

// <inertial> at (x, 0, z), inertias to 1e-6 and positions to 1e-5 as robot a's file has them
std::string Inertial(double x, double z, double mass, double ixx, double iyy, double izz) {
  return "<inertial pos=\"" + Vec({Round(x, 5), 0, Round(z, 5)}) + "\" mass=\"" +
         Num(Round(mass, 6)) + "\" diaginertia=\"" +
         Vec({Round(ixx, 6), Round(iyy, 6), Round(izz, 6)}) + "\"/>";
}
std::string Inertial(double z, const Segment& s) {
  return Inertial(0, z, s.mass, s.ixx, s.iyy, s.izz);
}

std::string Capsule(const std::string& name, const std::string& cls, double radius, double z0,
                    double z1) {
  return "<geom name=\"" + name + "\" class=\"" + cls + "\" size=\"" + Num(radius) +
         "\" fromto=\"" + Vec({0, 0, z0, 0, 0, z1}) + "\"/>";
}

std::string Hinge(const std::string& name, const std::string& cls, double low, double high) {
  return "<joint name=\"" + name + "\" class=\"" + cls + "\" range=\"" + Vec({low, high}) + "\"/>";
}

// a roll or yaw range given for the left side (+1); the right side's (−1) is its mirror image
std::pair<double, double> Mirrored(int side, double low, double high) {
  return side > 0 ? std::pair{low, high} : std::pair{-high, -low};
}

// the names of the 32 hinges in tree order (= the motors' order)
std::vector<std::string> HingeNames() {
  std::vector<std::string> names;
  for (const char* side : {"left", "right"}) {
    for (const char* j : {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"})
      names.push_back(std::string(side) + "_" + j);
  }
  for (const char* j : {"waist_yaw", "waist_roll", "waist_pitch", "neck_yaw", "neck_roll",
                        "neck_pitch"})
    names.push_back(j);
  for (const char* side : {"left", "right"}) {
    for (const char* j : {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_yaw",
                          "wrist_pitch", "wrist_roll"})
      names.push_back(std::string(side) + "_" + j);
  }
  return names;
}

// a leg; side +1 left, −1 right. roll and yaw ranges mirror between the sides
void WriteLeg(std::ostringstream& out, const HumanoidDesign& design, int side) {
  const double s = design.scale();
  const std::string p = side > 0 ? "left" : "right";
  const Segment thigh = Scale(kThigh, design);
  const Segment shank = Scale(kShank, design);
  const Segment foot = Scale(kFoot, design);
  const auto yaw = Mirrored(side, -0.7, 0.8), roll = Mirrored(side, -0.5, 0.8);
  const auto ankle = Mirrored(side, -0.6, 0.4);
  out << "      <body name=\"" << p << "_thigh\" pos=\"" << Vec({0, side * design.Stance() / 2, 0})
      << "\">\n"
      << "        " << Hinge(p + "_hip_yaw", "yaw", yaw.first, yaw.second) << "\n"
      << "        " << Hinge(p + "_hip_roll", "roll", roll.first, roll.second) << "\n"
      << "        " << Hinge(p + "_hip_pitch", "pitch", -2.0, 0.5) << "\n"
      << "        " << Inertial(-thigh.com, thigh) << "\n"
      << "        " << Capsule(p + "_thigh", "limb", 0.06 * s, -0.03 * s, -0.36 * s) << "\n"
      << "        <body name=\"" << p << "_shin\" pos=\"" << Vec({0, 0, -Round(thigh.length, 5)})
      << "\">\n"
      << "          " << Hinge(p + "_knee", "pitch", 0, 2.3) << "\n"
      << "          " << Inertial(-shank.com, shank) << "\n"
      << "          " << Capsule(p + "_shin", "limb", 0.045 * s, -0.02 * s, -0.33 * s) << "\n"
      << "          <!-- origin of foot = ankle joint -->\n"
      << "          <body name=\"" << p << "_foot\" pos=\"" << Vec({0, 0, -Round(shank.length, 5)})
      << "\">\n"
      << "            " << Hinge(p + "_ankle_pitch", "pitch", -0.8, 0.6) << "\n"
      << "            " << Hinge(p + "_ankle_roll", "roll", ankle.first, ankle.second) << "\n"
      // the anatomical foot: heel 0.06 s behind the ankle, com 0.025 s above the sole
      << "            " << Inertial(foot.com - 0.06 * s, -0.04 * s, foot.mass, foot.izz, foot.iyy,
                                    foot.ixx) << "\n"
      << "            <geom name=\"" << p << "_foot_sole\" class=\"sole\"/>\n"
      << "          </body>\n        </body>\n      </body>\n";
}

void WriteArm(std::ostringstream& out, const HumanoidDesign& design, int side) {
  const double s = design.scale();
  const std::string p = side > 0 ? "left" : "right";
  const Segment upper = Scale(kUpperArm, design);
  const Segment fore = Scale(kForearm, design);
  const Segment hand = Scale(kHand, design);
  const auto roll = Mirrored(side, -0.5, 3.0), wrist_roll = Mirrored(side, -1.3, 1.1);
  out << "        <body name=\"" << p << "_upper_arm\" pos=\""
      << Vec({0, side * 0.17 * s, 0.325 * s}) << "\">\n"
      << "          " << Hinge(p + "_shoulder_pitch", "pitch", -3.0, 1.0) << "\n"
      << "          " << Hinge(p + "_shoulder_roll", "roll", roll.first, roll.second) << "\n"
      << "          " << Hinge(p + "_shoulder_yaw", "yaw", -1.4, 1.4) << "\n"
      << "          " << Inertial(-upper.com, upper) << "\n"
      << "          " << Capsule(p + "_upper_arm", "limb", 0.04 * s, 0, -0.23 * s) << "\n"
      << "          <body name=\"" << p << "_forearm\" pos=\""
      << Vec({0, 0, -Round(upper.length, 5)}) << "\">\n"
      << "            " << Hinge(p + "_elbow", "pitch", -2.5, 0) << "\n"
      << "            " << Inertial(-fore.com, fore) << "\n"
      << "            " << Capsule(p + "_forearm", "limb", 0.033 * s, 0, -0.22 * s) << "\n"
      << "            <body name=\"" << p << "_hand\" pos=\"" << Vec({0, 0, -Round(fore.length, 5)})
      << "\">\n"
      << "              " << Hinge(p + "_wrist_yaw", "yaw", -1.3, 1.3) << "\n"
      << "              " << Hinge(p + "_wrist_pitch", "pitch", -0.4, 0.6) << "\n"
      << "              " << Hinge(p + "_wrist_roll", "roll", wrist_roll.first, wrist_roll.second)
      << "\n"
      << "              " << Inertial(-hand.com, hand) << "\n"
      << "              " << Capsule(p + "_hand", "skin", 0.03 * s, -0.02 * s, -0.11 * s) << "\n"
      << "            </body>\n          </body>\n        </body>\n";
}

const char* kHeadDefaults =
    "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
    "  <option timestep=\"0.001\" gravity=\"0 0 -9.81\"/>\n";

const char* kAssets = R"(  <visual>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <map znear="0.01"/>
    <quality shadowsize="2048"/>
    <global offwidth="640" offheight="480"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.45 0.6 0.8" rgb2="0.05 0.05 0.1"
             width="512" height="512"/>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.22 0.25 0.28"
             rgb2="0.34 0.37 0.4" width="512" height="512" mark="edge" markrgb="0.5 0.5 0.5"/>
    <material name="floor" texture="checker" texrepeat="8 8" texuniform="true" reflectance="0"/>
    <material name="trunk" rgba="0.9 0.5 0.15 1"/>
    <material name="limb" rgba="0.25 0.55 0.9 1"/>
    <material name="skin" rgba="0.95 0.78 0.62 1"/>
    <material name="shoe" rgba="0.85 0.2 0.2 1"/>
  </asset>
)";

const char* kJointDefaults = R"(  <default>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <motor gear="1" ctrllimited="false"/>
    <default class="robot">
      <geom contype="0" conaffinity="1" material="limb"/>
      <default class="hinge">
        <joint type="hinge" limited="true" armature="0.01" damping="0" stiffness="0"
               frictionloss="0"/>
        <default class="yaw"><joint axis="0 0 1"/></default>
        <default class="roll"><joint axis="1 0 0"/></default>
        <default class="pitch"><joint axis="0 1 0"/></default>
      </default>
      <default class="trunk"><geom type="box" material="trunk"/></default>
      <default class="limb"><geom type="capsule"/></default>
      <default class="skin"><geom type="capsule" material="skin"/></default>
)";

}  // namespace

const std::vector<DesignParameter>& DesignParameters() {
  static const std::vector<DesignParameter> parameters = {
      {"height", 1.0, 2.2, "m, sole to vertex with the legs straight (robot A: 1.60)"},
      {"mass", 20, 200, "kg (robot A: 60)"},
      {"foot_length", 0.08, 0.6, "m, sole box along x (robot A: 0.22; default scales with height)"},
      {"foot_width", 0.04, 0.4, "m, sole box along y (0.10)"},
      {"heel", 0.0, 0.3, "m, ankle in front of the sole's back edge (0.06)"},
      {"stance", 0.06, 0.8, "m, between the sole centres, = the hip spacing (0.18)"},
      {"knee_bend", 0.0, 1.2, "rad, both knees in the upright keyframe (0.3)"},
  };
  return parameters;
}

void SetDesignParameter(HumanoidDesign* design, const std::string& key, double value) {
  if (key == "height") design->height = value;
  else if (key == "mass") design->mass = value;
  else if (key == "foot_length") design->foot_length = value;
  else if (key == "foot_width") design->foot_width = value;
  else if (key == "heel") design->heel = value;
  else if (key == "stance") design->stance = value;
  else if (key == "knee_bend") design->knee_bend = value;
  else {
    std::string keys;
    for (const DesignParameter& p : DesignParameters()) keys += (keys.empty() ? "" : ", ") + p.key;
    throw Error("unknown robot design parameter '" + key + "' (one of " + keys + ")");
  }
}

void ValidateDesign(const HumanoidDesign& design) {
  const double values[] = {design.height, design.mass, design.FootLength(), design.FootWidth(),
                           design.Heel(), design.Stance(), design.knee_bend};
  const auto& parameters = DesignParameters();
  for (size_t i = 0; i < parameters.size(); ++i) {
    const DesignParameter& p = parameters[i];
    if (!(values[i] >= p.min && values[i] <= p.max)) {
      throw Error("robot design: " + p.key + " = " + Num(values[i]) + " is outside [" +
                  Num(p.min) + ", " + Num(p.max) + "]");
    }
  }
  if (design.Heel() >= design.FootLength()) {
    throw Error("robot design: heel = " + Num(design.Heel()) +
                " puts the ankle beyond the toe (foot_length " + Num(design.FootLength()) + ")");
  }
  if (design.Stance() <= design.FootWidth()) {
    throw Error("robot design: stance = " + Num(design.Stance()) +
                " makes the soles overlap (foot_width " + Num(design.FootWidth()) + ")");
  }
}

std::string DescribeDesign(const HumanoidDesign& design) {
  return "height=" + Num(design.height) + " mass=" + Num(design.mass) +
         " foot_length=" + Num(design.FootLength()) + " foot_width=" + Num(design.FootWidth()) +
         " heel=" + Num(design.Heel()) + " stance=" + Num(design.Stance()) +
         " knee_bend=" + Num(design.knee_bend);
}

std::string HumanoidMjcf(const HumanoidDesign& design, const UprightPose& pose,
                         const std::string& comment) {
  const double s = design.scale();
  const Segment pelvis = Scale(kLowerTrunk, design);
  const Segment chest = Chest(design);
  const Segment head = Scale(kHead, design);
  const Segment thigh = Scale(kThigh, design);
  const Segment shank = Scale(kShank, design);
  const double ankle_height = 0.065 * s, neck_height = 0.39 * s;
  const double legs = ankle_height + Round(shank.length, 5) + Round(thigh.length, 5);
  // the vertex closes the stature: sole, legs, pelvis, chest to the neck, head
  const double vertex = Round(design.height - legs - Round(pelvis.length, 5) - neck_height, 5);
  const double foot_length = design.FootLength(), sole_height = 0.05 * s;

  std::ostringstream out;
  out << "<!--\n" << comment << "\n-->\n<mujoco model=\"humanoid\">\n" << kHeadDefaults
      << "  <statistic center=\"" << Vec({0, 0, 0.8 * s}) << "\" extent=\"" << Num(1.8 * s)
      << "\"/>\n\n" << kAssets << "\n" << kJointDefaults
      << "      <default class=\"sole\">\n        <geom type=\"box\" size=\""
      << Vec({foot_length / 2, design.FootWidth() / 2, sole_height / 2}) << "\" pos=\""
      << Vec({foot_length / 2 - design.Heel(), 0, sole_height / 2 - ankle_height})
      << "\" material=\"shoe\"/>\n      </default>\n    </default>\n  </default>\n\n";

  out << "  <worldbody>\n"
      << "    <light name=\"key\" directional=\"true\" castshadow=\"true\" pos=\"2 -2 4\" "
         "dir=\"-0.4 0.4 -1\"\n           diffuse=\"0.6 0.6 0.6\" specular=\"0.2 0.2 0.2\"/>\n"
      << "    <light name=\"fill\" directional=\"true\" castshadow=\"false\" pos=\"-2 2 4\" "
         "dir=\"0.4 -0.3 -1\"\n           diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
      << "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" material=\"floor\" "
         "contype=\"1\"\n          conaffinity=\"1\"/>\n"
      << "    <camera name=\"side\" mode=\"trackcom\" pos=\"" << Vec({0, -3 * s, s})
      << "\" xyaxes=\"1 0 0 0 0.0665 0.9978\"/>\n"
      << "    <camera name=\"front\" mode=\"trackcom\" pos=\"" << Vec({3 * s, 0, s})
      << "\" xyaxes=\"0 1 0 -0.0665 0 0.9978\"/>\n\n"
      << "    <!-- origin of pelvis = hip joint centres mid-point; soles 3 mm up at qpos0 -->\n"
      << "    <body name=\"pelvis\" pos=\"" << Vec({0, 0, Round(legs + 0.003 * s, 3)})
      << "\" childclass=\"robot\">\n"
      << "      <freejoint name=\"root\"/>\n"
      << "      " << Inertial(pelvis.length - pelvis.com, pelvis) << "\n"
      << "      <geom name=\"pelvis\" class=\"trunk\" size=\""
      << Vec({0.08 * s, design.Stance() / 2 + 0.04 * s, 0.075 * s}) << "\" pos=\""
      << Vec({0, 0, 0.05 * s}) << "\"/>\n\n";
  WriteLeg(out, design, +1);
  WriteLeg(out, design, -1);
  out << "\n      <!-- origin of chest = waist joint at the omphalion -->\n"
      << "      <body name=\"chest\" pos=\"" << Vec({0, 0, Round(pelvis.length, 5)}) << "\">\n"
      << "        " << Hinge("waist_yaw", "yaw", -0.8, 0.8) << "\n"
      << "        " << Hinge("waist_roll", "roll", -0.5, 0.5) << "\n"
      << "        " << Hinge("waist_pitch", "pitch", -0.5, 1.0) << "\n"
      << "        " << Inertial(chest.com, chest) << "\n"
      << "        <geom name=\"chest\" class=\"trunk\" size=\""
      << Vec({0.095 * s, 0.125 * s, 0.175 * s}) << "\" pos=\"" << Vec({0, 0, 0.18 * s})
      << "\"/>\n"
      << "        <body name=\"head\" pos=\"" << Vec({0, 0, neck_height}) << "\">\n"
      << "          " << Hinge("neck_yaw", "yaw", -1.2, 1.2) << "\n"
      << "          " << Hinge("neck_roll", "roll", -0.6, 0.6) << "\n"
      << "          " << Hinge("neck_pitch", "pitch", -1.0, 0.9) << "\n"
      << "          " << Inertial(vertex - head.com, head) << "\n"
      << "          " << Capsule("neck", "skin", 0.04 * s, -0.03 * s, 0.05 * s) << "\n"
      << "          <geom name=\"head\" type=\"sphere\" size=\"" << Num(0.1 * s) << "\" pos=\""
      << Vec({0, 0, vertex - 0.1 * s}) << "\" material=\"skin\"/>\n"
      << "        </body>\n";
  WriteArm(out, design, +1);
  WriteArm(out, design, -1);
  out << "      </body>\n    </body>\n  </worldbody>\n\n  <actuator>\n";
  const std::vector<std::string> hinges = HingeNames();
  for (const std::string& joint : hinges) {
    out << "    <motor name=\"" << joint << "\" joint=\"" << joint << "\"/>\n";
  }
  const double h = pose.hip_pitch, k = design.knee_bend, a = -(pose.hip_pitch + design.knee_bend);
  out << "  </actuator>\n\n  <keyframe>\n"
      << "    <!-- pos, quat wxyz; legs l/r (hip y r p, knee, ankle p r); waist y r p;\n"
      << "         neck y r p; arms l/r (shoulder p r y, elbow, wrist y p r) -->\n"
      << "    <key name=\"upright\" qpos=\"" << Vec({pose.base_x, 0, pose.base_z, 1, 0, 0, 0})
      << "\n      " << Vec({0, 0, h, k, a, 0, 0, 0, h, k, a, 0}) << "\n      0 0 0 0 0 0\n"
      << "      0 0.1 0 -0.3 0 0 0 0 -0.1 0 -0.3 0 0 0\"/>\n  </keyframe>\n</mujoco>\n";
  return out.str();
}

double Round(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

}  // namespace hbal
