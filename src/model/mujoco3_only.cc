#include "model/mujoco3_only.h"

#include <initializer_list>
#include <regex>

namespace hbal {
namespace {

// made by tools/dev/mujoco3_only_names.py against mujoco 3.5.0's sources and debian's 2.2.2
// the elements mujoco 3.5.0 has and 2.2.2 does not know (no element of that name in 2.2.2)
constexpr const char* kElements[] = {
    "attach", "camprojection", "deformable", "distance", "e_kinetic", "e_potential", "extension",
    "flex", "flexcomp", "flexvert", "frame", "fromto", "insidesite", "jointactuatorfrc", "layer",
    "model", "normal", "plugin", "replicate", "tactile", "tendonactuatorfrc"
};

// element: its attributes that 3.5.0 has and 2.2.2 refuses on every element of that name
struct ElementAttributes {
  const char* element;
  std::initializer_list<const char*> attributes;
};
const ElementAttributes kAttributes[] = {
    {"accelerometer", {"delay", "interp", "interval", "nsample"}},
    {"actuatorfrc", {"delay", "interp", "interval", "nsample"}},
    {"actuatorpos", {"delay", "interp", "interval", "nsample"}},
    {"actuatorvel", {"delay", "interp", "interval", "nsample"}},
    {"adhesion", {"delay", "interp", "nsample"}},
    {"ballangvel", {"delay", "interp", "interval", "nsample"}},
    {"ballquat", {"delay", "interp", "interval", "nsample"}},
    {"body", {"gravcomp", "sleep"}},
    {"camera", {"focal", "focalpixel", "output", "principal", "principalpixel", "projection",
                "resolution", "sensorsize"}},
    {"clock", {"delay", "interp", "interval", "nsample"}},
    {"compiler", {"alignfree", "assetdir", "saveinertial"}},
    {"composite", {"curve", "initial", "quat", "size", "vertex"}},
    {"connect", {"site1", "site2"}},
    {"cylinder", {"delay", "interp", "nsample"}},
    {"damper", {"delay", "interp", "nsample"}},
    {"fixed", {"actuatorfrclimited", "actuatorfrcrange", "armature"}},
    {"flag", {"autoreset", "damper", "eulerdamp", "invdiscrete", "island", "midphase", "nativeccd",
              "sleep", "spring"}},
    {"force", {"delay", "interp", "interval", "nsample"}},
    {"frameangacc", {"delay", "interp", "interval", "nsample"}},
    {"frameangvel", {"delay", "interp", "interval", "nsample"}},
    {"framelinacc", {"delay", "interp", "interval", "nsample"}},
    {"framelinvel", {"delay", "interp", "interval", "nsample"}},
    {"framepos", {"delay", "interp", "interval", "nsample"}},
    {"framequat", {"delay", "interp", "interval", "nsample"}},
    {"framexaxis", {"delay", "interp", "interval", "nsample"}},
    {"frameyaxis", {"delay", "interp", "interval", "nsample"}},
    {"framezaxis", {"delay", "interp", "interval", "nsample"}},
    {"freejoint", {"align"}},
    {"general", {"actdim", "actearly", "delay", "interp", "nsample"}},
    {"global", {"bvactive", "cameraid", "ellipsoidinertia", "orthographic", "realtime"}},
    {"gyro", {"delay", "interp", "interval", "nsample"}},
    {"hfield", {"content_type", "elevation"}},
    {"intvelocity", {"dampratio", "delay", "inheritrange", "interp", "kv", "nsample"}},
    {"joint", {"actuatorfrclimited", "actuatorfrcrange", "actuatorgravcomp"}},
    {"jointlimitfrc", {"delay", "interp", "interval", "nsample"}},
    {"jointlimitpos", {"delay", "interp", "interval", "nsample"}},
    {"jointlimitvel", {"delay", "interp", "interval", "nsample"}},
    {"jointpos", {"delay", "interp", "interval", "nsample"}},
    {"jointvel", {"delay", "interp", "interval", "nsample"}},
    {"lengthrange", {"interval"}},
    {"light", {"bulbradius", "intensity", "range", "texture", "type"}},
    {"magnetometer", {"delay", "interp", "interval", "nsample"}},
    {"material", {"metallic", "roughness"}},
    {"mesh", {"builtin", "content_type", "inertia", "material", "maxhullvert", "params"}},
    {"motor", {"delay", "interp", "nsample"}},
    {"muscle", {"delay", "interp", "nsample", "tausmooth"}},
    {"option", {"actuatorgroupdisable", "ccd_iterations", "ccd_tolerance", "ls_iterations",
                "ls_tolerance", "o_friction", "sdf_initpoints", "sdf_iterations",
                "sleep_tolerance"}},
    {"pair", {"solreffriction"}},
    {"position", {"dampratio", "delay", "inheritrange", "interp", "kv", "nsample", "timeconst"}},
    {"rangefinder", {"camera", "data", "delay", "interp", "interval", "nsample"}},
    {"rgba", {"bv", "bvactive", "frustum"}},
    {"scale", {"frustum"}},
    {"size", {"memory"}},
    {"spatial", {"actuatorfrclimited", "actuatorfrcrange", "armature"}},
    {"subtreeangmom", {"delay", "interp", "interval", "nsample"}},
    {"subtreecom", {"delay", "interp", "interval", "nsample"}},
    {"subtreelinvel", {"delay", "interp", "interval", "nsample"}},
    {"tendonlimitfrc", {"delay", "interp", "interval", "nsample"}},
    {"tendonlimitpos", {"delay", "interp", "interval", "nsample"}},
    {"tendonlimitvel", {"delay", "interp", "interval", "nsample"}},
    {"tendonpos", {"delay", "interp", "interval", "nsample"}},
    {"tendonvel", {"delay", "interp", "interval", "nsample"}},
    {"texture", {"colorspace", "content_type", "nchannel"}},
    {"torque", {"delay", "interp", "interval", "nsample"}},
    {"touch", {"delay", "interp", "interval", "nsample"}},
    {"velocimeter", {"delay", "interp", "interval", "nsample"}},
    {"velocity", {"delay", "interp", "nsample"}},
    {"weld", {"site1", "site2"}},
};

bool NewElement(const std::string& element) {
  for (const char* name : kElements) {
    if (element == name) return true;
  }
  return false;
}

bool NewAttribute(const std::string& element, const std::string& attribute) {
  for (const ElementAttributes& entry : kAttributes) {
    if (element != entry.element) continue;
    for (const char* name : entry.attributes) {
      if (attribute == name) return true;
    }
  }
  return false;
}

}  // namespace

std::optional<std::string> NeedsMujoco3(const std::string& file,
                                        const std::string& mujoco_message,
                                        const std::string& build_version) {
  static const std::regex kAttribute(
      R"(Schema violation: unrecognized attribute: '([^']+)'\s+Element '([^']+)', line (\d+))");
  static const std::regex kElement(
      R"(Schema violation: unrecognized element\s+Element '([^']+)', line (\d+))");
  std::smatch match;
  std::string what, line;
  if (std::regex_search(mujoco_message, match, kAttribute) &&
      NewAttribute(match[2], match[1])) {
    what = "<" + match[2].str() + ">'s attribute '" + match[1].str() + "'";
    line = match[3];
  } else if (std::regex_search(mujoco_message, match, kElement) && NewElement(match[1])) {
    what = "element <" + match[1].str() + ">";
    line = match[2];
  } else {
    return std::nullopt;
  }
  return file + (line == "0" ? ": " : ":" + line + ": ") + what +
         " needs MuJoCo 3 (this build uses MuJoCo " + build_version +
         "; see docs/reference.md#mujoco-3)";
}

}  // namespace hbal
