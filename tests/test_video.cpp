// Videos for lessons: `kinelab render --video` decoded back (frame count, size, rate, codec) and
// one frame compared with the PNG of the same moment; the writer's refusals and its cleanup.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "image_comparison.hpp"
#include "video_decoder.hpp"
#include "video_writer.hpp"

namespace kinelab::test {
namespace {

TEST(Video, TheRunDecodesBackFrameForFrameAndMatchesThePngOfItsMoment) {
  std::filesystem::remove("lesson.mp4");
  // 40 s at 4x and 5 fps: 51 frames (t = 0, 0.8, .., 40 s), small enough for a quick test.
  const CliRun run = runKinelab("render seed-transpose --video lesson.mp4 --fps 5 --speed 4 --size 320x180");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "Wrote lesson.mp4 (51 frames, 320x180 at 5 fps, libx264, the run at 4x)")) << run.out;
  const DecodedVideo video = decodeVideo("lesson.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, 320);
  EXPECT_EQ(video.height, 180);
  EXPECT_DOUBLE_EQ(video.fps, 5.0);
  ASSERT_EQ(video.frames.size(), 51u);
  // Frame 25 is t = 25 x 4 / 5 = 20 s.
  ASSERT_EQ(runKinelab("render seed-transpose -o lesson-20s.png --time 20 --size 320x180").status, 0);
  const Image still = readPng("lesson-20s.png");
  // H.264 at CRF 18 with 4:2:0 chroma smears thin coloured lines over a pixel or two, and the
  // limited-range YUV round trip moves every pixel by a unit or two: a pixel fails past 48/255,
  // 3 % may fail and the mean must stay under 6/255 (measured: 1.1 % and 4.0 at 320x180). The
  // frame of another moment, t = 4 s, fails 8.5 % with a mean of 14: checked below.
  const ImageDifference same = compareImages(video.frames[25], still, 48);
  EXPECT_LT(same.failingFraction(), 0.03) << same.failing_pixels << " pixels, worst " << same.worst;
  EXPECT_LT(same.mean, 6.0);
  const ImageDifference other = compareImages(video.frames[5], still, 48);
  EXPECT_GT(other.failingFraction(), 0.03) << "frame 5 (t = 4 s) passed for t = 20 s: the comparison is blind";
  EXPECT_GT(other.mean, 6.0);
}

TEST(Video, BadRequestsAreOneClearLine) {
  expectRefused({{"render seed-inverse --video run.avi", "--video: the output must be a .mp4 file"},
                 {"render seed-inverse --video run.mp4 --size 321x180", "a video's sides must be even"},
                 {"render seed-inverse --video run.mp4 --fps 0", "--fps"},
                 {"render seed-inverse --video run.mp4 --speed 0.001", "--speed"},
                 {"render seed-inverse --video run.mp4 --speed 0.01 --fps 120", "at most 36,000 frames"},
                 {"render seed-inverse -o x.png --fps 10", "--fps and --speed go with --video"},
                 {"render puma560 --video run.mp4", "has no run to film"},
                 {"render seed-inverse --video /no/such/folder/run.mp4", "no folder /no/such/folder"}});
}

TEST(VideoWriter, AnUnfinishedVideoLeavesNoFileAndAWrongFrameIsRefused) {
  std::filesystem::remove("unfinished.mp4");
  {
    VideoWriter writer("unfinished.mp4", 64, 32, 10);
    Image frame;
    frame.width = 64;
    frame.height = 32;
    frame.rgba.assign(64 * 32 * 4, 128);
    writer.write(frame);
    Image wrong = frame;
    wrong.width = 32;
    EXPECT_THROW(writer.write(wrong), std::invalid_argument);
  }  // destroyed without finish(): an interrupted render
  EXPECT_FALSE(std::filesystem::exists("unfinished.mp4"));
  for (const auto& entry : std::filesystem::directory_iterator("."))
    EXPECT_EQ(entry.path().filename().string().find(".unfinished.mp4."), std::string::npos)
        << entry.path() << " left behind";
  EXPECT_THROW(VideoWriter("odd.mp4", 63, 32, 10), VideoError);
}

}  // namespace
}  // namespace kinelab::test
