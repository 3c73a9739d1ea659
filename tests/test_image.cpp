// Images: PNG round trips and errors, and the comparison the golden tests rest on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "image_comparison.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

Image filled(int w, int h, std::uint8_t value) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(static_cast<std::size_t>(w) * h * 4, value);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

std::string tempPath(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

TEST(Image, PngRoundTripKeepsEveryPixel) {
  Image image = filled(7, 5, 0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      image.pixel(x, y)[0] = static_cast<std::uint8_t>(x * 30);
      image.pixel(x, y)[1] = static_cast<std::uint8_t>(y * 50);
      image.pixel(x, y)[2] = static_cast<std::uint8_t>(x * y);
    }
  const std::string path = tempPath("kinelab-roundtrip.png");
  writePng(image, path);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(Image, ErrorsNameTheFile) {
  try {
    writePng(filled(2, 2, 9), "/no/such/folder/out.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), "/no/such/folder/out.png");
  }
  const std::string garbage = tempPath("kinelab-garbage.png");
  std::ofstream(garbage) << "not a png";
  try {
    readPng(garbage);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), garbage);
  }
  EXPECT_THROW(readPng(tempPath("kinelab-missing.png")), std::runtime_error);
}

TEST(Image, AHeaderClaimingAGiantImageIsRefusedBeforeAnythingIsAllocated) {
  // tests/data/huge-header.png: a valid signature and IHDR for 100000 x 100000 (40 GB as RGBA).
  const std::string path = dataFile("huge-header.png");
  try {
    readPng(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read image " + path + ": 100000x100000 is larger than 8192 pixels a side");
  }
}

TEST(Image, ComparisonCountsPixelsOverTheBoundAndFindsTheWorst) {
  const Image expected = filled(10, 10, 100);
  Image actual = expected;
  actual.pixel(3, 4)[1] = 130;  // 30 over
  actual.pixel(5, 5)[2] = 108;  // 8: at the bound, passes
  actual.pixel(9, 0)[0] = 91;   // 9 under
  const ImageDifference d = compareImages(actual, expected, 8);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels, 100);
  EXPECT_EQ(d.failing_pixels, 2);
  EXPECT_EQ(d.worst, 30);
  EXPECT_EQ(d.worst_x, 3);
  EXPECT_EQ(d.worst_y, 4);
  EXPECT_NEAR(d.mean, (30 + 8 + 9) / 100.0, 1e-12);
  EXPECT_FALSE(compareImages(filled(10, 9, 100), expected, 8).same_size);
  // The diff image marks the changed pixels in red and leaves the rest grey.
  const Image diff = differenceImage(actual, expected, 16);
  EXPECT_EQ(diff.pixel(3, 4)[0], 255);
  EXPECT_LT(diff.pixel(3, 4)[1], 100);
  EXPECT_EQ(diff.pixel(0, 9)[0], diff.pixel(0, 9)[1]);
}

}  // namespace
}  // namespace kinelab::test
