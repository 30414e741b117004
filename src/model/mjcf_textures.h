// an mjcf text without its textures, for a load that makes no pictures.
#ifndef HBAL_MODEL_MJCF_TEXTURES_H_
#define HBAL_MODEL_MJCF_TEXTURES_H_

#include <string>

namespace hbal {

// the text with every <texture> element and every material's texture="..." attribute blanked
// (spaces, the newlines kept, so that each line stays where it was); comments, cdata and
// processing instructions left as they are. textures are pictures only: mujoco generates a
// builtin one or decodes its png at the load (robot A's two 512 x 512 textures: 38 of its 48 ms)
// and no physics reads them
std::string BlankTextures(const std::string& mjcf);

}  // namespace hbal

#endif  // HBAL_MODEL_MJCF_TEXTURES_H_
