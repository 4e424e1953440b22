#pragma once
// testbed bench render: frames per second of rendering a recorded keepaway episode at
// 1280x720 and 640x480, split into drawing, read-back, PNG encoding and video encoding,
// each against a baseline measured in the same run (issue 6 targets: drawing at most 2x
// an empty clear + read-back; an MP4 end to end at least 0.8x the rate of piping
// already-drawn frames into ffmpeg alone).
namespace testbed::cli {

int render_bench(int repeats, bool json);

}  // namespace testbed::cli
