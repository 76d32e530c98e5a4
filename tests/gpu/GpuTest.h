// One validated Vulkan context per test binary; every test fails if it raised a validation message.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "Context.h"

namespace hs::test {

engine::Context& gpuContext();

class GpuTest : public ::testing::Test {
protected:
  void SetUp() override { mMessagesBefore = gpuContext().validationMessageCount(); }
  void TearDown() override {
    const auto messages = gpuContext().validationMessages();
    for (std::size_t i = mMessagesBefore; i < messages.size(); ++i) ADD_FAILURE() << "validation: " << messages[i];
  }
  engine::Context& context() { return gpuContext(); }

private:
  std::size_t mMessagesBefore = 0;
};

} // namespace hs::test
