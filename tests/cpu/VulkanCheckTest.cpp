#include <gtest/gtest.h>

#include "VulkanCheck.h"

TEST(VulkanCheck, ThrowsWithCallAndResultName) {
  try {
    HS_VK(static_cast<VkResult>(VK_ERROR_DEVICE_LOST));
    FAIL() << "no throw";
  } catch (const hs::engine::VulkanError& e) {
    EXPECT_NE(std::string(e.what()).find("VK_ERROR_DEVICE_LOST"), std::string::npos) << e.what();
    EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST);
  }
}
