// what a model needs of mujoco 3 where a mujoco 2.2.2 build refuses it: mujoco's parser names
// the element and attribute it does not know, and whether mujoco 3.5.0 has them is in a table
// (made by tools/dev/mujoco3_only_names.py from 3.5.0's schema and 2.2.2's parser).
#ifndef HBAL_MODEL_MUJOCO3_ONLY_H_
#define HBAL_MODEL_MUJOCO3_ONLY_H_

#include <optional>
#include <string>

namespace hbal {

// mujoco 2.2.2's schema error on file ("Schema violation: unrecognized attribute: 'dampratio'
// Element 'position', line 10") on an element or attribute that mujoco 3.5.0 has, as
// "FILE:10: <position>'s attribute 'dampratio' needs MuJoCo 3 (this build uses MuJoCo 2.2.2;
// see docs/reference.md#mujoco-3)"; "FILE: ..." where 2.2.2 gives no line (line 0: in an
// included file). nullopt for any other message
std::optional<std::string> NeedsMujoco3(const std::string& file,
                                        const std::string& mujoco_message,
                                        const std::string& build_version);

}  // namespace hbal

#endif  // HBAL_MODEL_MUJOCO3_ONLY_H_
