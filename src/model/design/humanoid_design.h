// the parameters of the project's humanoid: stature and mass scale de leva's segments, the feet
// and the stance are design choices. the defaults are robot a (mjcf/humanoid.xml).
#ifndef HBAL_MODEL_DESIGN_HUMANOID_DESIGN_H_
#define HBAL_MODEL_DESIGN_HUMANOID_DESIGN_H_

#include <optional>
#include <string>
#include <vector>

namespace hbal {

// robot a's stature and mass, the reference the layout lengths are given at
inline constexpr double kReferenceHeight = 1.60;
inline constexpr double kReferenceMass = 60.0;

struct HumanoidDesign {
  double height = kReferenceHeight;  // m, sole to vertex with the legs straight
  double mass = kReferenceMass;      // kg
  // unset: robot a's value scaled by height / 1.60
  std::optional<double> foot_length;  // m, the sole box along x (robot a: 0.22)
  std::optional<double> foot_width;   // m, the sole box along y (0.10)
  std::optional<double> heel;         // m, the ankle in front of the sole's back edge (0.06)
  std::optional<double> stance;       // m, between the sole centres = the hip spacing (0.18)
  double knee_bend = 0.3;             // rad, both knees in the upright keyframe

  double scale() const { return height / kReferenceHeight; }
  double FootLength() const { return foot_length.value_or(0.22 * scale()); }
  double FootWidth() const { return foot_width.value_or(0.10 * scale()); }
  double Heel() const { return heel.value_or(0.06 * scale()); }
  double Stance() const { return stance.value_or(0.18 * scale()); }
};

// one design parameter: its key (scenario yaml and `hbal robot --key`), range and meaning
struct DesignParameter {
  std::string key;
  double min;
  double max;
  std::string help;
};
const std::vector<DesignParameter>& DesignParameters();

// sets a parameter by key ("foot_length"); throws Error naming the key or the value
void SetDesignParameter(HumanoidDesign* design, const std::string& key, double value);

// throws Error naming the parameter when the design cannot be built (a range, the heel
// outside the sole, soles that overlap)
void ValidateDesign(const HumanoidDesign& design);

// "height=1.6 mass=60 foot_length=0.26 ...": every parameter, for headers and manifests
std::string DescribeDesign(const HumanoidDesign& design);

// the upright keyframe's free values (the rest of it is fixed by the design)
struct UprightPose {
  double hip_pitch = 0;  // rad, both legs; ankle pitch = −(hip pitch + knee) keeps soles flat
  double base_x = 0;     // m
  double base_z = 0;     // m
};

// the mjcf text of the design with `pose` as its upright keyframe; `comment` (one or more
// lines) opens the file
std::string HumanoidMjcf(const HumanoidDesign& design, const UprightPose& pose,
                         const std::string& comment);

// value rounded to `decimals` decimal places (the lengths and masses a design file writes)
double Round(double value, int decimals);

}  // namespace hbal

#endif  // HBAL_MODEL_DESIGN_HUMANOID_DESIGN_H_
