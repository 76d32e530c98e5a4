// Buffers by memory intent, staging uploads and readbacks; see Buffer.h.
#include "Buffer.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "Barriers.h"
#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

namespace {
std::string mebibytes(VkDeviceSize bytes) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
  return s.str();
}
} // namespace

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryIntent intent,
               std::string name)
    : mContext(&context), mSize(size), mName(std::move(name)) {
  if (size == 0) throw std::invalid_argument("buffer '" + mName + "' has size 0");
  if (intent == MemoryIntent::Device) usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  if (intent == MemoryIntent::Upload) usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  if (intent == MemoryIntent::Readback) usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;

  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  HS_VK(vkCreateBuffer(context.device(), &info, nullptr, &mBuffer));

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(context.device(), mBuffer, &req);
  VkMemoryPropertyFlags required = 0;
  VkMemoryPropertyFlags preferred = 0;
  switch (intent) {
  case MemoryIntent::Device: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
  case MemoryIntent::Upload:
    required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    break;
  case MemoryIntent::Readback:
    required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    break;
  }
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  try {
    alloc.memoryTypeIndex = context.findMemoryType(req.memoryTypeBits, required, preferred);
    const VkResult result = vkAllocateMemory(context.device(), &alloc, nullptr, &mMemory);
    if (result != VK_SUCCESS)
      throw std::runtime_error("cannot allocate " + mebibytes(req.size) + " for '" + mName +
                               "': vkAllocateMemory failed: " + resultName(result));
    HS_VK(vkBindBufferMemory(context.device(), mBuffer, mMemory, 0));
    if (intent != MemoryIntent::Device) HS_VK(vkMapMemory(context.device(), mMemory, 0, VK_WHOLE_SIZE, 0, &mMapped));
  } catch (...) {
    release();
    throw;
  }
}

Buffer::~Buffer() { release(); }

void Buffer::release() {
  if (!mContext) return;
  if (mMemory) vkFreeMemory(mContext->device(), mMemory, nullptr);
  if (mBuffer) vkDestroyBuffer(mContext->device(), mBuffer, nullptr);
  mMemory = VK_NULL_HANDLE;
  mBuffer = VK_NULL_HANDLE;
  mMapped = nullptr;
}

Buffer::Buffer(Buffer&& other) noexcept { *this = std::move(other); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    mContext = std::exchange(other.mContext, nullptr);
    mBuffer = std::exchange(other.mBuffer, VK_NULL_HANDLE);
    mMemory = std::exchange(other.mMemory, VK_NULL_HANDLE);
    mSize = std::exchange(other.mSize, 0);
    mMapped = std::exchange(other.mMapped, nullptr);
    mCoherent = other.mCoherent;
    mName = std::move(other.mName);
  }
  return *this;
}

void Buffer::write(const void* data, std::size_t bytes, std::size_t offset) {
  if (!mMapped) throw std::logic_error("buffer '" + mName + "' is not host visible");
  if (offset + bytes > mSize) throw std::out_of_range("write past the end of buffer '" + mName + "'");
  std::memcpy(static_cast<char*>(mMapped) + offset, data, bytes);
}

void Buffer::read(void* data, std::size_t bytes, std::size_t offset) const {
  if (!mMapped) throw std::logic_error("buffer '" + mName + "' is not host visible");
  if (offset + bytes > mSize) throw std::out_of_range("read past the end of buffer '" + mName + "'");
  std::memcpy(data, static_cast<const char*>(mMapped) + offset, bytes);
}

Buffer createDeviceBuffer(const Context& context, const void* data, std::size_t bytes, VkBufferUsageFlags usage,
                          std::string name) {
  Buffer device(context, bytes, usage, MemoryIntent::Device, std::move(name));
  uploadBuffer(context, device, data, bytes);
  return device;
}

void uploadBuffer(const Context& context, Buffer& buffer, const void* data, std::size_t bytes) {
  if (bytes > buffer.size()) throw std::out_of_range("upload past the end of buffer '" + buffer.name() + "'");
  Buffer staging(context, bytes, 0, MemoryIntent::Upload, buffer.name() + " (staging)");
  staging.write(data, bytes);
  context.submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, staging.handle(), buffer.handle(), 1, &region);
  });
}

std::vector<std::byte> readBuffer(const Context& context, const Buffer& buffer) {
  Buffer readback(context, buffer.size(), 0, MemoryIntent::Readback, buffer.name() + " (readback)");
  context.submitAndWait([&](VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferCopy region{0, 0, buffer.size()};
    vkCmdCopyBuffer(cmd, buffer.handle(), readback.handle(), 1, &region);
  });
  std::vector<std::byte> out(buffer.size());
  readback.read(out.data(), out.size());
  return out;
}

void checkStorageRange(const Context& context, VkDeviceSize bytes, const std::string& name) {
  const VkDeviceSize limit = context.limits().maxStorageBufferRange;
  if (bytes > limit)
    throw std::runtime_error(name + ": " + mebibytes(bytes) + " exceeds this device's maxStorageBufferRange of " +
                             mebibytes(limit) + " (" + context.deviceName() + "); split the data or make it smaller");
}

} // namespace hs::engine
