// `aclight diff` as a user runs it: the real program on PNG files in a temporary directory.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "aclight/image_diff.hpp"
#include "support/cli_runner.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

namespace fs = std::filesystem;

RgbaImage uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  RgbaImage img{w, h, {}};
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
  return img;
}

TEST(DiffCliTest, JsonReportAndErrors) {
  const fs::path dir = fs::temp_directory_path() / "aclight_diff_cli_test";
  fs::create_directories(dir);
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string(),
                    c = (dir / "c.png").string();
  ASSERT_TRUE(write_png_rgba(a, uniform(4, 4, 100, 100, 100)).ok());
  ASSERT_TRUE(write_png_rgba(b, uniform(4, 4, 110, 100, 90)).ok());
  ASSERT_TRUE(write_png_rgba(c, uniform(4, 5, 100, 100, 100)).ok());

  // Every pixel grey 100 → (110, 100, 90): shift (+10, 0, −10), warmth +20 → warmer; ΔE2000 of
  // that pair 6.658846101 (python3, see image_diff_test.cpp), so mean = p95 = max.
  test::CliRun r = test::run_cli("diff --json " + a + " " + b);
  ASSERT_EQ(r.code, 0);
  auto j = nlohmann::json::parse(r.out);  // exactly one JSON object on stdout
  EXPECT_EQ(j["width"], 4);
  EXPECT_EQ(j["height"], 4);
  EXPECT_EQ(j["mean_shift"], nlohmann::json::array({10.0, 0.0, -10.0}));
  EXPECT_NEAR(j["delta_e_mean"].get<double>(), 6.658846101, 1e-8);
  EXPECT_NEAR(j["delta_e_p95"].get<double>(), 6.658846101, 1e-8);
  EXPECT_EQ(j["verdict"], "warmer");
  EXPECT_EQ(j["warmth"], 20.0);

  EXPECT_EQ(test::run_cli("diff " + a + " " + c).code, 1);  // different sizes
  EXPECT_EQ(test::run_cli("diff " + a + " " + (dir / "missing.png").string()).code, 1);
  EXPECT_EQ(test::run_cli("diff " + a).code, 2);  // usage
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aclight
