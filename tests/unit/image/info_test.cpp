#include "image/info.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using image::Image;

std::string data(const std::string& name) {
  return std::string(RIBKIT_SOURCE_DIR) + "/tests/data/images/" + name;
}

std::string find(const image::ImageInfo& info, const std::string& key) {
  for (const auto& [k, v] : info.metadata)
    if (k == key) return v;
  return "<missing>";
}

TEST(ReadInfo, TiledMipMappedExr) {
  const image::ImageInfo info = image::read_info(data("mip_tiled.exr"));
  EXPECT_EQ(info.format_name, "openexr");
  EXPECT_EQ(info.width, 32);
  EXPECT_EQ(info.height, 16);
  EXPECT_EQ(info.channels, 3);
  EXPECT_EQ(info.channel_names, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(info.data_type, "half");
  EXPECT_EQ(info.tile_width, 16);
  EXPECT_EQ(info.tile_height, 16);
  EXPECT_EQ(info.miplevels, 6);  // 32x16 16x8 8x4 4x2 2x1 1x1
  EXPECT_EQ(info.subimages, 1);
  EXPECT_EQ(find(info, "compression"), "\"zip\"");
  EXPECT_EQ(find(info, "textureformat"), "\"Plain Texture\"");
  const std::string text = image::to_string(info);
  EXPECT_NE(text.find("32x16, 3 channels (R, G, B), half, openexr"), std::string::npos) << text;
  EXPECT_NE(text.find("tiles 16x16, 6 mip levels, 1 subimage"), std::string::npos) << text;
  EXPECT_NE(text.find("  compression = \"zip\"\n"), std::string::npos) << text;
}

TEST(ReadInfo, ScanlinePngWithAlpha) {
  const image::ImageInfo info = image::read_info(data("checker_rgba.png"));
  EXPECT_EQ(info.format_name, "png");
  EXPECT_EQ(info.width, 12);
  EXPECT_EQ(info.height, 8);
  EXPECT_EQ(info.channels, 4);
  EXPECT_EQ(info.alpha_channel, 3);
  EXPECT_EQ(info.data_type, "uint8");
  EXPECT_EQ(info.tile_width, 0);
  EXPECT_EQ(info.miplevels, 1);
  EXPECT_NE(image::to_string(info).find("scanlines, 1 mip level"), std::string::npos);
}

TEST(ReadInfo, WhatWriteWroteReadsBack) {
  const fs::path dir = fs::path(RIBKIT_BIN_DIR).parent_path() / "tmp" /
                       ("unit_image_info." + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "grey.tif").string();
  Image img(5, 3, 1);
  image::write(path, img, {image::PixelType::uint16, {}});
  const image::ImageInfo info = image::read_info(path);
  EXPECT_EQ(info.format_name, "tiff");
  EXPECT_EQ(info.width, 5);
  EXPECT_EQ(info.height, 3);
  EXPECT_EQ(info.channels, 1);
  EXPECT_EQ(info.data_type, "uint16");
  std::error_code ec;
  fs::remove_all(dir, ec);  // build/tmp itself stays: other test programs share it
}

TEST(ReadInfo, MissingOrBadFileThrowsNamingIt) {
  try {
    image::read_info("/nonexistent/nothing.exr");
    FAIL() << "no exception";
  } catch (const image::ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nothing.exr"), std::string::npos);
  }
  EXPECT_THROW(image::read_info(std::string(RIBKIT_SOURCE_DIR) + "/README.md"), image::ImageError);
}

}  // namespace
