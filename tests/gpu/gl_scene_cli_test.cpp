// `aclight render --portal` on `aclight synth assets` output (docs/gpu.md "Command
// line"): the sky pass is the default with --portal and fills the sky above the horizon that
// --sky none leaves black; --objects draws the LandBlockInfo's house and trees.
#include <string>

#include "aclight/image.hpp"
#include "gpu/gl_test_support.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

#ifdef ACLIGHT_CLI
class GlSceneCli : public ::testing::Test {
 protected:
  // Each test its own directory (test::TempDir): ctest runs these cases in parallel, and a shared
  // frame.png let one case read the other's frame.
  void SetUp() override {
    dir_ = tmp_.path().string();
    ASSERT_EQ(test::run_cli("synth assets -o \"" + dir_ + "\"").code, 0);
  }
  Result<RgbaImage> render(const std::string& flags) {
    const std::string out = dir_ + "/frame.png";
    // Looking east-north-east over block 0xAAB5 at the house (world 32712, 34824, 54).
    const test::CliRun r = test::run_cli("render builtin --portal \"" + dir_ +
                                         "/client_portal.dat\" --eye 32680,34790,75 "
                                         "--target 32712,34824,58 --t 0.4 --size 160x90 " +
                                         flags + " -o \"" + out + "\"");
    if (r.code != 0) return Error{ErrorCode::kBadValue, r.err};
    return read_png_rgba(out);
  }
  static int sum(const RgbaImage& img, int x, int y) {
    const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
    return p[0] + p[1] + p[2];
  }
  test::TempDir tmp_;
  std::string dir_;
};

TEST_F(GlSceneCli, SkyPassIsTheDefaultWithPortal) {
  ACLIGHT_REQUIRE_GL(ctx);
  auto sky = render("");
  ASSERT_TRUE(sky.ok()) << sky.error().message;
  auto none = render("--sky none");
  ASSERT_TRUE(none.ok()) << none.error().message;
  // The top right corner is above the horizon: black under --sky none, the dome otherwise.
  EXPECT_EQ(sum(*none, 150, 2), 0);
  EXPECT_GT(sum(*sky, 150, 2), 60);
}

TEST_F(GlSceneCli, ObjectsDrawTheHouse) {
  ACLIGHT_REQUIRE_GL(ctx);
  auto with = render("--objects");
  ASSERT_TRUE(with.ok()) << with.error().message;
  auto without = render("");
  ASSERT_TRUE(without.ok()) << without.error().message;
  int changed = 0;
  for (int y = 0; y < with->height; ++y)
    for (int x = 0; x < with->width; ++x) changed += sum(*with, x, y) != sum(*without, x, y);
  EXPECT_GT(changed, 50);  // the house and the trees
}

TEST_F(GlSceneCli, ObjectsNeedAPortal) {
  EXPECT_NE(test::run_cli("render builtin --t 0.4 --objects -o \"" + dir_ + "/x.png\"").code, 0);
  EXPECT_NE(test::run_cli("render builtin --t 0.4 --sky retail -o \"" + dir_ + "/x.png\"").code, 0);
}
#endif

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
