#include <iostream>

#include "GpuTest.h"

namespace hs::test {

namespace {
std::unique_ptr<engine::Context> gContext;
}

engine::Context& gpuContext() { return *gContext; }

} // namespace hs::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  try {
    hs::engine::ContextOptions options;
    options.validation = true;
    hs::test::gContext = std::make_unique<hs::engine::Context>(options);
  } catch (const std::exception& e) {
    std::cerr << "cannot create a validated Vulkan context: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "GPU tests on " << hs::test::gpuContext().deviceName() << " (" << hs::test::gpuContext().driverName()
            << "), subgroup size " << hs::test::gpuContext().subgroupSize() << "\n";
  const int result = RUN_ALL_TESTS();
  hs::test::gContext.reset();
  return result;
}
