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

TEST(DiffCliTest, BrightnessMaskAndHeatmap) {
  const fs::path dir = fs::temp_directory_path() / "aclight_diff_cli_mask_test";
  fs::create_directories(dir);
  const auto file = [&](const char* name) { return (dir / name).string(); };
  // A: 2x1 grey 100. B: pixel 0 grey 103 (ΔL* +1.225, python3 as in diff_mask_heatmap_test.cpp),
  // pixel 1 (120, 100, 100) (ΔE2000 9.827279451 → heat grey round(250.60) = 251). The mask keeps
  // pixel 0 only (pixel 1 transparent).
  RgbaImage a = uniform(2, 1, 100, 100, 100), b = a, mask = uniform(2, 1, 255, 255, 255);
  b.rgba = {103, 103, 103, 255, 120, 100, 100, 255};
  mask.rgba[7] = 0;
  ASSERT_TRUE(write_png_rgba(file("a.png"), a).ok());
  ASSERT_TRUE(write_png_rgba(file("b.png"), b).ok());
  ASSERT_TRUE(write_png_rgba(file("m.png"), mask).ok());

  test::CliRun r = test::run_cli("diff --json --mask " + file("m.png") + " --heatmap " +
                                 file("h.png") + " " + file("a.png") + " " + file("b.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pixels"], 1);
  EXPECT_EQ(j["masked"], 1);
  EXPECT_EQ(j["mean_shift"], nlohmann::json::array({3.0, 3.0, 3.0}));
  EXPECT_NEAR(j["mean_delta_lab"][0].get<double>(), 43.600073732 - 42.374603257, 1e-8);
  EXPECT_EQ(j["brightness"], "lighter");
  EXPECT_EQ(j["verdict"], "neutral");
  EXPECT_EQ(j["heatmap"], file("h.png"));
  auto heat = read_png_rgba(file("h.png"));
  ASSERT_TRUE(heat.ok()) << heat.error().message;
  EXPECT_EQ(heat->rgba[3], 255);  // pixel 0 included: opaque
  EXPECT_EQ(heat->rgba[4], 0);    // pixel 1 masked: (0, 0, 0, 0)
  EXPECT_EQ(heat->rgba[7], 0);

  // Without the mask the heat map shows pixel 1, and the text report names the verdicts.
  r = test::run_cli("diff --heatmap " + file("h2.png") + " " + file("a.png") + " " + file("b.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("brightness: B is lighter than A"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("wrote " + file("h2.png")), std::string::npos) << r.err;
  heat = read_png_rgba(file("h2.png"));
  ASSERT_TRUE(heat.ok());
  EXPECT_EQ(std::vector<std::uint8_t>(heat->rgba.begin() + 4, heat->rgba.end()),
            (std::vector<std::uint8_t>{251, 251, 251, 255}));

  // A mask of another size, a mask that excludes everything, a heat map that cannot be written:
  // data errors (1), nothing on stdout, no heat map left behind.
  ASSERT_TRUE(write_png_rgba(file("m3.png"), uniform(3, 1, 255, 255, 255)).ok());
  ASSERT_TRUE(write_png_rgba(file("m0.png"), uniform(2, 1, 0, 0, 0)).ok());
  for (const std::string& bad :
       {"--mask " + file("m3.png") + " --heatmap " + file("h3.png"), "--mask " + file("m0.png"),
        "--mask " + file("missing.png"), "--heatmap " + file("no/such/dir/h.png")}) {
    r = test::run_cli("diff --json " + bad + " " + file("a.png") + " " + file("b.png"));
    EXPECT_EQ(r.code, 1) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
  EXPECT_FALSE(fs::exists(file("h3.png")));
  fs::remove_all(dir);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
