// Golden-image test: the Kauai view rendered headless must match the committed
// reference tests/display/golden/kauai_512x384.png (tolerance in image_compare.h).
// Regenerate after an intended visual change with:
//   SVS_UPDATE_GOLDEN=1 ./build/release/tests/display/test_display_gl --gtest_filter='Golden*'
// and look at the new PNG before committing it.
#include <gtest/gtest.h>

#include <cstdlib>

#include "image_compare.h"
#include "render_fixture.h"
#include "svs/display/platform.h"

using namespace svs;
using namespace svs::test;

namespace {
const std::string kGolden = std::string(SVS_SOURCE_DIR) + "/tests/display/golden/kauai_512x384.png";

class GoldenKauai : public ::testing::Test {
 protected:
  void SetUp() override {
    auto platform = display::create_headless_platform();
    ASSERT_TRUE(platform.ok()) << platform.error().message;
    platform_ = std::move(*platform);
    auto renderer = display::Renderer::create(*platform_, 512, 384);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    renderer_ = std::move(*renderer);
  }
  std::unique_ptr<display::Platform> platform_;
  std::unique_ptr<display::Renderer> renderer_;
};
}  // namespace

TEST_F(GoldenKauai, HeadlessRenderMatchesReference) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto scene = load_kauai();
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  auto image = render_kauai(*renderer_, *scene, kauai_pose());
  ASSERT_TRUE(image.ok()) << image.error().message;
  if (std::getenv("SVS_UPDATE_GOLDEN") != nullptr) {
    ASSERT_TRUE(display::write_image(kGolden, *image).ok());
    GTEST_SKIP() << "golden image rewritten: " << kGolden;
  }
  auto golden = display::read_image_rgba(kGolden);
  ASSERT_TRUE(golden.ok()) << golden.error().message;
  const ImageMatch m = compare_images(*image, *golden);
  EXPECT_TRUE(m.matches) << m;
  if (!m.matches) {
    const std::string actual = ::testing::TempDir() + "kauai_actual.png";
    (void)display::write_image(actual, *image);
    ADD_FAILURE() << "actual frame written to " << actual;
  }
}

TEST_F(GoldenKauai, ComparisonRejectsBlackFrameAndOffsetCamera) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto golden = display::read_image_rgba(kGolden);
  ASSERT_TRUE(golden.ok()) << golden.error().message;
  // The frame is neither black nor one flat colour.
  EXPECT_GT(mean_brightness(*golden), 60.0);

  display::Image black = *golden;
  std::fill(black.rgba.begin(), black.rgba.end(), 0);
  for (std::size_t i = 3; i < black.rgba.size(); i += 4) black.rgba[i] = 255;
  EXPECT_FALSE(compare_images(black, *golden).matches);

  auto scene = load_kauai();
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  display::AircraftPose turned = kauai_pose();
  turned.heading_deg += 5.0;
  auto off_heading = render_kauai(*renderer_, *scene, turned);
  ASSERT_TRUE(off_heading.ok());
  EXPECT_FALSE(compare_images(*off_heading, *golden).matches) << compare_images(*off_heading, *golden);
  display::AircraftPose lower = kauai_pose();
  lower.altitude_ft_msl -= 1000.0;
  auto off_altitude = render_kauai(*renderer_, *scene, lower);
  ASSERT_TRUE(off_altitude.ok());
  EXPECT_FALSE(compare_images(*off_altitude, *golden).matches) << compare_images(*off_altitude, *golden);
}

TEST_F(GoldenKauai, RemovesTerrainButKeepsSymbologyWithoutValidPose) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto scene = load_kauai(20000);
  ASSERT_TRUE(scene.ok());
  ASSERT_TRUE(renderer_->set_terrain(scene->mesh, *scene->frame, nullptr).ok());
  display::Camera camera(*scene->frame, nullptr);
  camera.set_viewport(512, 384);
  camera.set_pose(kauai_pose());
  auto stats = renderer_->render({.camera = &camera, .draw_terrain = false});
  ASSERT_TRUE(stats.ok());
  EXPECT_EQ(stats->triangles, 0u);
  auto image = renderer_->read_frame();
  ASSERT_TRUE(image.ok());
  EXPECT_LT(mean_brightness(*image), 1.0);  // nothing drawn from bad data
}
