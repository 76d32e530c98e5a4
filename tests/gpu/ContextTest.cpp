#include <gtest/gtest.h>

#include "Buffer.h"
#include "GpuTest.h"

namespace hs::test {
namespace {

class ContextTest : public GpuTest {};

TEST_F(ContextTest, ReportsTheChosenDeviceAndItsLimits) {
  const auto& report = context().deviceReport();
  ASSERT_FALSE(report.empty());
  std::size_t chosen = 0;
  for (const auto& c : report) chosen += c.chosen ? 1 : 0;
  EXPECT_EQ(chosen, 1u);
  EXPECT_NE(context().deviceReportText().find("chosen"), std::string::npos);
  EXPECT_GT(context().subgroupSize(), 0u);
  EXPECT_GT(context().limits().timestampPeriod, 0.0f);
}

TEST_F(ContextTest, AFilterThatMatchesNothingSaysWhyEachDeviceWasRejected) {
  engine::ContextOptions options;
  options.deviceFilter = "no-such-device-xyz";
  options.deviceFilterSource = "--device";
  try {
    engine::Context other(options);
    FAIL() << "a device was chosen";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("does not match --device=\"no-such-device-xyz\""), std::string::npos) << message;
    EXPECT_NE(message.find(context().deviceName()), std::string::npos) << message;
  }
}

TEST_F(ContextTest, StorageLargerThanOneBindingIsRefusedNamingTheLimit) {
  const VkDeviceSize limit = context().limits().maxStorageBufferRange;
  EXPECT_NO_THROW(engine::checkStorageRange(context(), limit, "render points"));
  try {
    engine::checkStorageRange(context(), VkDeviceSize{limit} + 16, "render points");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("render points"), std::string::npos) << message;
    EXPECT_NE(message.find("maxStorageBufferRange"), std::string::npos) << message;
  }
}

TEST_F(ContextTest, BuffersRoundTripThroughTheDevice) {
  std::vector<std::uint32_t> data(1000);
  for (std::uint32_t i = 0; i < data.size(); ++i) data[i] = i * 2654435761u;
  const engine::Buffer buffer = engine::createDeviceBuffer(context(), std::span<const std::uint32_t>(data),
                                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "round trip");
  EXPECT_EQ(engine::readBufferAs<std::uint32_t>(context(), buffer), data);
}

} // namespace
} // namespace hs::test
