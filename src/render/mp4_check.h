// whether an mp4 file is whole: ffmpeg can exit 0 on a disk that filled up and leave a video
// cut short (no moov box), which must never be renamed into place.
#ifndef HBAL_RENDER_MP4_CHECK_H_
#define HBAL_RENDER_MP4_CHECK_H_

#include <string>

namespace hbal {

// "" when the file's top-level boxes tile it exactly, the first an ftyp and a moov and an mdat
// among them; else what is wrong, in a few words ("cut short: the mdat box at byte 48 needs
// 52301 bytes, 4048 are left")
std::string Mp4Problem(const std::string& path);

}  // namespace hbal

#endif  // HBAL_RENDER_MP4_CHECK_H_
