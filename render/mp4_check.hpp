#pragma once
// What an MP4 file holds, read from its box structure (ISO/IEC 14496-12): ffmpeg can exit 0
// after "Error writing trailer" (a full disk), leaving a file with no 'moov' box that no
// player opens, so a video is judged by what was written, not by ffmpeg's exit status.
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>

namespace testbed::render {

// The first track's sample (frame) count, or why the file is not a complete MP4: its
// top-level boxes must tile the file exactly and include 'ftyp', 'mdat' and 'moov', and
// moov/trak/mdia/minf/stbl/stsz must be there.
std::variant<std::uint64_t, std::string> mp4_sample_count(const std::filesystem::path& file);

}  // namespace testbed::render
